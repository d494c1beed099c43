// Compiled with studies/storage's include root only (tests/CMakeLists.txt): storage sits below
// execution, so this include must not be found.
#include "usvtrack/studies/execution/study_fingerprint.hpp"

// Compiled with studies/storage's include root only (tests/CMakeLists.txt): records sit below
// storage, so this compiles; it shows the root is complete enough that the other probe fails for
// the forbidden include alone.
#include "usvtrack/studies/records/study_run.hpp"
#include "usvtrack/studies/storage/journal.hpp"

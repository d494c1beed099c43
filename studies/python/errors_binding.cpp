// The framework's exceptions as Python exception types, carrying the C++ message unchanged, so
// that Python reports bad input with the words the command line prints after "usvtrack: ".
#include "bindings.hpp"

#include "interruption.hpp"
#include "usvtrack/core/errors.hpp"
#include "usvtrack/core/user_code.hpp"

namespace py = pybind11;

namespace usv::python {

void bind_errors(py::module_& m) {
  // Bad input (a key, a value, a file): what the command line refuses with exit status 2.
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  // The system failed input that was fine (a full disk, a folder that went away): exit status 4.
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  py::register_exception<SolverError>(m, "SolverError", PyExc_RuntimeError);
  // A fault of a controller, disturbance, reference or vessel model a user brought (a plugin, a
  // Python controller) while a run was being built: the message names it, its origin and the call
  // (core/user_code.hpp). A fault while it runs fails the run instead (status "failed").
  py::register_exception<UserCodeError>(m, "UserCodeError", PyExc_RuntimeError);
  // Ctrl-C or SIGTERM during a run or a study (interruption.hpp): a KeyboardInterrupt.
  bind_interrupted(m);
}

}  // namespace usv::python

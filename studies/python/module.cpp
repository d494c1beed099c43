// usvtrack._core: the compiled part of the Python package usvtrack (docs/PYTHON.md).
#include "bindings.hpp"

#include "usvtrack/build_info.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "usvtrack's application library (scenarios, runs) for the Python package usvtrack";
  m.attr("__version__") = usv::build::version;
  m.attr("git_revision") = usv::build::git_revision;
  usv::python::bind_errors(m);
  usv::python::bind_catalog(m);
  usv::python::bind_scenario(m);
  usv::python::bind_run(m);
  usv::python::bind_controller(m);
  usv::python::bind_studies(m);
  usv::python::bind_claims(m);
}

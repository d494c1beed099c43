add_library(usvtrack_integrators OBJECT
  cvode_solver.cpp
  simulator.cpp
  rk4_integrator.cpp)
target_link_libraries(usvtrack_integrators PRIVATE usvtrack_headers usvtrack_warnings
  SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

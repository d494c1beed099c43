add_library(usvtrack_integrators OBJECT
  cvode_solver.cpp
  arkode_erk_solver.cpp
  simulator.cpp
  solver_options.cpp)
usvtrack_layer(usvtrack_integrators integrators core)
target_link_libraries(usvtrack_integrators PRIVATE usvtrack_warnings
  SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

add_library(usvtrack_headers INTERFACE)
target_include_directories(usvtrack_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include/usvtrack>)
target_link_libraries(usvtrack_headers INTERFACE Eigen3::Eigen)

add_library(usvtrack_core OBJECT
  notation.cpp
  parameters.cpp
  registry.cpp
  controller_registry.cpp
  disturbance_registry.cpp
  reference_registry.cpp
  vessel_registry.cpp
  closed_loop.cpp
  settling.cpp
  text.cpp
  actuator.cpp)
target_link_libraries(usvtrack_core PRIVATE usvtrack_headers usvtrack_warnings)

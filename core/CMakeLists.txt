# Every header is included by its path usvtrack/FOLDER/NAME.hpp, the same in the tree (with quotes:
# #include "usvtrack/core/closed_loop.hpp") as in a program built against the installed package
# (which may write <usvtrack/...>): the build tree's include root holds usvtrack/ with links to the
# source folders beside the generated build_info.hpp; the install tree holds include/usvtrack/ with
# the same layout.
add_library(usvtrack_headers INTERFACE)
foreach(_folder core models controllers integrators studies)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_folder} ${PROJECT_BINARY_DIR}/generated/usvtrack/${_folder} SYMBOLIC)
endforeach()
target_include_directories(usvtrack_headers INTERFACE
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(usvtrack_headers INTERFACE Eigen3::Eigen)

add_library(usvtrack_core OBJECT
  notation.cpp
  parameters.cpp
  parameter_struct.cpp
  scenario_values.cpp
  registry.cpp
  controller_registry.cpp
  disturbance_registry.cpp
  reference_registry.cpp
  vessel_registry.cpp
  closed_loop.cpp
  relative_velocity.cpp
  disturbance_sum.cpp
  state_layout.cpp
  settling.cpp
  text.cpp
  names.cpp
  user_code.cpp
  user_parts.cpp
  actuator.cpp
  input_file.cpp)
target_link_libraries(usvtrack_core PRIVATE usvtrack_warnings)
usvtrack_layer(usvtrack_core core)

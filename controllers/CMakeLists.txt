# A new in-tree controller is one source file ending in USVTRACK_REGISTER_CONTROLLER(...)
# plus one line in this list. The OBJECT library keeps every registration in the binary.
add_library(usvtrack_controllers OBJECT
  predefined_time_manifold.cpp
  inertia_norm.cpp
  pt_ntsmc.cpp
  adaptive_pt_ntsmc.cpp
  sliding_integral_manifold.cpp
  ftsmc.cpp
  ai_ftsmc.cpp
  anti_windup.cpp)
target_link_libraries(usvtrack_controllers PRIVATE usvtrack_warnings)
usvtrack_layer(usvtrack_controllers controllers core)

add_library(usvtrack_models OBJECT
  cybership2.cpp
  sinusoidal_disturbance.cpp
  input_saturation.cpp
  thruster_dynamics.cpp
  references.cpp
  passive_observer.cpp
  thruster_layout.cpp
  thrust_allocation.cpp
  thruster_actuator.cpp
  supply_vessel.cpp)
target_link_libraries(usvtrack_models PRIVATE usvtrack_warnings)
usvtrack_layer(usvtrack_models models core)
target_sources(usvtrack_models PRIVATE waves/spectrum.cpp waves/wave_realization.cpp waves/wave_file.cpp
  waves/wave_loads.cpp waves/wave_kernel.cpp waves/wave_disturbance.cpp
  environment/ocean_current.cpp environment/wind.cpp)
set_source_files_properties(waves/wave_kernel.cpp PROPERTIES COMPILE_OPTIONS "-O3;-Wno-psabi")

add_library(usvtrack_models OBJECT
  cybership2.cpp
  sinusoidal_disturbance.cpp
  input_saturation.cpp
  references.cpp)
target_link_libraries(usvtrack_models PRIVATE usvtrack_headers usvtrack_warnings)

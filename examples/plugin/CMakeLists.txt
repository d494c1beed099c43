# An outside project: two plugins for usvtrack, built against an installed usvtrack: a controller
# (pd_controller.cpp) and a disturbance (current_disturbance.cpp).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/usvtrack/prefix && cmake --build build
#   /path/to/usvtrack/prefix/bin/usvtrack run --plugin build/libpd_controller.so --controller pd ...
#   /path/to/usvtrack/prefix/bin/usvtrack run --plugin build/libcurrent_disturbance.so --set disturbance.type=current ...
cmake_minimum_required(VERSION 3.22)
project(usvtrack_example_plugins LANGUAGES CXX)

find_package(usvtrack 0.1 REQUIRED)

add_library(pd_controller MODULE pd_controller.cpp)
target_link_libraries(pd_controller PRIVATE usvtrack::plugin)

add_library(current_disturbance MODULE current_disturbance.cpp)
target_link_libraries(current_disturbance PRIVATE usvtrack::plugin)

# An outside project: a controller for usvtrack, built against an installed usvtrack.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/usvtrack/prefix && cmake --build build
#   /path/to/usvtrack/prefix/bin/usvtrack run --plugin build/libpd_controller.so --controller pd ...
cmake_minimum_required(VERSION 3.22)
project(usvtrack_pd_plugin LANGUAGES CXX)

find_package(usvtrack 0.1 REQUIRED)

add_library(pd_controller MODULE pd_controller.cpp)
target_link_libraries(pd_controller PRIVATE usvtrack::plugin)

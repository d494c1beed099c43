# An outside program that embeds the simulator: it links the simulation library alone
# (usvtrack::simulation), none of the study application.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/usvtrack/prefix && cmake --build build
#   build/track_epicycle
cmake_minimum_required(VERSION 3.22)
project(usvtrack_embedding LANGUAGES CXX)

find_package(usvtrack 0.1 REQUIRED)

add_executable(track_epicycle track_epicycle.cpp)
target_link_libraries(track_epicycle PRIVATE usvtrack::simulation)

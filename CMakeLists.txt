cmake_minimum_required(VERSION 3.22)
project(usvtrack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(USVTRACK_WERROR "Treat warnings as errors" OFF)
option(USVTRACK_BUILD_TESTS "Build the test suite" ON)
option(USVTRACK_BUILD_BENCH "Build the benchmarks (needs libbenchmark-dev)" ON)

find_package(SUNDIALS 6.4 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)

add_library(usvtrack_warnings INTERFACE)
target_compile_options(usvtrack_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${USVTRACK_WERROR}>:-Werror>)

execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE USVTRACK_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR USVTRACK_GIT_REVISION STREQUAL "")
  set(USVTRACK_GIT_REVISION "unknown")
endif()
configure_file(core/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/usvtrack/build_info.hpp @ONLY)

# One concept per folder; dependencies point one way:
# core <- models, controllers, integrators <- studies.
add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(controllers)
add_subdirectory(integrators)
add_subdirectory(studies)

# The framework is one shared library so that plugins and the CLI share a single
# controller registry; the object libraries keep every self-registration in it.
add_library(usvtrack SHARED
  $<TARGET_OBJECTS:usvtrack_core>
  $<TARGET_OBJECTS:usvtrack_models>
  $<TARGET_OBJECTS:usvtrack_controllers>
  $<TARGET_OBJECTS:usvtrack_integrators>
  $<TARGET_OBJECTS:usvtrack_studies>)
target_link_libraries(usvtrack PUBLIC usvtrack_headers
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          Boost::program_options Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(usvtrack PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_executable(usvtrack_cli studies/cli/main.cpp)
set_target_properties(usvtrack_cli PROPERTIES OUTPUT_NAME usvtrack ENABLE_EXPORTS ON)
target_link_libraries(usvtrack_cli PRIVATE usvtrack usvtrack_warnings Boost::program_options ${CMAKE_DL_LIBS})

if(USVTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(USVTRACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

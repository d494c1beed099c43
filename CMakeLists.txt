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
option(USVTRACK_SANITIZE "Build everything (library, CLI, tests, plugins) with ASan + UBSan" OFF)

# Global, so that the plugins the tests dlopen carry the same instrumentation as the library.
if(USVTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz, scripts/fuzz.sh): clang only; instruments everything built here.
option(USVTRACK_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(USVTRACK_FUZZ)
  include(tests/fuzz/CMakeLists.txt)
endif()

find_package(SUNDIALS 6.4 REQUIRED CONFIG)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of input files (EVP)
find_package(nlohmann_json 3.10 REQUIRED)           # the strict JSON reader
find_package(NLopt 2.7 REQUIRED)                    # the falsifier's optimisers (usvtrack falsify)
# MPI (docs/SCALING.md): studies run across the processes of an MPI job. On when an MPI library
# is found; off, the framework is the same without it. Only MPI's C API is used (from C++, so the
# CXX component, with the deprecated C++ bindings kept out).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(USVTRACK_MPI "Distribute the runs of a study over an MPI job (mpirun -n N usvtrack sweep ...)" ${MPI_CXX_FOUND})
if(USVTRACK_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "USVTRACK_MPI is on but no MPI library was found (install libopenmpi-dev, or -DUSVTRACK_MPI=OFF)")
endif()

add_library(usvtrack_warnings INTERFACE)
target_compile_options(usvtrack_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${USVTRACK_WERROR}>:-Werror>)
# GCC 12 warns -Wrestrict on "text" + std::string&& inside libstdc++ (GCC bug 105329, a false
# positive fixed in GCC 13); -Werror would otherwise fail on correct code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(usvtrack_warnings INTERFACE -Wno-restrict)
endif()
# Under -fsanitize=address GCC 12's -Wmaybe-uninitialized reports libstdc++'s own <regex> (a
# std::function moved out of a local _State): GCC's manual notes that the sanitizers raise the
# rate of false positives of this warning. The Release build keeps it.
if(USVTRACK_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(usvtrack_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE USVTRACK_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR USVTRACK_GIT_REVISION STREQUAL "")
  set(USVTRACK_GIT_REVISION "unknown")
endif()
configure_file(core/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/usvtrack/build_info.hpp @ONLY)

# The install layout (lib/, share/, ...) before any folder: the Python package's place and the
# library's path to its data files are derived from it.
include(GNUInstallDirs)

# One concept per folder; dependencies point one way:
# core <- models, controllers, integrators <- studies.
# Three layers, each a target the next links: the simulation library (core, models, controllers,
# integrators: what a plugin or a program embedding the simulator needs), the application
# library of studies/ (runs, studies, storage, reports, claims, the commands) and the executable.
# Code of the simulation library is compiled with hidden visibility: only what its public headers
# declare between USVTRACK_API_BEGIN and USVTRACK_API_END (core/api.hpp) is exported.
set(USVTRACK_SIMULATION_FOLDERS core models controllers integrators)

# The layers the build enforces (docs/ARCHITECTURE.md, the folder table): each folder compiles with
# an include root of its own, generated/layers/<folder>/usvtrack/, which holds links to the folders
# it may use and no others, so that an #include of any other folder does not compile. The table is
# written to generated/layers.txt for scripts/check_layers.py, which checks the headers no source
# includes and the document against it.
set_property(GLOBAL PROPERTY USVTRACK_LAYERS "")
function(usvtrack_layer target layer)
  string(REPLACE "/" "_" _id "${layer}")
  set(_root ${PROJECT_BINARY_DIR}/generated/layers/${_id})
  file(REMOVE_RECURSE ${_root})
  file(MAKE_DIRECTORY ${_root}/usvtrack/studies)
  file(CREATE_LINK ${PROJECT_BINARY_DIR}/generated/usvtrack/build_info.hpp ${_root}/usvtrack/build_info.hpp SYMBOLIC)
  foreach(_allowed ${layer} ${ARGN})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_allowed} ${_root}/usvtrack/${_allowed} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PRIVATE ${_root})
  target_link_libraries(${target} PRIVATE Eigen3::Eigen)
  list(JOIN ARGN " " _text)
  set_property(GLOBAL APPEND_STRING PROPERTY USVTRACK_LAYERS "${layer}: ${layer} ${_text}\n")
endfunction()

foreach(_folder ${USVTRACK_SIMULATION_FOLDERS})
  add_subdirectory(${_folder})
  set_target_properties(usvtrack_${_folder} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endforeach()

# One shared library so that plugins, the application and the executable share a single
# registry of each kind; the object libraries keep every self-registration in it.
add_library(usvtrack_simulation SHARED
  $<TARGET_OBJECTS:usvtrack_core>
  $<TARGET_OBJECTS:usvtrack_models>
  $<TARGET_OBJECTS:usvtrack_controllers>
  $<TARGET_OBJECTS:usvtrack_integrators>)
target_link_libraries(usvtrack_simulation PUBLIC usvtrack_headers
  PRIVATE SUNDIALS::cvodes SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
set_target_properties(usvtrack_simulation PROPERTIES EXPORT_NAME simulation
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_subdirectory(studies)
get_property(_layers GLOBAL PROPERTY USVTRACK_LAYERS)
file(WRITE ${PROJECT_BINARY_DIR}/generated/layers.txt "# folder: the folders it may include\n${_layers}")

# The Python module usvtrack (studies/python, docs/PYTHON.md): the same application library behind
# a Python front end, like the executable. On when pybind11 is found for Debian's Python (the one
# with python3-numpy; a Python first on PATH may lack it), off under the sanitizers (Python itself
# is not instrumented).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python interpreter the module is built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_Development.Module_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
set(_python_default OFF)
if(pybind11_FOUND AND NOT USVTRACK_SANITIZE AND NOT USVTRACK_FUZZ)
  set(_python_default ON)
endif()
option(USVTRACK_PYTHON "Build the Python module usvtrack (needs pybind11-dev and python3-dev)" ${_python_default})
if(USVTRACK_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "USVTRACK_PYTHON is on but pybind11 was not found for ${Python3_EXECUTABLE} "
                        "(install pybind11-dev and python3-dev, or -DUSVTRACK_PYTHON=OFF)")
  endif()
  add_subdirectory(studies/python)
endif()

add_executable(usvtrack_cli studies/cli/main.cpp)
set_target_properties(usvtrack_cli PROPERTIES OUTPUT_NAME usvtrack)
target_link_libraries(usvtrack_cli PRIVATE usvtrack_studies usvtrack_warnings)

# Plugins: a MODULE library linked to usvtrack::plugin, which is the simulation library and
# nothing of the application. The definition switches the registration macros to plugin mode
# (core/registry.hpp and the kind headers, core/plugin_abi.hpp).
add_library(usvtrack_plugin INTERFACE)
target_link_libraries(usvtrack_plugin INTERFACE usvtrack_simulation)
target_compile_definitions(usvtrack_plugin INTERFACE USVTRACK_BUILDING_PLUGIN)
# The headers need C++20: consumers of the installed package get it from the target.
target_compile_features(usvtrack_headers INTERFACE cxx_std_20)
set_target_properties(usvtrack_headers PROPERTIES EXPORT_NAME headers)
set_target_properties(usvtrack_plugin PROPERTIES EXPORT_NAME plugin)

# Install: headers under include/usvtrack/ with their source layout (#include <usvtrack/core/...>), the library, the CLI and
# a package config, so that an outside project's find_package(usvtrack) works (docs/PLUGINS.md).
include(CMakePackageConfigHelpers)
set(USVTRACK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/usvtrack)
set_target_properties(usvtrack_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS usvtrack_simulation usvtrack_studies usvtrack_headers usvtrack_plugin EXPORT usvtrackTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS usvtrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY core models controllers integrators studies
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/usvtrack
  FILES_MATCHING PATTERN "*.hpp"
  PATTERN "cli" EXCLUDE PATTERN "python" EXCLUDE
  PATTERN "mpi_communicator.hpp" EXCLUDE)  # the executable's, the Python module's own and MPI's
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/usvtrack/build_info.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/usvtrack)
install(EXPORT usvtrackTargets NAMESPACE usvtrack:: DESTINATION ${USVTRACK_INSTALL_CMAKEDIR})
# The build tree is a package too: the same config beside the build tree's targets, so that
# find_package(usvtrack) with CMAKE_PREFIX_PATH (or usvtrack_DIR) set to the build folder works.
export(EXPORT usvtrackTargets NAMESPACE usvtrack:: FILE ${PROJECT_BINARY_DIR}/usvtrackTargets.cmake)
# The files the tool brings with it, found from the executable (studies/storage/data_files.hpp): installed
# under share/usvtrack, and in the build tree as links to the source tree's folders.
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/usvtrack)
install(FILES scripts/plot.py scripts/plot_claims.py scripts/plot_work_precision.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/usvtrack/scripts)
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DATADIR}/usvtrack)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/usvtrack)
foreach(_folder configs scripts docs)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_folder} ${PROJECT_BINARY_DIR}/share/usvtrack/${_folder} SYMBOLIC)
endforeach()
file(STRINGS core/plugin_abi.hpp _abi_line REGEX "^#define USVTRACK_PLUGIN_ABI_VERSION [0-9]+$")
string(REGEX REPLACE "^#define USVTRACK_PLUGIN_ABI_VERSION ([0-9]+)$" "\\1" USVTRACK_PLUGIN_ABI_VERSION "${_abi_line}")
configure_package_config_file(cmake/usvtrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/usvtrackConfig.cmake
  INSTALL_DESTINATION ${USVTRACK_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/usvtrackConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/usvtrackConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/usvtrackConfigVersion.cmake
  DESTINATION ${USVTRACK_INSTALL_CMAKEDIR})

if(USVTRACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(USVTRACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

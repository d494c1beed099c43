find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests mirror the modules: tests/models/waves/wave_kernel_test.cpp tests models/waves/wave_kernel.cpp.
file(GLOB_RECURSE USVTRACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(usvtrack_tests main.cpp support/fault_injection.cpp ${USVTRACK_TEST_SOURCES})
target_link_libraries(usvtrack_tests PRIVATE usvtrack_studies usvtrack_warnings Catch2::Catch2
  SUNDIALS::cvodes SUNDIALS::arkode)
target_compile_definitions(usvtrack_tests PRIVATE
  USVTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  USVTRACK_CLI="$<TARGET_FILE:usvtrack_cli>")
target_include_directories(usvtrack_tests PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support, tests/studies helpers
add_dependencies(usvtrack_tests usvtrack_cli)
# --warn NoTests: an entry whose name matches no test case fails instead of passing empty.
catch_discover_tests(usvtrack_tests EXTRA_ARGS --warn NoTests PROPERTIES LABELS catch)
add_test(NAME "every Catch2 test case is one CTest entry that runs it"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/catch_count.sh $<TARGET_FILE:usvtrack_tests> ${PROJECT_BINARY_DIR})
add_subdirectory(plugins)
if(USVTRACK_MPI)
  add_subdirectory(mpi)
endif()

# docs/REPRODUCTION.md and docs/OUTPUTS.md quote what the tool computes: their generated blocks
# must be what this build computes, and every output column must be documented (scripts/docs.py).
# Label docs: the sanitizer suite leaves it out (it checks numbers, not memory; docs/RELIABILITY.md).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "the numbers in docs/REPRODUCTION.md and the columns in docs/OUTPUTS.md are what this build writes"
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/docs.py --check --build ${PROJECT_BINARY_DIR})
  set_tests_properties("the numbers in docs/REPRODUCTION.md and the columns in docs/OUTPUTS.md are what this build writes"
                       PROPERTIES LABELS docs TIMEOUT 900)
endif()

# Every CSV table loads with the csv module and pandas as it is, its quoted texts as written, and
# a table without them with numpy too (Debian's python3-numpy and python3-pandas).
add_test(NAME "every CSV table of a study loads with the csv module and pandas.read_csv, its quoted texts as written"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/load_tables.py $<TARGET_FILE:usvtrack_cli>
                 ${PROJECT_SOURCE_DIR})

# The layers (docs/ARCHITECTURE.md): every file includes only the folders its layer may use and
# the document's table is the build's (scripts/check_layers.py); a file compiled with a layer's
# include root cannot include a folder above it (the two probes of tests/layers: the same root
# compiles an include of a folder below and fails on one above).
add_test(NAME "no file includes a folder its layer may not use and docs/ARCHITECTURE.md draws the layers the build has"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
                 --layers ${PROJECT_BINARY_DIR}/generated/layers.txt --source ${PROJECT_SOURCE_DIR})
add_test(NAME "the layer check finds a forbidden include and a row of the document that differs from the build"
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py --self-test)
get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(_storage_probe ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_BINARY_DIR}/generated/layers/studies_storage)
foreach(_dir ${_eigen_include})
  list(APPEND _storage_probe -I${_dir})
endforeach()
add_test(NAME "a file of studies/storage compiles with the records below it"
         COMMAND ${_storage_probe} ${CMAKE_CURRENT_SOURCE_DIR}/layers/storage_includes_records.cpp)
add_test(NAME "a file of studies/storage that includes studies/execution does not compile"
         COMMAND ${_storage_probe} ${CMAKE_CURRENT_SOURCE_DIR}/layers/storage_includes_execution.cpp)
set_tests_properties("a file of studies/storage that includes studies/execution does not compile" PROPERTIES
  PASS_REGULAR_EXPRESSION "usvtrack/studies/execution/study_fingerprint.hpp: No such file")

# Regression answers change only with a recorded reason (scripts/update_regression_answers.sh).
add_test(NAME "an update of the regression answers prints each moved number and records its reason and digest"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/regression_answers_test.py ${PROJECT_SOURCE_DIR})

# The Python module (studies/python, docs/PYTHON.md): each file of tests/python is one CTest entry
# running pytest with Debian's Python on the package assembled in the build tree, beside the
# executable it is compared with.
if(USVTRACK_PYTHON)
  file(GLOB USVTRACK_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_test ${USVTRACK_PYTHON_TESTS})
    get_filename_component(_name ${_test} NAME_WE)
    add_test(NAME "python: ${_name}"
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties("python: ${_name}" PROPERTIES LABELS python TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;USVTRACK_CLI=$<TARGET_FILE:usvtrack_cli>;USVTRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};USVTRACK_BUILD_DIR=${PROJECT_BINARY_DIR};USVTRACK_TEST_PD_PLUGIN=$<TARGET_FILE:usvtrack_test_pd_plugin>;USVTRACK_TEST_TYPED_PLUGIN=$<TARGET_FILE:usvtrack_test_typed_plugin>;USVTRACK_TEST_TYPED_PLUS_PLUGIN=$<TARGET_FILE:usvtrack_test_typed_plus_plugin>")
  endforeach()
endif()

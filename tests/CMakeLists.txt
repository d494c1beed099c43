find_package(Catch2 2 REQUIRED)
include(Catch)

# Tests mirror the modules: tests/models/waves_test.cpp tests models/waves.cpp.
file(GLOB_RECURSE USVTRACK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(usvtrack_tests main.cpp support/fault_injection.cpp ${USVTRACK_TEST_SOURCES})
target_link_libraries(usvtrack_tests PRIVATE usvtrack usvtrack_headers usvtrack_warnings Catch2::Catch2
  SUNDIALS::cvodes)
target_compile_definitions(usvtrack_tests PRIVATE
  USVTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  USVTRACK_CLI="$<TARGET_FILE:usvtrack_cli>")
add_dependencies(usvtrack_tests usvtrack_cli)
catch_discover_tests(usvtrack_tests)
add_subdirectory(plugins)
if(USVTRACK_MPI)
  add_subdirectory(mpi)
endif()

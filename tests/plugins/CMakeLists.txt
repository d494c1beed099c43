# Plugins for tests/studies/setup/plugin_loader_test.cpp: the examples' PD and current plugins built
# in-tree, a plugin of the kinds with a shared section, and libraries the loader must refuse.
# MODULE libraries, loaded only through the paths below.
add_library(usvtrack_test_pd_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/plugin/pd_controller.cpp)
target_link_libraries(usvtrack_test_pd_plugin PRIVATE usvtrack_plugin usvtrack_warnings)

add_library(usvtrack_test_current_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/plugin/current_disturbance.cpp)
target_link_libraries(usvtrack_test_current_plugin PRIVATE usvtrack_plugin usvtrack_warnings)

add_library(usvtrack_test_station_plugin MODULE station_and_barge_plugin.cpp)
target_link_libraries(usvtrack_test_station_plugin PRIVATE usvtrack_plugin usvtrack_warnings)

add_library(usvtrack_test_wrong_abi_plugin MODULE wrong_abi_plugin.cpp)
target_link_libraries(usvtrack_test_wrong_abi_plugin PRIVATE usvtrack_headers usvtrack_warnings)

# Deliberately linked to the simulation library, not usvtrack_plugin: no entry point.
add_library(usvtrack_test_no_entry_plugin MODULE no_entry_plugin.cpp)
target_link_libraries(usvtrack_test_no_entry_plugin PRIVATE usvtrack_simulation usvtrack_warnings)

add_library(usvtrack_test_duplicate_plugin MODULE duplicate_name_plugin.cpp)
target_link_libraries(usvtrack_test_duplicate_plugin PRIVATE usvtrack_plugin usvtrack_warnings)

add_library(usvtrack_test_duplicate_disturbance_plugin MODULE duplicate_disturbance_plugin.cpp)
target_link_libraries(usvtrack_test_duplicate_disturbance_plugin PRIVATE usvtrack_plugin usvtrack_warnings)

# Entry symbols that are data objects: refused, never called.
add_library(usvtrack_test_data_entry_plugin MODULE data_entry_plugin.cpp)
target_link_libraries(usvtrack_test_data_entry_plugin PRIVATE usvtrack_headers usvtrack_warnings)
add_library(usvtrack_test_data_kind_entry_plugin MODULE data_kind_entry_plugin.cpp)
target_link_libraries(usvtrack_test_data_kind_entry_plugin PRIVATE usvtrack_headers usvtrack_warnings)

# Parts that fault in every way a user's code can (tests/studies/user_faults_test.cpp), and one
# whose names come from the environment (the name rule, core/names.hpp).
add_library(usvtrack_test_faulty_plugin MODULE faulty_parts_plugin.cpp)
target_link_libraries(usvtrack_test_faulty_plugin PRIVATE usvtrack_plugin usvtrack_warnings)
add_library(usvtrack_test_env_named_plugin MODULE named_by_environment_plugin.cpp)
target_link_libraries(usvtrack_test_env_named_plugin PRIVATE usvtrack_plugin usvtrack_warnings)
# The framework's PT-NTSMC made by a plugin: a ManifoldProvider behind the guard, for verify.
add_library(usvtrack_test_manifold_plugin MODULE manifold_law_plugin.cpp)
target_link_libraries(usvtrack_test_manifold_plugin PRIVATE usvtrack_plugin usvtrack_warnings)
# One source built twice: the law of a parameter struct, and the same law with one field more
# (tests/cli/plugin_struct_test.cpp, tests/python/test_parameters.py).
add_library(usvtrack_test_typed_plugin MODULE typed_law_plugin.cpp)
target_link_libraries(usvtrack_test_typed_plugin PRIVATE usvtrack_plugin usvtrack_warnings)
target_compile_definitions(usvtrack_test_typed_plugin PRIVATE USVTRACK_TEST_LAW_NAME="typed-law")
add_library(usvtrack_test_typed_plus_plugin MODULE typed_law_plugin.cpp)
target_link_libraries(usvtrack_test_typed_plus_plugin PRIVATE usvtrack_plugin usvtrack_warnings)
target_compile_definitions(usvtrack_test_typed_plus_plugin PRIVATE USVTRACK_TEST_LAW_NAME="typed-law-plus"
  USVTRACK_TEST_EXTRA_FIELD)

set(_plugins usvtrack_test_pd_plugin usvtrack_test_current_plugin usvtrack_test_station_plugin
  usvtrack_test_wrong_abi_plugin usvtrack_test_no_entry_plugin usvtrack_test_duplicate_plugin
  usvtrack_test_duplicate_disturbance_plugin usvtrack_test_data_entry_plugin usvtrack_test_data_kind_entry_plugin
  usvtrack_test_faulty_plugin usvtrack_test_env_named_plugin usvtrack_test_manifold_plugin
  usvtrack_test_typed_plugin usvtrack_test_typed_plus_plugin)
add_dependencies(usvtrack_tests ${_plugins})
target_compile_definitions(usvtrack_tests PRIVATE
  USVTRACK_TEST_PD_PLUGIN="$<TARGET_FILE:usvtrack_test_pd_plugin>"
  USVTRACK_TEST_CURRENT_PLUGIN="$<TARGET_FILE:usvtrack_test_current_plugin>"
  USVTRACK_TEST_STATION_PLUGIN="$<TARGET_FILE:usvtrack_test_station_plugin>"
  USVTRACK_TEST_WRONG_ABI_PLUGIN="$<TARGET_FILE:usvtrack_test_wrong_abi_plugin>"
  USVTRACK_TEST_NO_ENTRY_PLUGIN="$<TARGET_FILE:usvtrack_test_no_entry_plugin>"
  USVTRACK_TEST_DUPLICATE_PLUGIN="$<TARGET_FILE:usvtrack_test_duplicate_plugin>"
  USVTRACK_TEST_DUPLICATE_DISTURBANCE_PLUGIN="$<TARGET_FILE:usvtrack_test_duplicate_disturbance_plugin>"
  USVTRACK_TEST_DATA_ENTRY_PLUGIN="$<TARGET_FILE:usvtrack_test_data_entry_plugin>"
  USVTRACK_TEST_DATA_KIND_ENTRY_PLUGIN="$<TARGET_FILE:usvtrack_test_data_kind_entry_plugin>"
  USVTRACK_TEST_FAULTY_PLUGIN="$<TARGET_FILE:usvtrack_test_faulty_plugin>"
  USVTRACK_TEST_ENV_NAMED_PLUGIN="$<TARGET_FILE:usvtrack_test_env_named_plugin>"
  USVTRACK_TEST_MANIFOLD_PLUGIN="$<TARGET_FILE:usvtrack_test_manifold_plugin>"
  USVTRACK_TEST_TYPED_PLUGIN="$<TARGET_FILE:usvtrack_test_typed_plugin>"
  USVTRACK_TEST_TYPED_PLUS_PLUGIN="$<TARGET_FILE:usvtrack_test_typed_plus_plugin>")

# End to end, against the installed tree: install, build examples/plugin as an outside
# project with find_package(usvtrack), run its plugins with the installed CLI.
add_test(NAME "the example plugin builds against the installed package and tracks the reference"
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_CXX_COMPILER} $<IF:$<BOOL:${USVTRACK_SANITIZE}>,sanitized,release>)
set_tests_properties("the example plugin builds against the installed package and tracks the reference" PROPERTIES TIMEOUT 300)

# The Python module usvtrack (docs/PYTHON.md): a package whose compiled part, usvtrack._core, binds
# the application library (the same loading, checks, runs and outputs as the executable), and whose
# Python part turns what a run wrote into numpy arrays. In the build tree the package is assembled
# in python/usvtrack/ (PYTHONPATH=build/python); installed, under USVTRACK_PYTHON_INSTALL_DIR.
set(USVTRACK_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/usvtrack)
set(USVTRACK_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE PATH
    "where the package usvtrack is installed, relative to the prefix (Debian's layout)")

pybind11_add_module(usvtrack_python_module
  module.cpp
  errors_binding.cpp
  interruption.cpp
  catalog_binding.cpp
  scenario_binding.cpp
  typed_parameters.cpp
  metrics_conversion.cpp
  run_binding.cpp
  python_controller.cpp
  python_windup.cpp
  compiled_law.cpp
  controller_binding.cpp
  study_binding.cpp
  claims_binding.cpp)
target_link_libraries(usvtrack_python_module PRIVATE usvtrack_studies usvtrack_warnings)
target_include_directories(usvtrack_python_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
file(RELATIVE_PATH _python_to_lib ${CMAKE_INSTALL_PREFIX}/${USVTRACK_PYTHON_INSTALL_DIR}/usvtrack
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(usvtrack_python_module PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${USVTRACK_PYTHON_PACKAGE_DIR}
  INSTALL_RPATH "$ORIGIN/${_python_to_lib}")

# The Python part of the package, copied beside the compiled one (again whenever a file changes).
set(USVTRACK_PYTHON_SOURCES __init__.py result.py runs.py controller.py compiled.py studies.py claims.py)
foreach(_file ${USVTRACK_PYTHON_SOURCES})
  configure_file(usvtrack/${_file} ${USVTRACK_PYTHON_PACKAGE_DIR}/${_file} COPYONLY)
endforeach()
list(TRANSFORM USVTRACK_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/usvtrack/)

install(TARGETS usvtrack_python_module LIBRARY DESTINATION ${USVTRACK_PYTHON_INSTALL_DIR}/usvtrack)
install(FILES ${USVTRACK_PYTHON_SOURCES} DESTINATION ${USVTRACK_PYTHON_INSTALL_DIR}/usvtrack)

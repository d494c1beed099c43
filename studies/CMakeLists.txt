add_library(usvtrack_studies OBJECT
  ini.cpp
  json_writer.cpp
  scenario.cpp
  run.cpp
  output_dir.cpp
  cli/commands.cpp
  cli/command_registry.cpp)
target_link_libraries(usvtrack_studies PRIVATE usvtrack_headers usvtrack_warnings
  SUNDIALS::cvode Boost::program_options)

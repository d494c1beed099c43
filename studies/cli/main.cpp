#include "usvtrack/studies/cli/commands.hpp"

int main(int argc, char** argv) { return usv::cli::main(argc, argv); }

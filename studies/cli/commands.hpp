#pragma once
// The usvtrack command line: "usvtrack <command> [options]". Exit status 0 on success,
// 1 when a run started but failed (solver failure), 2 on bad input (nothing run or written).
namespace usv::cli {

int main(int argc, char** argv);

}  // namespace usv::cli

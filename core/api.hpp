#pragma once
// The exported API of the simulation library (libusvtrack_simulation.so). Its code is compiled
// with hidden visibility; a public header puts its declarations between USVTRACK_API_BEGIN and
// USVTRACK_API_END, so that what it declares is exported and what only a source file declares
// (helpers, the CVODE wrapper, the kernels' dispatch) stays inside the library. A plugin or a
// program that embeds the simulator sees exactly the public headers.
#define USVTRACK_API_BEGIN _Pragma("GCC visibility push(default)")
#define USVTRACK_API_END _Pragma("GCC visibility pop")

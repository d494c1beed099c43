# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): built by default, never run by
# the tests. One executable per *_bench.cpp file.
find_package(benchmark REQUIRED)
file(GLOB USVTRACK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${USVTRACK_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE usvtrack_studies benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE USVTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# libFuzzer targets (USVTRACK_FUZZ=ON, clang only; scripts/fuzz.sh builds and runs them).
# Included from the top CMakeLists.txt before the libraries are defined, so that every
# translation unit of the library carries the coverage and sanitizer instrumentation.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "USVTRACK_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(USVTRACK_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${USVTRACK_FUZZ_SANITIZERS})
add_link_options(-fsanitize=address,undefined)

foreach(_target config_reader_fuzz wave_file_fuzz json_reader_fuzz journal_fuzz study_message_fuzz)
  add_executable(${_target} ${CMAKE_CURRENT_LIST_DIR}/${_target}.cpp)
  target_link_libraries(${_target} PRIVATE usvtrack_studies usvtrack_warnings)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
endforeach()

# libFuzzer targets (TPFIT_BUILD_FUZZERS=ON, clang only). Configure the whole
# tree with the sanitizers so the library is instrumented too, e.g.
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DTPFIT_BUILD_FUZZERS=ON \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" ...
# or use the "fuzz" preset (CMakePresets.json). Each target links libFuzzer's
# main; run it on its seed corpus: fuzz_<target> fuzz/corpus/<target>.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TPFIT_BUILD_FUZZERS needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}")
endif()

foreach(target gcode_reader fit)
  add_executable(fuzz_${target} ${target}_fuzzer.cc)
  target_link_libraries(fuzz_${target} PRIVATE tpfit)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

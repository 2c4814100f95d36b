# Google Benchmark binaries: one per *_bench.cc, named bench_<stem>.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(src ${bench_srcs})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stem ${stem})
  add_executable(bench_${stem} ${src})
  target_link_libraries(bench_${stem} PRIVATE tpfit benchmark::benchmark)
  target_compile_definitions(bench_${stem} PRIVATE TPFIT_DATA_DIR="${TPFIT_DATA_DIR}")
endforeach()
# bench_figures times the tpfit command itself (fit --out, eval with figures).
target_compile_definitions(bench_figures PRIVATE TPFIT_BINARY="$<TARGET_FILE:tpfit_cli>")
add_dependencies(bench_figures tpfit_cli)

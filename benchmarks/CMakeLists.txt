# Each benchmarks/NAME.cc becomes bench_NAME (Google Benchmark or a table-printing main).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE libmatch::libmatch benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE LIBMATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(bench_${name} PRIVATE ${LIBMATCH_WARNINGS})
endforeach()

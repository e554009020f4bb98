# Every benchmarks/*_bench.cpp becomes one Google Benchmark executable `bench_<name>`.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE shipnav_app benchmark::benchmark_main shipnav_warnings)
  target_compile_definitions(bench_${name} PRIVATE SHIPNAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()

# dacrt-bench: a benchmark, not a test (it checks its results but is not run by CTest). Everything but main()
# is a library, so that tests/bench can check the rules the benchmark reports by (scene names, hit comparison,
# the double-precision oracle) without running it.
add_library(dacrt_bench_core STATIC
  bench_options.cpp
  bench_methods.cpp
  bench_streams.cpp
  bench_runner.cpp
  trace_measurement.cpp
  crossover.cpp
  dynamic_bench.cpp
  dynamic_summary.cpp
  dynamic_report_json.cpp
  dynamic_report_table.cpp
  animated_scene_poser.cpp
  memory_probe.cpp
  machine_info.cpp
  report_table.cpp
  report_json.cpp
  report_profile.cpp
  scene_naming.cpp
  hit_comparison.cpp
  double_oracle.cpp
  mismatch_explainer.cpp
  mismatch_report.cpp
)
target_include_directories(dacrt_bench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dacrt_bench_core PUBLIC dacrt::engine dacrt::command_line nlohmann_json::nlohmann_json PRIVATE dacrt::output)
add_library(dacrt::bench ALIAS dacrt_bench_core)

add_executable(dacrt-bench main.cpp)
target_link_libraries(dacrt-bench PRIVATE dacrt::bench)
install(TARGETS dacrt-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The service memory soak (bench/soak).
add_subdirectory(soak)

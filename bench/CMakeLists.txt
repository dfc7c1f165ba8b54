# dacrt-bench: a benchmark, not a test (it checks its results but is not run by CTest).
add_executable(dacrt-bench
  main.cpp
  bench_options.cpp
  bench_methods.cpp
  bench_streams.cpp
  bench_runner.cpp
  memory_probe.cpp
  machine_info.cpp
  report_table.cpp
  report_json.cpp
)
target_link_libraries(dacrt-bench PRIVATE dacrt::engine nlohmann_json::nlohmann_json)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_heater bench_heater.cpp)
  target_link_libraries(bench_heater PRIVATE boilcht::heater benchmark::benchmark)
  boilcht_warnings(bench_heater)
  # Not a timed test: label "bench", excluded from normal runs with `ctest -LE bench`.
  add_test(NAME heater.bench COMMAND bench_heater --benchmark_counters_tabular=true)
  set_tests_properties(heater.bench PROPERTIES LABELS bench)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_heater bench_heater.cpp)
  target_link_libraries(bench_heater PRIVATE boilcht::heater benchmark::benchmark)
  boilcht_warnings(bench_heater)
  # Not a timed test: label "bench", excluded from normal runs with `ctest -LE bench`.
  add_test(NAME heater.bench COMMAND bench_heater --benchmark_counters_tabular=true)
  set_tests_properties(heater.bench PROPERTIES LABELS bench)
endif()

# Accuracy against cost (cells × rtol) on the verification slab: a table, label "bench".
add_executable(bench_heater_tradeoff bench_heater_tradeoff.cpp)
target_link_libraries(bench_heater_tradeoff PRIVATE boilcht::heater GTest::gtest)
boilcht_warnings(bench_heater_tradeoff)
add_test(NAME heater.bench_tradeoff COMMAND bench_heater_tradeoff)
set_tests_properties(heater.bench_tradeoff PROPERTIES LABELS bench)

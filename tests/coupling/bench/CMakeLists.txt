find_package(benchmark REQUIRED)
# One benchmark executable per source; CTest label "bench" (not run by default).
function(boilcht_coupling_bench name test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE boilcht_app benchmark::benchmark fmt::fmt)
  target_compile_definitions(${name} PRIVATE CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  boilcht_warnings(${name})
  add_test(NAME ${test} COMMAND ${name} --benchmark_counters_tabular=true)
  set_tests_properties(${test} PROPERTIES LABELS bench)
endfunction()

boilcht_coupling_bench(bench_coupling coupling.bench)
boilcht_coupling_bench(bench_boiling_curve coupling.bench_boiling_curve)

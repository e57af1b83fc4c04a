# Command-line behaviour: bad input exits 2 naming the key; outputs read back as documented.
# A test that runs the boilcht executable (BOILCHT_EXE) on the shipped scenes (CASES_DIR).
function(boilcht_cli_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main fmt::fmt ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>" CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
                             CLI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}" README_PATH="${PROJECT_SOURCE_DIR}/README.md")
  boilcht_warnings(${name})
  add_dependencies(${name} boilcht)
  gtest_discover_tests(${name} TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)
endfunction()

boilcht_cli_test(test_cli_input test_bad_input.cpp)
target_sources(test_cli_input PRIVATE test_boiling_curve_cli.cpp test_resolved_scene.cpp test_collapsing_step.cpp
               test_plot.cpp test_run_messages.cpp test_laplace_jump_summary.cpp test_cost_estimate.cpp test_readme.cpp
               test_film_boiling_outputs.cpp)

add_executable(test_cli_outputs test_outputs.cpp)
target_link_libraries(test_cli_outputs PRIVATE boilcht_app GTest::gtest_main fmt::fmt
                      VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(test_cli_outputs PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_cli_outputs PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_outputs)
add_dependencies(test_cli_outputs boilcht)
gtest_discover_tests(test_cli_outputs TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

# Every scene in cases/ runs as shipped (here cut short): architecture.md, example 11.
foreach(_scene heater_exponential_ramp heater_step_power heater_pulse_table conjugate_contact subcooled_ramp dam_break
               dam_break_ale
               hydrostatic cavity_re100 static_bubble sessile_bubble power_excursion_boiling_curve)
  add_test(NAME cli.scene_smoke.${_scene}
           COMMAND boilcht run ${PROJECT_SOURCE_DIR}/cases/${_scene}.toml --quiet --overwrite
                   --out ${CMAKE_CURRENT_BINARY_DIR}/smoke/${_scene}
                   --set run.end_time_s=2e-3 --set run.output_interval_s=1e-3)
  set_tests_properties(cli.scene_smoke.${_scene} PROPERTIES LABELS cli ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT})
endforeach()

add_executable(test_scene_mapping test_scene_mapping.cpp)
target_link_libraries(test_scene_mapping PRIVATE boilcht_app boilcht_fluid_internal GTest::gtest_main)
target_include_directories(test_scene_mapping PRIVATE ${PROJECT_SOURCE_DIR}/tests/fluid)
target_compile_definitions(test_scene_mapping PRIVATE CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_scene_mapping)
gtest_discover_tests(test_scene_mapping TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS unit)

# timeseries.csv: the contract's columns in every scene, optional physics' only where it is.
boilcht_cli_test(test_cli_columns test_timeseries_columns.cpp tomlplusplus::tomlplusplus)

# Issue 27: inputs that crashed, hung or failed late, and the stop on SIGINT / SIGTERM.
boilcht_cli_test(test_cli_reliability test_reliability.cpp)

# Issue 27: 1000 seeded mutations of the shipped scenes (10 shards of 100, so that ctest -j2 spreads them).
boilcht_cli_test(test_cli_generative test_generative.cpp tomlplusplus::tomlplusplus)

# Issue 27: checkpoint and --restart equal the uninterrupted run.
boilcht_cli_test(test_cli_restart test_restart.cpp)

# Film boiling's bubble releases and cycle means (src/film_release.hpp) on synthetic series.
add_executable(test_film_release test_film_release.cpp)
target_link_libraries(test_film_release PRIVATE boilcht_app GTest::gtest_main)
boilcht_warnings(test_film_release)
gtest_discover_tests(test_film_release TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS unit)

# The stop of a phase-change run whose balances drift (src/phase_change_balance.hpp).
add_executable(test_phase_change_balance test_phase_change_balance.cpp)
target_link_libraries(test_phase_change_balance PRIVATE boilcht_app GTest::gtest_main)
boilcht_warnings(test_phase_change_balance)
gtest_discover_tests(test_phase_change_balance TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS unit)

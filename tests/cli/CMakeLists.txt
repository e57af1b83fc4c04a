# Command-line behaviour: bad input exits 2 naming the key; outputs read back as documented.
add_executable(test_cli_input test_bad_input.cpp)
target_link_libraries(test_cli_input PRIVATE GTest::gtest_main fmt::fmt)
target_compile_definitions(test_cli_input PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_input)
add_dependencies(test_cli_input boilcht)
gtest_discover_tests(test_cli_input TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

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
               hydrostatic cavity_re100 static_bubble sessile_bubble)
  add_test(NAME cli.scene_smoke.${_scene}
           COMMAND boilcht run ${PROJECT_SOURCE_DIR}/cases/${_scene}.toml --quiet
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

# Issue 27: inputs that crashed, hung or failed late, and the stop on SIGINT / SIGTERM.
add_executable(test_cli_reliability test_reliability.cpp)
target_link_libraries(test_cli_reliability PRIVATE GTest::gtest_main fmt::fmt)
target_compile_definitions(test_cli_reliability PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_reliability)
add_dependencies(test_cli_reliability boilcht)
gtest_discover_tests(test_cli_reliability TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

# Issue 27: 1000 seeded mutations of the shipped scenes (10 shards of 100, so that ctest -j2 spreads them).
add_executable(test_cli_generative test_generative.cpp)
target_link_libraries(test_cli_generative PRIVATE GTest::gtest_main fmt::fmt tomlplusplus::tomlplusplus)
target_compile_definitions(test_cli_generative PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_generative)
add_dependencies(test_cli_generative boilcht)
gtest_discover_tests(test_cli_generative TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

# Issue 27: checkpoint and --restart (heater-only scenes) equal the uninterrupted run.
add_executable(test_cli_restart test_restart.cpp)
target_link_libraries(test_cli_restart PRIVATE GTest::gtest_main fmt::fmt)
target_include_directories(test_cli_restart PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_cli_restart PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_restart)
add_dependencies(test_cli_restart boilcht)
gtest_discover_tests(test_cli_restart TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

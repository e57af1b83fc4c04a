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
target_compile_definitions(test_cli_outputs PRIVATE BOILCHT_EXE="$<TARGET_FILE:boilcht>"
                           CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_cli_outputs)
add_dependencies(test_cli_outputs boilcht)
gtest_discover_tests(test_cli_outputs TEST_PREFIX "cli." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS cli)

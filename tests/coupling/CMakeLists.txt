add_executable(test_coupling_unit test_interface_mapping.cpp)
target_link_libraries(test_coupling_unit PRIVATE boilcht::coupling GTest::gtest_main)
boilcht_warnings(test_coupling_unit)
gtest_discover_tests(test_coupling_unit TEST_PREFIX "coupling." PROPERTIES LABELS unit)

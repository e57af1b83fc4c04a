add_executable(test_coupling_unit test_interface_mapping.cpp test_boiling_onset.cpp test_boiling_curve.cpp
               test_film_boiling_reference.cpp
               test_nucleation_sites.cpp)
target_link_libraries(test_coupling_unit PRIVATE boilcht::coupling GTest::gtest_main)
boilcht_warnings(test_coupling_unit)
gtest_discover_tests(test_coupling_unit TEST_PREFIX "coupling." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS unit)

add_executable(test_coupling_verification test_conjugate_contact.cpp)
target_include_directories(test_coupling_verification PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(test_coupling_verification PRIVATE boilcht_app GTest::gtest_main fmt::fmt)
target_compile_definitions(test_coupling_verification PRIVATE CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
boilcht_warnings(test_coupling_verification)
gtest_discover_tests(test_coupling_verification TEST_PREFIX "coupling." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS verification)
target_sources(test_coupling_verification PRIVATE test_subcooled_ramp.cpp test_coupling_stability.cpp
               test_partitioned_monolithic.cpp test_boiling_curve_heater.cpp test_power_excursion.cpp)
add_subdirectory(bench)

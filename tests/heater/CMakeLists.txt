# Heater tests: unit tests (label "unit") and closed-form verification (label "verification").
# Test names are prefixed "heater." so that `ctest -R heater` selects them.
function(boilcht_heater_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE boilcht::heater GTest::gtest GTest::gtest_main)
  # Unit tests also check internal pieces (mesh grading, conductances, Jacobian).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/heater/src ${CMAKE_CURRENT_SOURCE_DIR})
  boilcht_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "heater." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS ${label} DISCOVERY_TIMEOUT 30)
endfunction()

boilcht_heater_test(test_heater_unit unit
  test_heater_mesh.cpp
  test_power_ramp.cpp
  test_conduction_operator.cpp
  test_heater_solver.cpp
  test_face_law.cpp)

boilcht_heater_test(test_heater_verification verification
  test_lumped_adiabatic.cpp
  test_slab_eigen_series.cpp
  test_two_layer_steady.cpp
  test_periodic_cosine_flux.cpp
  test_extremes.cpp)

if(BOILCHT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

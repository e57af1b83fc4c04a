# fluid tests: unit (kernel, neighbour search, operators, solvers) and verification (hydrostatic,
# conduction, Poiseuille, dam break). Benchmarks (label bench) are not run by default.
function(boilcht_fluid_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE boilcht_fluid_internal GTest::gtest_main)
  boilcht_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "fluid." PROPERTIES ENVIRONMENT ${BOILCHT_TEST_ENVIRONMENT} LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

boilcht_fluid_test(test_fluid_kernel unit)
boilcht_fluid_test(test_fluid_neighbours unit)
boilcht_fluid_test(test_fluid_operators unit)
boilcht_fluid_test(test_surface_tension unit)
boilcht_fluid_test(test_fluid_solver unit)
boilcht_fluid_test(test_wall_nucleation unit)
boilcht_fluid_test(test_fluid_verification verification)
target_compile_definitions(test_fluid_verification PRIVATE
  BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference")

if(BOILCHT_BUILD_BENCH)
  if(NOT TARGET benchmark::benchmark)
    find_package(benchmark QUIET)
  endif()
  if(TARGET benchmark::benchmark)
    add_executable(bench_fluid bench_fluid.cpp)
    target_link_libraries(bench_fluid PRIVATE boilcht_fluid_internal benchmark::benchmark)
    boilcht_warnings(bench_fluid)
    # Named without "fluid" so that `ctest -R fluid` does not pick the benchmark up.
    add_test(NAME bench_mps_dam_break COMMAND bench_fluid)
    set_tests_properties(bench_mps_dam_break PROPERTIES LABELS bench)
  endif()
  # Accuracy against cost (dam break: a/Δr × pressure tolerance; conduction: Δr × Δt factor).
  add_executable(bench_fluid_tradeoff bench_fluid_tradeoff.cpp)
  target_link_libraries(bench_fluid_tradeoff PRIVATE boilcht_fluid_internal)
  target_compile_definitions(bench_fluid_tradeoff PRIVATE BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference")
  boilcht_warnings(bench_fluid_tradeoff)
  add_test(NAME bench_mps_tradeoff COMMAND bench_fluid_tradeoff)
  set_tests_properties(bench_mps_tradeoff PROPERTIES LABELS bench ENVIRONMENT OMP_NUM_THREADS=1)
  # A step with phase change against the same step without (20k particles, one thread).
  add_executable(bench_phase_change bench_phase_change.cpp)
  target_link_libraries(bench_phase_change PRIVATE boilcht_fluid_internal)
  boilcht_warnings(bench_phase_change)
  add_test(NAME bench_mps_phase_change COMMAND bench_phase_change)
  set_tests_properties(bench_mps_phase_change PROPERTIES LABELS bench ENVIRONMENT OMP_NUM_THREADS=1)
  # Vapour properties that follow temperature against constant ones (20k particles, one thread).
  add_executable(bench_vapour_properties bench_vapour_properties.cpp)
  target_link_libraries(bench_vapour_properties PRIVATE boilcht_fluid_internal)
  boilcht_warnings(bench_vapour_properties)
  add_test(NAME bench_mps_vapour_properties COMMAND bench_vapour_properties)
  set_tests_properties(bench_mps_vapour_properties PROPERTIES LABELS bench ENVIRONMENT OMP_NUM_THREADS=1)
endif()

# Static steam bubble (issue [two-phase], Laplace law).
boilcht_fluid_test(test_static_bubble verification)
# The pressure level of a closed domain (pressure_compatibility).
boilcht_fluid_test(test_pressure_level verification)
boilcht_fluid_test(test_linear_stability verification)
boilcht_fluid_test(test_von_neumann unit)
boilcht_fluid_test(test_oscillating_drop verification)
# Hysing et al. (2009) rising bubble, case 1 (40 particles per unit length, t = 3).
boilcht_fluid_test(test_rising_bubble verification)

# MPS-MAFL (issue 5): pure advection on fixed points; graded spacing field and layout; the phases
# in the solver (lagrangian unchanged, Eulerian fixed points, ALE rules); the lid-driven cavity at
# Re = 100 against Ghia et al. (1982) in Eulerian motion; graded clouds (conduction against erf and
# the hydrostatic layer on a spacing graded 1:4 from the bottom wall).
boilcht_fluid_test(test_mafl_advection verification)
boilcht_fluid_test(test_spacing_field unit)
boilcht_fluid_test(test_film_block unit)
boilcht_fluid_test(test_mafl_solver unit)
boilcht_fluid_test(test_point_population unit)
boilcht_fluid_test(test_cavity_re100 verification)
target_compile_definitions(test_cavity_re100 PRIVATE
  BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference")
boilcht_fluid_test(test_graded_cloud verification)
# Wall contact angle (issue [two-phase]): a steam bubble resting on the bottom wall settles to the
# prescribed angle (Brackbill wall adhesion, method.md §4).
boilcht_fluid_test(test_contact_angle verification)

# Cylindrical bubble growth in superheated water (issue [phase-change], verification.md §3.3):
# the similarity solution checked, then the fluid's R(t) against it.
boilcht_fluid_test(test_bubble_growth verification)
target_compile_definitions(test_bubble_growth PRIVATE BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference"
  BOILCHT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

# ALE particle quality: the dam break in "ale" against pure Lagrangian MPS (issue 5).
boilcht_fluid_test(test_ale_particle_quality verification)

# Water and steam at 1 atm (the one property module) against the IAPWS tables.
boilcht_fluid_test(test_water_properties unit)
target_compile_definitions(test_water_properties PRIVATE
  BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference")

# Solids take the fluid partner's conductivity and viscosity: steady conduction across a vapour film.
boilcht_fluid_test(test_wall_conduction verification)
# Vapour properties that follow temperature: steady conduction across a superheated steam film.
boilcht_fluid_test(test_vapour_properties verification)
# A filled, enclosed domain has no free surface and the mean-free level (the geometry decides).
boilcht_fluid_test(test_enclosed_domain unit)
# The stable step names the limit that sets it, and follows that limit's scaling.
boilcht_fluid_test(test_time_step_limits unit)

# The key intervals shared by the solver and the scene loader.
boilcht_fluid_test(test_config_limits unit)

# The conduction phase alone on a small cloud.
boilcht_fluid_test(test_conduction_phase unit)

# The correction phase alone on a small cloud.
boilcht_fluid_test(test_correction_phase unit)

# The pressure-equation phase alone on a small cloud.
boilcht_fluid_test(test_pressure_equation_phase unit)
boilcht_fluid_test(test_phase_change verification)
boilcht_fluid_test(test_sucking_interface verification)
target_compile_definitions(test_sucking_interface PRIVATE BOILCHT_REFERENCE_DIR="${PROJECT_SOURCE_DIR}/tests/reference")
boilcht_fluid_test(test_condensing_bubble verification)

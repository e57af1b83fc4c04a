# boilcht fluid: the MPS-MAFL particle fluid. MPS core (particles, neighbour search, operators,
# pressure, walls, free surface, liquid conduction), graded layouts, the re-configuration and MAFL
# convection phases, and the liquid–vapour interface. Depends on no other boilcht module.
add_library(boilcht_fluid
  src/properties/water_properties.cpp
  src/setup.cpp
  src/spacing_field.cpp
  src/neighbour_search.cpp
  src/operators.cpp
  src/surface_tension.cpp
  src/pressure_poisson.cpp
  src/pressure_solver_hypre.cpp
  src/mafl_convection.cpp
  src/reconfiguration.cpp
  src/convection_phase.cpp
  src/point_population.cpp
  src/fluid_solver.cpp
  src/neighbour_update.cpp
  src/number_density.cpp
  src/free_surface.cpp
  src/interface_particles.cpp
  src/capillary_jump.cpp
  src/conduction.cpp
  src/viscous_prediction.cpp
  src/pressure_equation.cpp
  src/pressure_correction.cpp
  src/collisions.cpp
  src/ale_phases.cpp
  src/state_check.cpp
  src/time_step_limits.cpp)
add_library(boilcht::fluid ALIAS boilcht_fluid)
target_include_directories(boilcht_fluid
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(boilcht_fluid PUBLIC cxx_std_20)
target_link_libraries(boilcht_fluid
  PRIVATE Eigen3::Eigen SuiteSparse::cholmod HYPRE::HYPRE OpenMP::OpenMP_CXX)
boilcht_warnings(boilcht_fluid)

# Internal headers for the unit tests of the operators, neighbour search and solvers.
add_library(boilcht_fluid_internal INTERFACE)
target_include_directories(boilcht_fluid_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(boilcht_fluid_internal INTERFACE boilcht_fluid Eigen3::Eigen OpenMP::OpenMP_CXX)


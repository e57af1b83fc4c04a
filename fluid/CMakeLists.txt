# boilcht fluid: the MPS-MAFL particle fluid. Depends on no other boilcht module.
# fluid/src in folders by what the seed's step is made of: particles and operators, the Lagrangian
# phase, the liquid–vapour interface, the ALE phases (re-configuration, MAFL convection, point
# population), water properties; the solver (fluid_solver*.cpp and its checks) calls them in order.
add_library(boilcht_fluid
  src/properties/water_properties.cpp
  src/properties/vapour_properties.cpp
  src/particles/setup.cpp
  src/particles/spacing_field.cpp
  src/particles/neighbour_search.cpp
  src/particles/operators.cpp
  src/particles/number_density.cpp
  src/lagrangian/viscous_prediction.cpp
  src/lagrangian/pressure_poisson.cpp
  src/lagrangian/pressure_solver_hypre.cpp
  src/lagrangian/pressure_equation.cpp
  src/lagrangian/pressure_correction.cpp
  src/lagrangian/free_surface.cpp
  src/lagrangian/collisions.cpp
  src/lagrangian/conduction.cpp
  src/interface/interface_particles.cpp
  src/interface/capillary_jump.cpp
  src/interface/surface_tension.cpp
  src/ale/reconfiguration.cpp
  src/ale/convection_phase.cpp
  src/ale/mafl_convection.cpp
  src/ale/point_population.cpp
  src/phase_change/interface_geometry.cpp
  src/phase_change/evaporation.cpp
  src/nucleation/vapour_cap.cpp
  src/nucleation/wall_bubbles.cpp
  src/config_limits.cpp
  src/fluid_solver.cpp
  src/ale_phases.cpp
  src/neighbour_update.cpp
  src/state_check.cpp
  src/time_step_limits.cpp)
add_library(boilcht::fluid ALIAS boilcht_fluid)
target_include_directories(boilcht_fluid
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(boilcht_fluid PUBLIC cxx_std_20)
target_link_libraries(boilcht_fluid
  PRIVATE Eigen3::Eigen SuiteSparse::cholmod HYPRE::HYPRE OpenMP::OpenMP_CXX fmt::fmt)
boilcht_warnings(boilcht_fluid)

# Internal headers for the unit tests of the operators, neighbour search and solvers.
add_library(boilcht_fluid_internal INTERFACE)
target_include_directories(boilcht_fluid_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(boilcht_fluid_internal INTERFACE boilcht_fluid Eigen3::Eigen OpenMP::OpenMP_CXX)


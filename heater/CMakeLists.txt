# boilcht heater: 2-D layered transient conduction integrated with CVODE (BDF).
# Public surface: include/boilcht/heater/heater.hpp. Everything in src/ is internal; the heater
# tests reach the internal headers through the BUILD_INTERFACE include of src/ below.
add_library(boilcht_heater
  src/power_ramp.cpp
  src/heater_mesh.cpp
  src/config_checks.cpp
  src/csc_matrix.cpp
  src/conduction_operator.cpp
  src/line_preconditioner.cpp
  src/cvode_integrator.cpp
  src/energy_ledger.cpp
  src/heater_solver.cpp)
add_library(boilcht::heater ALIAS boilcht_heater)
target_include_directories(boilcht_heater
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(boilcht_heater PUBLIC cxx_std_20)
target_link_libraries(boilcht_heater PRIVATE
  SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixsparse SUNDIALS::sunmatrixband SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsolklu SUNDIALS::sunlinsolband SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolspgmr)
boilcht_warnings(boilcht_heater)

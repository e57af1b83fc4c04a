# boilcht coupling: the only library that sees both the heater and the fluid.
add_library(boilcht_coupling
  src/interface_mapping.cpp
  src/wall_exchanger.cpp
  src/window_pair.cpp
  src/serial_explicit.cpp
  src/serial_implicit.cpp
  src/coupling_scheme.cpp
  src/boiling_onset.cpp
  src/wall_water_properties.cpp
  src/boiling_curve.cpp
  src/film_boiling_reference.cpp
  src/nucleation_sites.cpp)
add_library(boilcht::coupling ALIAS boilcht_coupling)
target_include_directories(boilcht_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(boilcht_coupling PUBLIC cxx_std_20)
target_link_libraries(boilcht_coupling PUBLIC boilcht::heater boilcht::fluid PRIVATE fmt::fmt)
boilcht_warnings(boilcht_coupling)

# boilcht coupling: the only library that sees both the heater and the fluid.
add_library(boilcht_coupling
  src/interface_mapping.cpp)
add_library(boilcht::coupling ALIAS boilcht_coupling)
target_include_directories(boilcht_coupling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(boilcht_coupling PUBLIC cxx_std_20)
boilcht_warnings(boilcht_coupling)

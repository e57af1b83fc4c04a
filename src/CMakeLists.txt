# The boilcht executable: command line, scene loading, the run driver and output.
# `boilcht plot` carries its matplotlib script inside the binary.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_timeseries.py BOILCHT_PLOT_SCRIPT)
configure_file(plot/plot_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS plot/plot_timeseries.py)

add_library(boilcht_app STATIC
  scene_reader.cpp
  scene.cpp
  scene_fluid.cpp
  scene_nucleation.cpp
  scene_boiling_curve.cpp
  power_table_csv.cpp
  radial_profile_csv.cpp
  cost_estimate.cpp
  resource_estimate.cpp
  stop_signal.cpp
  simulation.cpp
  boiling_curve_run.cpp
  nucleation_run.cpp
  phase_change_balance.cpp
  first_crossing_time.cpp
  laplace_jump.cpp
  bottom_wall_columns.cpp
  film_release.cpp
  sanity_warnings.cpp
  run_log.cpp
  progress.cpp
  output/atomic_file.cpp
  output/checkpoint_file.cpp
  output/pvd_collection.cpp
  output/timeseries.cpp
  output/vtk_xml_file.cpp
  output/heater_frame.cpp
  output/fluid_frame.cpp
  output/summary.cpp
  output/output_folder.cpp
  plot/plot_run.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/plot_script.cpp)
target_include_directories(boilcht_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(boilcht_app PUBLIC BOILCHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(boilcht_app PUBLIC boilcht::heater boilcht::fluid boilcht::coupling tomlplusplus::tomlplusplus fmt::fmt
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
boilcht_warnings(boilcht_app)

add_executable(boilcht main.cpp)
target_link_libraries(boilcht PRIVATE boilcht_app CLI11::CLI11 OpenMP::OpenMP_CXX)
boilcht_warnings(boilcht)

# Each module owns a subfolder of tests; labels: unit, verification, cli, bench (not run by default).
foreach(_dir heater fluid coupling cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

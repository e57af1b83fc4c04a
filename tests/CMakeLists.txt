# ctest -j2 runs two tests at once on a 2-core machine: one OpenMP thread per test (tests that
# measure thread independence set their thread counts themselves). Oversubscribed OpenMP spins
# made tests up to 100x slower here.
set(BOILCHT_TEST_ENVIRONMENT "OMP_NUM_THREADS=1")

# Each module owns a subfolder of tests; labels: unit, verification, cli, bench (not run by default).
foreach(_dir heater fluid coupling cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

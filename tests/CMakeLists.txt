find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the shipped configs and reference data.
set(MIXSPH_TEST_DEFS MIXSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(unit_tests
  unit/test_kernel.cpp unit/test_neighbours.cpp unit/test_eos.cpp unit/test_water_rates.cpp
  unit/test_config.cpp unit/test_determinism.cpp unit/test_drucker_prager.cpp
  unit/test_coupling.cpp unit/test_deposit.cpp unit/test_manifest.cpp)
target_link_libraries(unit_tests PRIVATE mixsph_runtime mixsph_tools mixsph_jobs GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE ${MIXSPH_TEST_DEFS})
# ctest -j2 runs two tests at once: one OpenMP thread each, so two tests do not put
# four spinning threads on two cores. The determinism tests set their own counts.
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

add_executable(validation_tests validation/test_hydrostatic.cpp validation/test_dam_break.cpp
  validation/test_soil_layer.cpp validation/test_dry_collapse.cpp
  validation/test_submerged_layer.cpp validation/test_seepage.cpp
  validation/test_submerged_collapse.cpp)
target_link_libraries(validation_tests PRIVATE mixsph_runtime GTest::gtest_main)
target_compile_definitions(validation_tests PRIVATE ${MIXSPH_TEST_DEFS})
# (DISCOVERY_TIMEOUT before PROPERTIES: after it, it ends the property list and the
# ENVIRONMENT that follows is lost)
gtest_discover_tests(validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 900
  ENVIRONMENT OMP_NUM_THREADS=1)

# The binary as users run it (exit codes, run directory, frame schema read by h5py).
add_test(NAME system.cli COMMAND /usr/bin/python3 -m unittest -v test_cli
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
set_tests_properties(system.cli PROPERTIES LABELS system TIMEOUT 600
  ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

add_test(NAME system.restart COMMAND /usr/bin/python3 -m unittest -v test_restart
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
set_tests_properties(system.restart PROPERTIES LABELS system TIMEOUT 1200
  ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

add_test(NAME system.extract COMMAND /usr/bin/python3 -m unittest -v test_extract
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
set_tests_properties(system.extract PROPERTIES LABELS system TIMEOUT 900
  ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

add_test(NAME system.jobs COMMAND /usr/bin/python3 -m unittest -v test_jobs
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
set_tests_properties(system.jobs PROPERTIES LABELS system TIMEOUT 900
  ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# starts its own one-node SLURM (needs root and tools/bootstrap.sh --tests; skips and
# says why otherwise)
add_test(NAME system.slurm COMMAND /usr/bin/python3 -m unittest -v test_slurm
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
set_tests_properties(system.slurm PROPERTIES LABELS system TIMEOUT 900 RUN_SERIAL TRUE
  ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

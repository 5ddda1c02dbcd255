find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the shipped configs and reference data.
set(MIXSPH_TEST_DEFS MIXSPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(unit_tests
  unit/test_kernel.cpp unit/test_neighbours.cpp unit/test_eos.cpp unit/test_water_rates.cpp
  unit/test_config.cpp unit/test_determinism.cpp unit/test_drucker_prager.cpp unit/test_soil_rates.cpp
  unit/test_coupling.cpp unit/test_deposit.cpp unit/test_manifest.cpp
  unit/test_stress_smoothing.cpp unit/test_terzaghi_series.cpp unit/test_thread_split.cpp
  unit/test_conservation.cpp unit/test_child_process.cpp
  unit/test_machine_load.cpp unit/test_step_timings.cpp unit/test_initial_state.cpp
  unit/test_start_or_resume.cpp)
target_link_libraries(unit_tests PRIVATE mixsph_runtime mixsph_extract mixsph_jobs GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE ${MIXSPH_TEST_DEFS})
# ctest -j2 runs two tests at once: one OpenMP thread each, so two tests do not put
# four spinning threads on two cores. The determinism tests set their own counts.
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)

# The longest tests first: on a clean clone CTest has no cost data and starts tests in
# the order they were discovered, and the fine consolidation column (about 6 min) and
# the collapse cases should not be the tail of a 2-core run.
add_executable(validation_tests validation/test_consolidation.cpp
  validation/test_submerged_collapse.cpp validation/test_hydrostatic.cpp
  validation/test_dam_break.cpp validation/test_soil_layer.cpp validation/test_dry_collapse.cpp
  validation/test_submerged_layer.cpp validation/test_seepage.cpp
  validation/test_channel_flow.cpp validation/test_floor_friction.cpp)
target_link_libraries(validation_tests PRIVATE mixsph_runtime mixsph_extract GTest::gtest_main)
target_compile_definitions(validation_tests PRIVATE ${MIXSPH_TEST_DEFS})
# (DISCOVERY_TIMEOUT before PROPERTIES: after it, it ends the property list and the
# ENVIRONMENT that follows is lost). The timeout only turns a hang into a failure: the
# fine consolidation column took 677 s of its 900 with the suite pinned to one busy core
# (taskset -c 0, -j2), so it is 2400, room for a core twice as slow again.
gtest_discover_tests(validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 2400
  ENVIRONMENT OMP_NUM_THREADS=1)

# System tests: tests/system/test_<name>.py run by Debian's python3 against the built
# binary, as users run it. Extra arguments are further test properties.
function(add_system_test name timeout)
  add_test(NAME system.${name} COMMAND /usr/bin/python3 -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/system)
  set_tests_properties(system.${name} PROPERTIES LABELS system TIMEOUT ${timeout} ${ARGN}
    ENVIRONMENT "MIXSPH_BIN=$<TARGET_FILE:mixsph>;MIXSPH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

# exit codes, run directory, frame schema read by h5py
add_system_test(cli 600)
add_system_test(restart 1200)
add_system_test(extract 900)
add_system_test(surface 300)
# the Python package (python/mixsph) against `mixsph extract` on the same frames
add_system_test(python 300)
# ParaView (pvbatch) opens a two-phase run's frames.xdmf and interpolates it as extract
# probe does; skipped, saying so, where ParaView is not installed (docs/outputs.md)
add_system_test(paraview 300)
# docs/examples/: the worked example runs, so that it cannot rot
add_system_test(examples 300)
add_system_test(jobs 900)
# symlinks out of a run directory or campaign root, files that are not YAML, the umask
add_system_test(untrusted_paths 600)
# mutated configs, manifests and frames from a fixed seed: exit 0 or 2, nothing else
add_system_test(fuzz_input 600)
# starts its own one-node SLURM (needs root and tools/bootstrap.sh --tests; skips and
# says why otherwise)
add_system_test(slurm 900 RUN_SERIAL TRUE)

# Every #include points down a layer (the table is in tools/check_layers.py); the
# self-test shows the check finds an upward and a sideways include.
add_test(NAME layers COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py
         ${CMAKE_SOURCE_DIR})
add_test(NAME layers.self_test
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py --self-test)
set_tests_properties(layers layers.self_test PROPERTIES LABELS lint)

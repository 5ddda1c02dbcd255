# runtime: one run of one case (the run loop, its directory, checkpoints, restart) and
# the subcommands that work on one case or file: check, inspect, bench.
add_library(mixsph_runtime STATIC bench_command.cpp case_plan.cpp check_command.cpp
  checkpoint_store.cpp inspect.cpp progress.cpp resume.cpp run_directory.cpp run_lock.cpp
  runner.cpp start_or_resume.cpp)
add_dependencies(mixsph_runtime mixsph_git_revision) # includes mixsph/build_info.hpp
target_include_directories(mixsph_runtime PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(mixsph_runtime PUBLIC mixsph_io mixsph_os mixsph_core spdlog::spdlog)

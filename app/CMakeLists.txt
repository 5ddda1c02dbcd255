# app: the mixsph binary (docs/cli.md): its entry and each subcommand's options. Parses
# the command line and hands over to the library that does the work.
add_executable(mixsph main.cpp option_checks.cpp option_scope.cpp version_text.cpp
  run_subcommand.cpp check_subcommand.cpp inspect_subcommand.cpp extract_subcommand.cpp
  bench_subcommand.cpp jobs_subcommand.cpp)
add_dependencies(mixsph mixsph_git_revision) # includes mixsph/build_info.hpp
target_link_libraries(mixsph PRIVATE mixsph_runtime mixsph_extract mixsph_jobs CLI11::CLI11)
# the binary is build/mixsph (docs/cli.md), whatever the generator
set_target_properties(mixsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# jobs: campaigns of cases as a queue (docs/jobs.md). Runs `mixsph run` processes and
# reads their run directories; knows nothing of SPH.
add_library(mixsph_jobs STATIC manifest.cpp case_lock.cpp case_record.cpp case_state.cpp json_file.cpp
  queue_runner.cpp status_report.cpp slurm_script.cpp jobs_command.cpp)
add_dependencies(mixsph_jobs mixsph_git_revision) # includes mixsph/build_info.hpp
target_include_directories(mixsph_jobs PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(mixsph_jobs PUBLIC mixsph_io mixsph_os mixsph_runtime spdlog::spdlog)

# Google Benchmark program: ns per particle-step of the solver's step (docs/performance.md).
add_executable(mixsph_bench bench_step.cpp)
target_link_libraries(mixsph_bench PRIVATE mixsph_core benchmark::benchmark)
set_target_properties(mixsph_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(mixsph_bench_checkpoint bench_checkpoint.cpp)
target_link_libraries(mixsph_bench_checkpoint PRIVATE mixsph_runtime benchmark::benchmark)
set_target_properties(mixsph_bench_checkpoint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# os: the process and the machine it runs on (signals, host name, load, child
# processes). Below runtime and jobs, which both use it; knows nothing of mixsph.
add_library(mixsph_os STATIC child_process.cpp host_name.cpp machine_load.cpp signals.cpp)
target_include_directories(mixsph_os PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_os PUBLIC OpenMP::OpenMP_CXX) # omp_get_num_procs: the usable cores

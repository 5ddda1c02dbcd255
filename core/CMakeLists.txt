# core: the physics. Knows nothing of files, YAML, logging, signals or queues.
# sph/ the method (kernel, cells, pair loop); water/, soil/, coupling/ one phase each.
add_library(mixsph_core STATIC
  sph/cell_grid.cpp sph/cell_sort.cpp
  coupling/soil_water_pairs.cpp
  case_builder.cpp diagnostics.cpp output_fields.cpp particles.cpp scratch.cpp
  simulation_water.cpp simulation_soil.cpp simulation_platen.cpp
  simulation_coupling.cpp
  simulation.cpp stability.cpp)
target_include_directories(mixsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)

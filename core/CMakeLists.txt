# core: the physics. Knows nothing of files, YAML, logging, signals or queues.
add_library(mixsph_core STATIC
  case_builder.cpp cell_grid.cpp cell_sort.cpp diagnostics.cpp soil_water_pairs.cpp output_fields.cpp particles.cpp scratch.cpp
  simulation_water.cpp simulation_soil.cpp simulation_platen.cpp
  simulation_coupling.cpp
  simulation.cpp stability.cpp)
target_include_directories(mixsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)

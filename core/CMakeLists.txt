# core: the physics. Knows nothing of files, YAML, logging, signals or queues.
# sph/ the method (kernel, cells, pair loop); water/, soil/, coupling/ one phase each;
# here the state, the case, and Simulation, which orders the phases' passes.
add_library(mixsph_core STATIC
  sph/cell_grid.cpp sph/cell_sort.cpp
  water/water_phase.cpp water/water_scratch.cpp
  soil/soil_phase.cpp soil/platen.cpp soil/soil_scratch.cpp
  coupling/coupling.cpp coupling/coupling_scratch.cpp coupling/soil_water_pairs.cpp
  case_builder.cpp diagnostics.cpp output_fields.cpp particles.cpp simulation.cpp stability.cpp)
target_include_directories(mixsph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)

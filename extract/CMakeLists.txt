# extract: post-run extraction (docs/tools.md) from a run's frames, or a campaign's runs;
# linked into the mixsph binary. The field pictures are drawn by tools/plot_field.py.
add_library(mixsph_extract STATIC csv_format.cpp deposit.cpp run_reader.cpp runout.cpp campaign_runout.cpp campaign_table.cpp consolidation.cpp pore_pressure.cpp probe.cpp extract_command.cpp)
target_include_directories(mixsph_extract PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_extract PUBLIC mixsph_jobs mixsph_io mixsph_os mixsph_core)
target_compile_definitions(mixsph_extract PRIVATE MIXSPH_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")

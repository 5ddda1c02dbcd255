# tools/extract: post-run extraction (docs/tools.md), linked into the mixsph binary.
add_library(mixsph_tools STATIC csv_format.cpp deposit.cpp run_reader.cpp runout.cpp campaign_runout.cpp consolidation.cpp pore_pressure.cpp extract_command.cpp)
target_include_directories(mixsph_tools PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mixsph_tools PUBLIC mixsph_jobs mixsph_io mixsph_core)
target_compile_definitions(mixsph_tools PRIVATE MIXSPH_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")

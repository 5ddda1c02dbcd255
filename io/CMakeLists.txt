# io: configs, files and their schemas. Knows the schema, not the physics.
find_package(OpenSSL REQUIRED)
add_library(mixsph_io STATIC atomic_file.cpp file_bytes.cpp case_config.cpp config.cpp config_schema.cpp config_table.cpp
  checkpoint.cpp links_out.cpp frame_reader.cpp frame_writer.cpp hdf5_handle.cpp series_writer.cpp sha256.cpp status_writer.cpp)
target_include_directories(mixsph_io PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(mixsph_io PUBLIC mixsph_core yaml-cpp hdf5::hdf5 nlohmann_json::nlohmann_json
  OpenSSL::Crypto)

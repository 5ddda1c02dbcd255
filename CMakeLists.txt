cmake_minimum_required(VERSION 3.20)
project(mixsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIXSPH_NATIVE "Tune for the build machine (-march=native)" ON)
option(MIXSPH_BUILD_TESTS "Build the test suite" ON)
option(MIXSPH_BUILD_BENCH "Build the benchmark program" ON)

# -O3 for Release; -fno-math-errno lets GCC inline sqrt in the pair loops (4-5x on
# them). We do NOT use -ffast-math: it would let the compiler reassociate sums, and
# bit-identical results across thread counts and restarts rely on a fixed order.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -fno-math-errno)
# Functions on 64-byte lines and loop heads on 128: without the first the water rates loop
# ran 40% slower in one build and not the next, as code elsewhere in the binary grew or
# shrank (the same object file, moved); with loops on 64 only, the drag step's loop was 8%
# slower in two of four layouts, and on 128 in none (docs/performance.md, "Findings that
# shape the code").
add_compile_options(-falign-functions=64 -falign-loops=128)
if(MIXSPH_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

# Provenance compiled into the binary (mixsph --version, checkpoints, status.json). The
# git revision is read at every build, not at configure time: a rebuild after a pull or a
# commit must not stamp runs with the revision cmake happened to see first.
configure_file(${CMAKE_SOURCE_DIR}/runtime/build_info.hpp.in
  ${CMAKE_BINARY_DIR}/generated/mixsph/build_info.hpp @ONLY)
set(MIXSPH_GIT_REVISION_HEADER ${CMAKE_BINARY_DIR}/generated/mixsph/git_revision.hpp)
add_custom_target(mixsph_git_revision ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${MIXSPH_GIT_REVISION_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_git_revision.cmake
  BYPRODUCTS ${MIXSPH_GIT_REVISION_HEADER}
  COMMENT "git revision for build_info.hpp")

# Lower layers first; tools/check_layers.py holds the layer table and checks every
# #include against it (the layers test).
add_subdirectory(os)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(runtime)
add_subdirectory(jobs)
add_subdirectory(extract)
add_subdirectory(app)

if(MIXSPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

if(MIXSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

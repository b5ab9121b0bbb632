# bilateral_bench: benchmark programs (not tests; their figures go to docs/performance.md).
cmake_minimum_required(VERSION 3.16)
project(bilateral_bench LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(bilateral_core REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_components REQUIRED)
find_package(Boost REQUIRED)
get_filename_component(REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE bilateral_core::bilateral_io Boost::boost)
target_compile_definitions(bench_planner PRIVATE BILATERAL_MOVINGAI_DIR="${REPO_ROOT}/tests/data/movingai")

add_executable(bench_latency bench_latency.cpp)
target_link_libraries(bench_latency PRIVATE bilateral_components::bilateral_app)
target_compile_definitions(bench_latency PRIVATE BILATERAL_CONFIG_DIR="${REPO_ROOT}/config"
  BILATERAL_BIN_DIR="${CMAKE_INSTALL_PREFIX}/bin")

install(TARGETS bench_planner bench_latency RUNTIME DESTINATION bin)

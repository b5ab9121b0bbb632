# bilateral_bench: benchmark programs (not tests; their figures go to docs/performance.md).
cmake_minimum_required(VERSION 3.16)
project(bilateral_bench VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
find_package(bilateral_core REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_components REQUIRED)
find_package(bilateral_config REQUIRED)
find_package(Boost REQUIRED)

add_executable(bench_planner bench_planner.cpp reference_jps.cpp)
target_link_libraries(bench_planner PRIVATE bilateral_core::bilateral_io Boost::boost)
# The Moving AI maps as bilateral_core installs them.
target_compile_definitions(bench_planner PRIVATE BILATERAL_MOVINGAI_DIR="${bilateral_core_MOVINGAI_DIR}")

add_executable(bench_latency bench_latency.cpp)
target_link_libraries(bench_latency PRIVATE bilateral_components::bilateral_app bilateral_components::bilateral_shells)
target_compile_definitions(bench_latency PRIVATE BILATERAL_CONFIG_DIR="${bilateral_config_SHARE_DIR}"
  BILATERAL_BIN_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}")

bilateral_install_package(TARGETS bench_planner bench_latency)

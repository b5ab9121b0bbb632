# bilateral_core: the algorithm core (no DDS, no files, no clock) and bilateral_io (map and
# config files), plus the planner command-line tool. Its tests (test/) need only the core.
cmake_minimum_required(VERSION 3.16)
project(bilateral_core VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(bilateral_core SHARED
  src/geometry.cpp src/obstacle_map.cpp src/travel_weight.cpp src/astar.cpp src/jump_point_search.cpp
  src/setpoint_selector.cpp src/position_controller.cpp src/quadrotor_model.cpp src/contact.cpp src/disc_connectivity.cpp src/operator_logic.cpp
  src/simulated_operator.cpp src/safety_limits.cpp src/stream_watchdog.cpp src/param_decl.cpp src/node_array.cpp
  src/landmarks.cpp)
target_include_directories(bilateral_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_core PUBLIC Eigen3::Eigen)
# Calls between the core's own functions (the planner's jump helpers) may be inlined: nothing
# interposes them (measured: bench_planner, the jump helpers were called through the PLT).
target_compile_options(bilateral_core PRIVATE -fno-semantic-interposition)

add_library(bilateral_io SHARED src/io/yaml_access.cpp src/io/map_io.cpp)
target_link_libraries(bilateral_io PUBLIC bilateral_core yaml-cpp)

add_executable(bilateral_planner tools/bilateral_planner.cpp)
target_link_libraries(bilateral_planner PRIVATE bilateral_io)

install(DIRECTORY include/ DESTINATION include)
# The Moving AI benchmark maps with their optimal lengths (the tests' independent reference,
# also read by bench_planner).
install(DIRECTORY test/data/movingai DESTINATION share/bilateral_core)
bilateral_install_package(TARGETS bilateral_core bilateral_io bilateral_planner DEPENDENCIES Eigen3 yaml-cpp
  EXTRA_CONFIG "set(bilateral_core_MOVINGAI_DIR \"\${PACKAGE_PREFIX_DIR}/share/bilateral_core/movingai\")")

if(BUILD_TESTING)
  set(MOVINGAI_DIR "${CMAKE_CURRENT_SOURCE_DIR}/test/data/movingai")
  bilateral_add_gtest(test_astar_thesis_example SOURCES test/test_astar_thesis_example.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_movingai SOURCES test/test_movingai.cpp LIBS bilateral_io DEFINES MOVINGAI_DIR="${MOVINGAI_DIR}")
  bilateral_add_gtest(test_door_room_planning SOURCES test/test_door_room_planning.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_open_list SOURCES test/test_open_list.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_disc_connectivity SOURCES test/test_disc_connectivity.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_stream_watchdog SOURCES test/test_stream_watchdog.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_astar_optimality SOURCES test/test_astar_optimality.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_incremental_r_s SOURCES test/test_incremental_r_s.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_setpoint_selector SOURCES test/test_setpoint_selector.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_controller_and_model SOURCES test/test_controller_and_model.cpp LIBS bilateral_core)
  bilateral_add_gtest(test_operator_logic SOURCES test/test_operator_logic.cpp LIBS bilateral_core)
endif()

# bilateral_core: the algorithm core (no DDS, no files, no clock) and bilateral_io (map and
# config files), plus the planner command-line tool.
cmake_minimum_required(VERSION 3.16)
project(bilateral_core VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(bilateral_core SHARED
  src/geometry.cpp src/obstacle_map.cpp src/travel_weight.cpp src/astar.cpp
  src/setpoint_selector.cpp src/position_controller.cpp src/quadrotor_model.cpp src/operator_logic.cpp
  src/simulated_operator.cpp src/safety_limits.cpp)
target_include_directories(bilateral_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_core PUBLIC Eigen3::Eigen)
target_compile_options(bilateral_core PRIVATE -Wall -Wextra)

add_library(bilateral_io SHARED src/io/yaml_access.cpp src/io/map_io.cpp)
target_link_libraries(bilateral_io PUBLIC bilateral_core yaml-cpp)
target_compile_options(bilateral_io PRIVATE -Wall -Wextra)

add_executable(bilateral_planner tools/bilateral_planner.cpp)
target_link_libraries(bilateral_planner PRIVATE bilateral_io)
target_compile_options(bilateral_planner PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS bilateral_core bilateral_io EXPORT bilateral_coreTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bilateral_planner EXPORT bilateral_coreTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT bilateral_coreTargets NAMESPACE bilateral_core:: DESTINATION share/bilateral_core/cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/bilateral_coreConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_coreConfig.cmake" INSTALL_DESTINATION share/bilateral_core/cmake)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_coreConfig.cmake" DESTINATION share/bilateral_core/cmake)

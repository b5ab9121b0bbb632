# bilateral_components: one executable per block of the architecture (DESIGN.md), each a thin
# DDS adapter around bilateral_core, plus the mission monitor and the Monte Carlo runner.
cmake_minimum_required(VERSION 3.16)
project(bilateral_components VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(bilateral_core REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_protocols REQUIRED)

set(CONFIG_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../config" CACHE PATH "Root of config/")
get_filename_component(CONFIG_ROOT "${CONFIG_ROOT}" ABSOLUTE)

add_library(bilateral_app SHARED src/scenario.cpp src/convert.cpp src/component.cpp src/params.cpp src/lockstep.cpp
  src/target_analysis.cpp src/trial_referee.cpp src/run_summary.cpp)
target_include_directories(bilateral_app PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_app PUBLIC bilateral_core::bilateral_io bilateral_dds::bilateral_dds)
target_compile_definitions(bilateral_app PRIVATE BILATERAL_CONFIG_DIR="${CMAKE_INSTALL_PREFIX}/share/bilateral_components/config")
target_compile_options(bilateral_app PRIVATE -Wall -Wextra)

set(COMPONENTS path_generator setpoint_selector position_controller parameter_handler task_manager
  feedback_generator uav_sim operator_sim mission_monitor monte_carlo)
foreach(c ${COMPONENTS})
  add_executable(${c} apps/${c}.cpp)
  target_link_libraries(${c} PRIVATE bilateral_app)
  target_compile_options(${c} PRIVATE -Wall -Wextra)
endforeach()
# monte_carlo shards its trials over MPI ranks when started by mpirun (Open MPI from Debian).
option(BILATERAL_WITH_MPI "monte_carlo with MPI (mpirun -n N monte_carlo ...)" ON)
if(BILATERAL_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(monte_carlo PRIVATE MPI::MPI_CXX)
    target_compile_definitions(monte_carlo PRIVATE BILATERAL_WITH_MPI)
  else()
    message(WARNING "MPI not found: monte_carlo runs on threads only (launch_scripts/setup.sh installs Open MPI)")
  endif()
endif()
# The simulated operator can wear emulated devices (--devices): it speaks their protocols.
target_link_libraries(operator_sim PRIVATE bilateral_protocols::bilateral_protocols)

include(GNUInstallDirs)
install(TARGETS bilateral_app EXPORT bilateral_componentsTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${COMPONENTS} EXPORT bilateral_componentsTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${CONFIG_ROOT}/components" "${CONFIG_ROOT}/scenarios" DESTINATION share/bilateral_components/config)
install(EXPORT bilateral_componentsTargets NAMESPACE bilateral_components:: DESTINATION share/bilateral_components/cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/bilateral_componentsConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_componentsConfig.cmake" INSTALL_DESTINATION share/bilateral_components/cmake)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_componentsConfig.cmake" DESTINATION share/bilateral_components/cmake)

# bilateral_components: one executable per block of the architecture, each a thin DDS adapter
# around bilateral_core, plus the mission monitor and the Monte Carlo runner; bilateral_app
# holds what they share (scenarios, parameter loading, the referee, the lockstep runner).
cmake_minimum_required(VERSION 3.16)
project(bilateral_components VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

find_package(bilateral_core REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_protocols REQUIRED)
find_package(bilateral_device_emulation REQUIRED)
find_package(bilateral_config REQUIRED)

# The node classes (src/nodes, include/bilateral_nodes): every component's behaviour without DDS,
# shared by the executables (thin shells), the lockstep runner and the unit tests.
set(NODES setpoint_selector_node position_controller_node uav_sim_node path_generator_node parameter_handler_node
  feedback_generator_node task_manager_node operator_sim_node mission_monitor_node supervision_router lockstep_bus)
set(NODE_SOURCES)
foreach(n ${NODES})
  list(APPEND NODE_SOURCES src/nodes/${n}.cpp)
endforeach()
add_library(bilateral_app SHARED src/scenario.cpp src/convert.cpp src/component.cpp src/params.cpp src/lockstep.cpp
  src/target_analysis.cpp src/trial_referee.cpp src/run_summary.cpp src/param_tables.cpp src/param_values.cpp
  src/launch_manifest.cpp src/parameter_decls.cpp src/parameter_service.cpp src/dds_binder.cpp src/table_options.cpp
  ${NODE_SOURCES})
target_include_directories(bilateral_app PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_app PUBLIC bilateral_core::bilateral_io bilateral_dds::bilateral_dds)
# Default parameter files and scenarios: the installed ones of bilateral_config.
target_compile_definitions(bilateral_app PRIVATE BILATERAL_CONFIG_DIR="${bilateral_config_SHARE_DIR}")

# The components' DDS shells (src/shells): each executable's main() is one call into this
# library, and bilateral_container runs several of them in one process.
set(SHELLS uav_sim path_generator setpoint_selector position_controller parameter_handler task_manager
  feedback_generator operator_sim)
set(SHELL_SOURCES src/shells/registry.cpp)
foreach(c ${SHELLS})
  list(APPEND SHELL_SOURCES src/shells/${c}_shell.cpp)
endforeach()
add_library(bilateral_shells SHARED ${SHELL_SOURCES})
target_link_libraries(bilateral_shells PUBLIC bilateral_app PRIVATE bilateral_protocols::bilateral_protocols
  bilateral_device_emulation::bilateral_device_emulation)

set(COMPONENTS ${SHELLS} mission_monitor monte_carlo bilateral_params bilateral_launch_plan bilateral_container
  fleet_scenarios supervision_router)
foreach(c ${COMPONENTS})
  add_executable(${c} apps/${c}.cpp)
  target_link_libraries(${c} PRIVATE bilateral_app bilateral_shells)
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

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_app bilateral_shells ${COMPONENTS} DEPENDENCIES bilateral_core bilateral_dds bilateral_config)

if(BUILD_TESTING)
  set(cfg "${bilateral_config_SHARE_DIR}")
  bilateral_add_gtest(test_trial_referee SOURCES test/test_trial_referee.cpp LIBS bilateral_app)
  # The nodes log as the components do (info); thousands of simulated trials only need warnings.
  bilateral_add_gtest(test_lockstep SOURCES test/test_lockstep.cpp LIBS bilateral_app DEFINES CONFIG_DIR="${cfg}"
    ENVIRONMENT "BILATERAL_LOG_LEVEL=warn")
  bilateral_add_gtest(test_nodes SOURCES test/test_nodes.cpp LIBS bilateral_app DEFINES CONFIG_DIR="${cfg}"
    ENVIRONMENT "BILATERAL_LOG_LEVEL=warn")
  bilateral_add_gtest(test_fleet_nodes SOURCES test/test_fleet_nodes.cpp LIBS bilateral_app DEFINES CONFIG_DIR="${cfg}"
    ENVIRONMENT "BILATERAL_LOG_LEVEL=warn")
  bilateral_add_gtest(test_supervision_router SOURCES test/test_supervision_router.cpp LIBS bilateral_app
    ENVIRONMENT "BILATERAL_LOG_LEVEL=warn")
  get_filename_component(docs "${CMAKE_CURRENT_SOURCE_DIR}/../../docs" ABSOLUTE)
  bilateral_add_gtest(test_param_tables SOURCES test/test_param_tables.cpp LIBS bilateral_app
    DEFINES CONFIG_DIR="${cfg}" DOCS_DIR="${docs}")
endif()

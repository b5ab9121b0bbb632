# bilateral_tests: the multi-process tests of the repository (DDS between processes, drivers
# against their emulators, the recorder, the GUI, the firmware in simavr, interop with Cyclone
# DDS, and the whole system through the launch scripts). Unit tests live beside their package
# (src/*/test). Each test is labelled with the package it exercises (ctest -L bilateral_dds)
# and gets its own DDS domain, so parallel runs never cross-talk.
cmake_minimum_required(VERSION 3.16)
project(bilateral_tests VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

find_package(bilateral_msgs_fastdds REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_core REQUIRED)
find_package(bilateral_components REQUIRED)
find_package(bilateral_config REQUIRED)
find_package(bilateral_record REQUIRED)
find_package(bilateral_tools REQUIRED)
find_package(haptic_firmware REQUIRED)
find_package(bilateral_protocols REQUIRED)
find_package(bilateral_drivers REQUIRED)
find_package(GTest REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(test_support STATIC support/child_process.cpp)
target_include_directories(test_support PUBLIC support)

# bilateral_add_test(NAME PACKAGE SOURCES... [LIBS ...] [DEFINES ...]): labelled PACKAGE, on a
# DDS domain of its own.
set(BILATERAL_NEXT_DOMAIN 40)
function(bilateral_add_test name package)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  bilateral_add_gtest(${name} SOURCES ${T_SOURCES} LIBS test_support ${T_LIBS} DEFINES ${T_DEFINES} LABELS ${package}
    ENVIRONMENT "ROS_DOMAIN_ID=${BILATERAL_NEXT_DOMAIN};BILATERAL_LOG_LEVEL=warn")
  math(EXPR next "${BILATERAL_NEXT_DOMAIN} + 1")
  set(BILATERAL_NEXT_DOMAIN ${next} PARENT_SCOPE)
endfunction()

set(DDS_TOOL_DEFINES
  BILATERAL_TOPIC="$<TARGET_FILE:bilateral_dds::bilateral_topic>"
  DDS_ECHO_PEER="$<TARGET_FILE:dds_echo_peer>")

add_executable(dds_echo_peer dds/dds_echo_peer.cpp)
target_link_libraries(dds_echo_peer PRIVATE bilateral_dds::bilateral_dds)

bilateral_add_test(test_dds_roundtrip bilateral_dds SOURCES dds/test_dds_roundtrip.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})
bilateral_add_test(test_dds_qos_and_discovery bilateral_dds SOURCES dds/test_dds_qos_and_discovery.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})
bilateral_add_test(test_dds_bad_setup bilateral_dds SOURCES dds/test_dds_bad_setup.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})
# Both binders of every node class bind its declared ports (and the participant holds exactly
# those endpoints); the docs table is the generated one.
get_filename_component(DOCS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../docs" ABSOLUTE)
bilateral_add_test(test_node_ports bilateral_components SOURCES dds/test_node_ports.cpp
  LIBS bilateral_drivers::bilateral_driver_nodes
  DEFINES CONFIG_DIR="${bilateral_config_SHARE_DIR}" DOCS_DIR="${DOCS_DIR}")
# The drivers' options are their parameter tables; the docs carry the generated tables.
bilateral_add_test(test_driver_params bilateral_components SOURCES dds/test_driver_params.cpp
  LIBS bilateral_drivers::bilateral_driver_nodes DEFINES DOCS_DIR="${DOCS_DIR}")


# Components and the whole system.
set(INSTALL_BIN "${CMAKE_INSTALL_PREFIX}/bin")
get_target_property(_monitor bilateral_components::mission_monitor IMPORTED_LOCATION_RELEASE)
get_filename_component(INSTALL_BIN "${_monitor}" DIRECTORY)
# The configuration as bilateral_config installs it; the launch scripts are the repository's
# own (the system tests drive them as a user does, from the checkout).
get_filename_component(REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(CONFIG_DIR "${bilateral_config_SHARE_DIR}")
set(SYSTEM_DEFINES INSTALL_BIN="${INSTALL_BIN}" CONFIG_DIR="${CONFIG_DIR}"
  LAUNCH_SCRIPTS="${REPO_ROOT}/launch_scripts")
bilateral_add_test(test_door_system bilateral_components SOURCES system/test_door_system.cpp
  LIBS bilateral_components::bilateral_app DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_honest_flight bilateral_components SOURCES system/test_honest_flight.cpp LIBS yaml-cpp DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_differential bilateral_components SOURCES system/test_differential.cpp DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_ros2_graph bilateral_dds SOURCES system/test_ros2_graph.cpp
  LIBS bilateral_components::bilateral_app DEFINES ${SYSTEM_DEFINES} ${DDS_TOOL_DEFINES})
# DDS Security: the keystore, the secured door experiment, intruders and the encryption on the wire.
bilateral_add_test(test_security bilateral_dds SOURCES system/test_security.cpp DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_recording_complete bilateral_record SOURCES system/test_recording_complete.cpp
  LIBS bilateral_record::bilateral_mcap bilateral_dds::bilateral_dds yaml-cpp DEFINES ${SYSTEM_DEFINES})

# Interop with Cyclone DDS as the foreign (ROS 2 side) peer.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  find_program(IDLC idlc REQUIRED)
  set(INTEROP_GEN "${CMAKE_CURRENT_BINARY_DIR}/interop")
  add_custom_command(OUTPUT "${INTEROP_GEN}/ros2_dds_types.c" "${INTEROP_GEN}/ros2_dds_types.h"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${INTEROP_GEN}"
    COMMAND ${IDLC} -o "${INTEROP_GEN}" "${CMAKE_CURRENT_SOURCE_DIR}/interop/ros2_dds_types.idl"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/interop/ros2_dds_types.idl" VERBATIM)
  enable_language(C)
  add_executable(cyclone_peer interop/cyclone_peer.c "${INTEROP_GEN}/ros2_dds_types.c")
  target_include_directories(cyclone_peer PRIVATE "${INTEROP_GEN}")
  target_link_libraries(cyclone_peer PRIVATE CycloneDDS::ddsc)
  bilateral_add_test(test_cyclone_interop bilateral_dds SOURCES interop/test_cyclone_interop.cpp
    LIBS bilateral_record::bilateral_mcap bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES}
    RUN_SCENARIO="${REPO_ROOT}/launch_scripts/run_scenario.sh" INSTALL_BIN="${INSTALL_BIN}"
    FLEET_EXPERIMENT="${REPO_ROOT}/launch_scripts/fleet_experiment.sh"
    CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>" CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_localhost.xml")
else()
  message(WARNING "Cyclone DDS not found: the interop test is not built (launch_scripts/setup.sh installs it)")
endif()

# Recording.
bilateral_add_test(test_recorder bilateral_record SOURCES record/test_recorder.cpp
  LIBS bilateral_record::bilateral_mcap bilateral_dds::bilateral_dds
  DEFINES ${DDS_TOOL_DEFINES} RECORDER="$<TARGET_FILE:bilateral_record::recorder>")
add_test(NAME test_mcap_foxglove COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mcap_js/foxglove_check.sh"
  "$<TARGET_FILE:bilateral_record::recorder>" "$<TARGET_FILE:bilateral_dds::bilateral_topic>")
set_tests_properties(test_mcap_foxglove PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "bilateral_record"
  ENVIRONMENT "ROS_DOMAIN_ID=${BILATERAL_NEXT_DOMAIN};BILATERAL_LOG_LEVEL=warn")

# The operator GUI.
bilateral_add_test(test_gui bilateral_tools SOURCES gui/test_gui.cpp LIBS bilateral_tools::bilateral_gui_render opencv_imgcodecs
  DEFINES ${DDS_TOOL_DEFINES} GUI="$<TARGET_FILE:bilateral_tools::gui>"
  SCENARIO="${CONFIG_DIR}/scenarios/door.yaml" PLANNER_CONFIG="${CONFIG_DIR}/components/path_generator.yaml")

if(TARGET haptic_firmware::haptic_sim AND EXISTS "${HAPTIC_FIRMWARE_ELF}")
  bilateral_add_test(test_firmware_simavr haptic_firmware SOURCES firmware/test_firmware_simavr.cpp LIBS haptic_firmware::haptic_common
    DEFINES HAPTIC_SIM="$<TARGET_FILE:haptic_firmware::haptic_sim>" FIRMWARE_ELF="${HAPTIC_FIRMWARE_ELF}")
  bilateral_add_test(test_haptic_chain bilateral_drivers SOURCES firmware/test_haptic_chain.cpp DEFINES ${DDS_TOOL_DEFINES}
    HAPTIC_SIM="$<TARGET_FILE:haptic_firmware::haptic_sim>" FIRMWARE_ELF="${HAPTIC_FIRMWARE_ELF}"
    HAPTIC_DRIVER="$<TARGET_FILE:bilateral_drivers::haptic_driver>"
    FEEDBACK_GENERATOR="$<TARGET_FILE:bilateral_components::feedback_generator>"
    SUPERVISION_ROUTER="$<TARGET_FILE:bilateral_components::supervision_router>"
    FEEDBACK_CONFIG="${CONFIG_DIR}/components/feedback_generator.yaml")
else()
  message(WARNING "haptic_sim or the firmware ELF missing: the simavr tests are not built")
endif()

# Device drivers and protocol codecs. udp_relay is the lossy link the driver tests put between a
# driver and its device emulator (drop a chosen datagram, 1 in N, delay, duplicate, reorder,
# an outage).
add_executable(udp_relay support/udp_relay.cpp)
set(RELAY_DEFINES UDP_RELAY="$<TARGET_FILE:udp_relay>")
bilateral_add_test(test_ardrone_driver bilateral_drivers SOURCES drivers/test_ardrone_driver.cpp DEFINES ${DDS_TOOL_DEFINES}
  ${RELAY_DEFINES} ARDRONE_DRIVER="$<TARGET_FILE:bilateral_drivers::ardrone_driver>"
  ARDRONE_EMULATOR="$<TARGET_FILE:bilateral_drivers::ardrone_emulator>")
bilateral_add_test(test_xsens bilateral_drivers SOURCES drivers/test_xsens.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} ${RELAY_DEFINES} XSENS_DRIVER="$<TARGET_FILE:bilateral_drivers::xsens_driver>"
  XSENS_EMULATOR="$<TARGET_FILE:bilateral_drivers::xsens_emulator>")
bilateral_add_test(test_optitrack bilateral_drivers SOURCES drivers/test_optitrack.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} ${RELAY_DEFINES} OPTITRACK_DRIVER="$<TARGET_FILE:bilateral_drivers::optitrack_driver>"
  OPTITRACK_EMULATOR="$<TARGET_FILE:bilateral_drivers::optitrack_emulator>")
bilateral_add_test(test_myo bilateral_drivers SOURCES drivers/test_myo.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} ${RELAY_DEFINES} MYO_DRIVER="$<TARGET_FILE:bilateral_drivers::myo_driver>"
  MYO_EMULATOR="$<TARGET_FILE:bilateral_drivers::myo_emulator>")

# Two test hosts (network namespaces created and deleted by the script, static_peers profile):
# reliable events through a 3 s link outage, no write blocked (tests/network). Skipped without root.
add_test(NAME test_link_outage COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/link_outage.sh"
  "$<TARGET_FILE:bilateral_dds::bilateral_topic>" "${bilateral_config_SHARE_DIR}/dds/profiles.xml")
set_tests_properties(test_link_outage PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE LABELS "bilateral_dds")
# The same with a 2.3 s outage: a length at which the kernel's 1 s address-resolution retry
# (TEST_HOSTS_ARP_RETRANS_MS=1000) held the events 0.86 s (a 3 s outage hides it: the third
# retry falls just after the link's return).
add_test(NAME test_link_outage_2_3s COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/link_outage.sh"
  "$<TARGET_FILE:bilateral_dds::bilateral_topic>" "${bilateral_config_SHARE_DIR}/dds/profiles.xml" 0.2 0.05 2.3)
set_tests_properties(test_link_outage_2_3s PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_dds")
# 10 % packet loss on one link (nftables in a test host): every reliable event delivered, p95
# delay below 0.2 s. Skipped without root or nft.
add_test(NAME test_packet_loss COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/packet_loss.sh"
  "$<TARGET_FILE:bilateral_dds::bilateral_topic>" "${bilateral_config_SHARE_DIR}/dds/profiles.xml")
set_tests_properties(test_packet_loss PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE LABELS "bilateral_dds")
# The Discovery Server killed and restarted mid-run (three test hosts, the discovery_client
# profile's two servers): participants joining meanwhile and after get events within 3 s.
# Skipped without root or fast-discovery-server.
add_test(NAME test_discovery_server COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/discovery_server.sh"
  "$<TARGET_FILE:bilateral_dds::bilateral_topic>" "${bilateral_config_SHARE_DIR}/dds/profiles.xml")
set_tests_properties(test_discovery_server PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_dds")

# The door experiment on three test hosts (run_scenario.sh --test-hosts) with a 3 s outage of
# the drone link: reached without contact, state loss reported and recovered. Skipped without root.
add_test(NAME test_door_on_test_hosts COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/door_on_test_hosts.sh"
  "${REPO_ROOT}/launch_scripts/run_scenario.sh" "$<TARGET_FILE:bilateral_dds::bilateral_topic>")
set_tests_properties(test_door_on_test_hosts PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_components")

# The door experiment on three test hosts with the planner and the executor killed and restarted
# mid-flight (run_scenario.sh --restart): they rejoin from latched topics across the bridge and
# the target is reached without contact. Skipped without root.
add_test(NAME test_restart_on_test_hosts COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/restart_on_test_hosts.sh"
  "${REPO_ROOT}/launch_scripts/run_scenario.sh")
set_tests_properties(test_restart_on_test_hosts PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_components")

# Monte Carlo across two test hosts (mpirun through the netns launch agent, TCP across the
# bridge): the same table, byte for byte, as one process. Skipped without root or mpirun.
add_test(NAME test_mpi_across_hosts COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/mpi_across_hosts.sh"
  "$<TARGET_FILE:bilateral_components::monte_carlo>")
set_tests_properties(test_mpi_across_hosts PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_components")

# Two UAVs at once (launch_scripts/fleet_experiment.sh), on test hosts (root) and on loopback:
# both reach without contact, the namespaces keep them apart on one domain; four UAVs with a
# Discovery Server; two with one simulated supervisor serving one UAV at a time; two secured.
add_test(NAME test_fleet_experiment COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/fleet_experiment_check.sh"
  "${REPO_ROOT}/launch_scripts/fleet_experiment.sh" "$<TARGET_FILE:bilateral_dds::bilateral_topic>")
set_tests_properties(test_fleet_experiment PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "bilateral_components")

# Two UAVs on test hosts, UAV 1's link lost for 3 s: it reports the state lost within its
# state_timeout and resumes; UAV 2 sees no state loss; both reach without contact. Skipped without root.
add_test(NAME test_fleet_link_outage COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/network/fleet_link_outage.sh"
  "${REPO_ROOT}/launch_scripts/fleet_experiment.sh" "$<TARGET_FILE:bilateral_dds::bilateral_topic>")
set_tests_properties(test_fleet_link_outage PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
  LABELS "bilateral_components")

# PathFinding.js (npm pathfinding) as a foreign check of the planner's costs on every shipped
# Moving AI map: its A* and JPS against bilateral_planner --scen (tests/pathfinding_js).
add_test(NAME test_pathfinding_js COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/pathfinding_js/check.sh"
  "$<TARGET_FILE:bilateral_core::bilateral_planner>" "${bilateral_core_MOVINGAI_DIR}")
set_tests_properties(test_pathfinding_js PROPERTIES TIMEOUT 320 SKIP_RETURN_CODE 77 LABELS "bilateral_core")

# node-ar-drone (npm ar-drone, the AR.Drone client most people used) as the oracle: it flies the
# emulator and judges the driver's AT commands and navdata readings (tests/ardrone_js).
find_package(bilateral_device_emulation REQUIRED)
add_executable(ardrone_oracle_vectors ardrone_js/oracle_vectors.cpp)
target_link_libraries(ardrone_oracle_vectors PRIVATE bilateral_drivers::bilateral_driver_nodes
  bilateral_device_emulation::bilateral_device_emulation bilateral_protocols::bilateral_protocols)
add_test(NAME test_ardrone_node_oracle COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ardrone_js/oracle.sh"
  "$<TARGET_FILE:bilateral_drivers::ardrone_emulator>" "$<TARGET_FILE:ardrone_oracle_vectors>")
set_tests_properties(test_ardrone_node_oracle PROPERTIES TIMEOUT 150 SKIP_RETURN_CODE 77 LABELS "bilateral_drivers")

# The ROS 2 interface package (launch_scripts/make_ros2_interface_package.sh) validated with
# catkin_pkg, the parser of colcon-ros and rosdep.
add_test(NAME test_ros2_interface_package COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/ros2/interface_package_check.sh")
set_tests_properties(test_ros2_interface_package PROPERTIES TIMEOUT 60 LABELS "bilateral_idl")

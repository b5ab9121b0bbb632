# bilateral_tests: every test of the project, by layer (dds/, core/, components/, system/).
# Each test binary gets its own DDS domain so parallel runs never cross-talk (FACTS.md).
cmake_minimum_required(VERSION 3.16)
project(bilateral_tests LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Installed binaries find the project's libraries without sourcing setup.bash.
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(bilateral_msgs REQUIRED)
find_package(bilateral_dds REQUIRED)
find_package(bilateral_core REQUIRED)
find_package(bilateral_components REQUIRED)
find_package(bilateral_record REQUIRED)
find_package(bilateral_tools REQUIRED)
find_package(haptic_firmware REQUIRED)
find_package(bilateral_protocols REQUIRED)
find_package(bilateral_drivers REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
add_library(test_support STATIC support/child_process.cpp)
target_include_directories(test_support PUBLIC support)

# bilateral_add_test(NAME DOMAIN SOURCES... [LIBS ...])
set(BILATERAL_NEXT_DOMAIN 40)
function(bilateral_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE test_support GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${T_DEFINES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300
    ENVIRONMENT "ROS_DOMAIN_ID=${BILATERAL_NEXT_DOMAIN};BILATERAL_LOG_LEVEL=warn")
  math(EXPR next "${BILATERAL_NEXT_DOMAIN} + 1")
  set(BILATERAL_NEXT_DOMAIN ${next} PARENT_SCOPE)
endfunction()

set(DDS_TOOL_DEFINES
  BILATERAL_TOPIC="$<TARGET_FILE:bilateral_dds::bilateral_topic>"
  DDS_ECHO_PEER="$<TARGET_FILE:dds_echo_peer>")

add_executable(dds_echo_peer dds/dds_echo_peer.cpp)
target_link_libraries(dds_echo_peer PRIVATE bilateral_dds::bilateral_dds)

bilateral_add_test(test_message_text SOURCES dds/test_message_text.cpp LIBS bilateral_dds::bilateral_dds)
bilateral_add_test(test_dds_roundtrip SOURCES dds/test_dds_roundtrip.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})
bilateral_add_test(test_dds_qos_and_discovery SOURCES dds/test_dds_qos_and_discovery.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})
bilateral_add_test(test_dds_bad_setup SOURCES dds/test_dds_bad_setup.cpp
  LIBS bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES})

# Core tests: plain C++, no processes, no DDS.
set(MOVINGAI_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data/movingai")
bilateral_add_test(test_astar_thesis_example SOURCES core/test_astar_thesis_example.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_movingai SOURCES core/test_movingai.cpp LIBS bilateral_core::bilateral_io
  DEFINES MOVINGAI_DIR="${MOVINGAI_DIR}")
bilateral_add_test(test_door_room_planning SOURCES core/test_door_room_planning.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_open_list SOURCES core/test_open_list.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_astar_optimality SOURCES core/test_astar_optimality.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_setpoint_selector SOURCES core/test_setpoint_selector.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_controller_and_model SOURCES core/test_controller_and_model.cpp LIBS bilateral_core::bilateral_core)
bilateral_add_test(test_operator_logic SOURCES core/test_operator_logic.cpp LIBS bilateral_core::bilateral_core)

# Components and the whole system.
set(INSTALL_BIN "${CMAKE_INSTALL_PREFIX}/bin")
get_target_property(_monitor bilateral_components::mission_monitor IMPORTED_LOCATION_RELEASE)
get_filename_component(INSTALL_BIN "${_monitor}" DIRECTORY)
get_filename_component(REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
set(SYSTEM_DEFINES INSTALL_BIN="${INSTALL_BIN}" CONFIG_DIR="${REPO_ROOT}/config"
  LAUNCH_SCRIPTS="${REPO_ROOT}/launch_scripts")
bilateral_add_test(test_lockstep SOURCES components/test_lockstep.cpp
  LIBS bilateral_components::bilateral_app DEFINES CONFIG_DIR="${REPO_ROOT}/config")
bilateral_add_test(test_door_system SOURCES system/test_door_system.cpp DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_trial_referee SOURCES components/test_trial_referee.cpp LIBS bilateral_components::bilateral_app)
bilateral_add_test(test_honest_flight SOURCES system/test_honest_flight.cpp LIBS yaml-cpp DEFINES ${SYSTEM_DEFINES})
bilateral_add_test(test_recording_complete SOURCES system/test_recording_complete.cpp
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
  bilateral_add_test(test_cyclone_interop SOURCES interop/test_cyclone_interop.cpp
    LIBS bilateral_record::bilateral_mcap bilateral_dds::bilateral_dds DEFINES ${DDS_TOOL_DEFINES}
    RUN_SCENARIO="${REPO_ROOT}/launch_scripts/run_scenario.sh"
    CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>" CYCLONE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/interop/cyclone_localhost.xml")
else()
  message(WARNING "Cyclone DDS not found: the interop test is not built (launch_scripts/setup.sh installs it)")
endif()

# Recording.
bilateral_add_test(test_mcap SOURCES record/test_mcap.cpp LIBS bilateral_record::bilateral_mcap)
bilateral_add_test(test_recorder SOURCES record/test_recorder.cpp
  LIBS bilateral_record::bilateral_mcap bilateral_dds::bilateral_dds
  DEFINES ${DDS_TOOL_DEFINES} RECORDER="$<TARGET_FILE:bilateral_record::recorder>")
add_test(NAME test_mcap_foxglove COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mcap_js/foxglove_check.sh"
  "$<TARGET_FILE:bilateral_record::recorder>" "$<TARGET_FILE:bilateral_dds::bilateral_topic>")
set_tests_properties(test_mcap_foxglove PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
  ENVIRONMENT "ROS_DOMAIN_ID=${BILATERAL_NEXT_DOMAIN};BILATERAL_LOG_LEVEL=warn")

# The operator GUI.
bilateral_add_test(test_gui SOURCES gui/test_gui.cpp LIBS bilateral_tools::bilateral_gui_render opencv_imgcodecs
  DEFINES ${DDS_TOOL_DEFINES} GUI="$<TARGET_FILE:bilateral_tools::gui>"
  SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/../config/scenarios/door.yaml"
  PLANNER_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../config/components/path_generator.yaml")

# The haptic armband's plain-C core (shared with the firmware).
bilateral_add_test(test_armband SOURCES firmware/test_armband.cpp LIBS haptic_firmware::haptic_common)
if(TARGET haptic_firmware::haptic_sim AND EXISTS "${HAPTIC_FIRMWARE_ELF}")
  bilateral_add_test(test_firmware_simavr SOURCES firmware/test_firmware_simavr.cpp LIBS haptic_firmware::haptic_common
    DEFINES HAPTIC_SIM="$<TARGET_FILE:haptic_firmware::haptic_sim>" FIRMWARE_ELF="${HAPTIC_FIRMWARE_ELF}")
  bilateral_add_test(test_haptic_chain SOURCES firmware/test_haptic_chain.cpp DEFINES ${DDS_TOOL_DEFINES}
    HAPTIC_SIM="$<TARGET_FILE:haptic_firmware::haptic_sim>" FIRMWARE_ELF="${HAPTIC_FIRMWARE_ELF}"
    HAPTIC_DRIVER="$<TARGET_FILE:bilateral_drivers::haptic_driver>"
    FEEDBACK_GENERATOR="$<TARGET_FILE:bilateral_components::feedback_generator>"
    FEEDBACK_CONFIG="${REPO_ROOT}/config/components/feedback_generator.yaml")
else()
  message(WARNING "haptic_sim or the firmware ELF missing: the simavr tests are not built")
endif()

# Device drivers and protocol codecs.
bilateral_add_test(test_ardrone_protocol SOURCES drivers/test_ardrone_protocol.cpp LIBS bilateral_protocols::bilateral_protocols)
bilateral_add_test(test_ardrone_driver SOURCES drivers/test_ardrone_driver.cpp DEFINES ${DDS_TOOL_DEFINES}
  ARDRONE_DRIVER="$<TARGET_FILE:bilateral_drivers::ardrone_driver>"
  ARDRONE_EMULATOR="$<TARGET_FILE:bilateral_drivers::ardrone_emulator>")
bilateral_add_test(test_xsens SOURCES drivers/test_xsens.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} XSENS_DRIVER="$<TARGET_FILE:bilateral_drivers::xsens_driver>"
  XSENS_EMULATOR="$<TARGET_FILE:bilateral_drivers::xsens_emulator>")
bilateral_add_test(test_optitrack SOURCES drivers/test_optitrack.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} OPTITRACK_DRIVER="$<TARGET_FILE:bilateral_drivers::optitrack_driver>"
  OPTITRACK_EMULATOR="$<TARGET_FILE:bilateral_drivers::optitrack_emulator>")
bilateral_add_test(test_sequence_filter SOURCES drivers/test_sequence_filter.cpp LIBS bilateral_protocols::bilateral_protocols)
bilateral_add_test(test_myo SOURCES drivers/test_myo.cpp LIBS bilateral_protocols::bilateral_protocols
  DEFINES ${DDS_TOOL_DEFINES} MYO_DRIVER="$<TARGET_FILE:bilateral_drivers::myo_driver>"
  MYO_EMULATOR="$<TARGET_FILE:bilateral_drivers::myo_emulator>")

# libFuzzer targets (clang): each runs a bounded number of iterations in the test suite; run
# them longer by hand, e.g. build/bilateral_tests/fuzz_myo_reply -max_total_time=600.
find_program(CLANGXX clang++)
if(CLANGXX)
  get_target_property(_protocols_lib bilateral_protocols::bilateral_protocols IMPORTED_LOCATION_RELEASE)
  get_target_property(_protocols_inc bilateral_protocols::bilateral_protocols INTERFACE_INCLUDE_DIRECTORIES)
  set(FUZZ_BINS)
  foreach(pair "fuzz_myo_reply:myo_streamer" "fuzz_navdata:ardrone" "fuzz_mvn:mvn" "fuzz_natnet:natnet")
    string(REPLACE ":" ";" parts "${pair}")
    list(GET parts 0 name)
    list(GET parts 1 codec)
    set(bin "${CMAKE_CURRENT_BINARY_DIR}/${name}")
    add_custom_command(OUTPUT "${bin}"
      COMMAND ${CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I "${_protocols_inc}"
              "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.cpp" "${REPO_ROOT}/src/bilateral_protocols/src/${codec}.cpp"
              -o "${bin}"
      DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.cpp" "${REPO_ROOT}/src/bilateral_protocols/src/${codec}.cpp"
      COMMENT "libFuzzer: ${name}" VERBATIM)
    list(APPEND FUZZ_BINS "${bin}")
    add_test(NAME ${name} COMMAND "${bin}" -runs=200000 -max_len=512)
    set_tests_properties(${name} PROPERTIES TIMEOUT 300)
  endforeach()
  add_custom_target(fuzz_targets ALL DEPENDS ${FUZZ_BINS})
else()
  message(WARNING "clang++ not found: the fuzz targets are not built (launch_scripts/setup.sh installs clang)")
endif()

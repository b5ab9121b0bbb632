# bilateral_dds: the DDS layer every component uses (participants from named XML profiles,
# ROS 2 topic naming, QoS presets, typed publishers/subscribers, status counters, exit
# statistics, shutdown), plus the bilateral_topic command-line tool.
cmake_minimum_required(VERSION 3.16)
project(bilateral_dds VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

find_package(bilateral_msgs_fastdds REQUIRED)
find_package(bilateral_config REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenSSL REQUIRED)  # DDS Security: the enclave's files checked before the participant exists

add_library(bilateral_dds SHARED
  src/args.cpp src/contract.cpp src/log.cpp src/message_text.cpp src/node.cpp src/pubsub.cpp
  src/parameter_server.cpp src/parameter_set.cpp src/qos.cpp src/ros_graph.cpp src/security.cpp src/shutdown.cpp)
target_include_directories(bilateral_dds PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_dds PUBLIC bilateral_msgs_fastdds::bilateral_msgs fastrtps yaml-cpp
  PRIVATE OpenSSL::Crypto)
# The installed profiles of bilateral_config (overridable at run time: --profiles-file,
# $BILATERAL_DDS_PROFILES).
target_compile_definitions(bilateral_dds PRIVATE
  BILATERAL_DDS_DEFAULT_PROFILES="${bilateral_config_SHARE_DIR}/dds/profiles.xml")

add_executable(bilateral_topic tools/bilateral_topic.cpp tools/graph_commands.cpp)
target_link_libraries(bilateral_topic PRIVATE bilateral_dds)

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_dds bilateral_topic DEPENDENCIES bilateral_msgs_fastdds fastrtps yaml-cpp)

if(BUILD_TESTING)
  bilateral_add_gtest(test_message_text SOURCES test/test_message_text.cpp LIBS bilateral_dds)
  bilateral_add_gtest(test_crash_report SOURCES test/test_crash_report.cpp LIBS bilateral_dds)
  bilateral_add_gtest(test_parameter_set SOURCES test/test_parameter_set.cpp LIBS bilateral_dds)
endif()

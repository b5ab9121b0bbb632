# bilateral_device_emulation: what the devices send and how they read what they receive, written
# from the vendors' public documents without bilateral_protocols (the drivers' codecs). The
# emulators and the simulated operator's devices build on it; no driver links it. Its tests
# check it against byte strings written by hand from the same documents.
cmake_minimum_required(VERSION 3.16)
project(bilateral_device_emulation VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()

add_library(bilateral_device_emulation SHARED
  src/byte_sink.cpp src/natnet_server.cpp src/mvn_streamer.cpp src/ardrone_device.cpp src/myo_streamer_device.cpp
  src/operator_wearables.cpp)
target_include_directories(bilateral_device_emulation PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_device_emulation)

if(BUILD_TESTING)
  # The golden vectors: both sides (this package and the drivers' parsers) against bytes written
  # by hand from the documents.
  find_package(bilateral_protocols REQUIRED)
  bilateral_add_gtest(test_wire_golden SOURCES test/test_wire_golden.cpp
    LIBS bilateral_device_emulation bilateral_protocols::bilateral_protocols)
  bilateral_add_gtest(test_operator_wearables SOURCES test/test_operator_wearables.cpp
    LIBS bilateral_device_emulation bilateral_protocols::bilateral_protocols)
endif()

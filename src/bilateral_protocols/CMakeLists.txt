# bilateral_protocols: the devices' wire protocols (Myo streamer, AR.Drone AT/navdata, XSens
# MVN, OptiTrack NatNet) as pure codecs, plus a small UDP socket. No DDS: the drivers and the
# simulated operator (which can wear emulated devices) both build on it, and the fuzzers compile
# the codecs directly.
cmake_minimum_required(VERSION 3.16)
project(bilateral_protocols VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

add_library(bilateral_protocols SHARED src/myo_streamer.cpp src/ardrone.cpp src/mvn.cpp src/natnet.cpp src/udp.cpp)
target_include_directories(bilateral_protocols PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_compile_options(bilateral_protocols PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS bilateral_protocols EXPORT bilateral_protocolsTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION include)
install(EXPORT bilateral_protocolsTargets NAMESPACE bilateral_protocols:: DESTINATION share/bilateral_protocols/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/bilateral_protocolsConfig.cmake"
  "include(\"\${CMAKE_CURRENT_LIST_DIR}/bilateral_protocolsTargets.cmake\")\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_protocolsConfig.cmake" DESTINATION share/bilateral_protocols/cmake)

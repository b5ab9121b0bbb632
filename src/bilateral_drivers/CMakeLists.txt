# bilateral_drivers: drivers of the real devices, each its own participant, and the device
# emulators the tests fly them against.
cmake_minimum_required(VERSION 3.16)
project(bilateral_drivers VERSION 0.2.0 LANGUAGES C CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
find_package(bilateral_components REQUIRED)
find_package(haptic_firmware REQUIRED)
find_package(bilateral_protocols REQUIRED)
find_package(bilateral_device_emulation REQUIRED)

# The drivers' behaviour, DDS- and socket-free (node classes, unit tested without a device).
add_library(bilateral_driver_nodes SHARED src/myo_poller_node.cpp src/xsens_stream_node.cpp
  src/natnet_client_node.cpp src/ardrone_link_node.cpp src/armband_link_node.cpp src/driver_params.cpp)
target_include_directories(bilateral_driver_nodes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(bilateral_driver_nodes PUBLIC bilateral_protocols::bilateral_protocols
  bilateral_components::bilateral_app haptic_firmware::haptic_common)

# Drivers speak through bilateral_protocols; emulators through bilateral_device_emulation (the
# devices' side, written independently from the same documents).
set(DRIVERS myo_driver ardrone_driver xsens_driver optitrack_driver)
set(EMULATORS myo_emulator ardrone_emulator xsens_emulator optitrack_emulator)
foreach(app ${DRIVERS})
  add_executable(${app} apps/${app}.cpp)
  target_include_directories(${app} PRIVATE include)
  target_link_libraries(${app} PRIVATE bilateral_driver_nodes)
endforeach()
foreach(app ${EMULATORS})
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE bilateral_device_emulation::bilateral_device_emulation
    bilateral_protocols::bilateral_protocols bilateral_components::bilateral_app)
endforeach()
set(APPS ${DRIVERS} ${EMULATORS})

add_executable(haptic_driver apps/haptic_driver.cpp)
target_link_libraries(haptic_driver PRIVATE bilateral_driver_nodes)
# The ports of every node class, from their declarations (the docs table).
add_executable(bilateral_ports apps/bilateral_ports.cpp)
target_link_libraries(bilateral_ports PRIVATE bilateral_driver_nodes)

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_driver_nodes haptic_driver bilateral_ports ${APPS}
  DEPENDENCIES bilateral_components bilateral_protocols haptic_firmware)

if(BUILD_TESTING)
  bilateral_add_gtest(test_myo_poller_node SOURCES test/test_myo_poller_node.cpp LIBS bilateral_driver_nodes)
  # Datagrams from the device side (written from the vendors' documents, pinned by golden
  # vectors), not from the parsers' package.
  bilateral_add_gtest(test_xsens_stream_node SOURCES test/test_xsens_stream_node.cpp
    LIBS bilateral_driver_nodes bilateral_device_emulation::bilateral_device_emulation)
  bilateral_add_gtest(test_natnet_client_node SOURCES test/test_natnet_client_node.cpp
    LIBS bilateral_driver_nodes bilateral_device_emulation::bilateral_device_emulation)
  bilateral_add_gtest(test_ardrone_link_node SOURCES test/test_ardrone_link_node.cpp
    LIBS bilateral_driver_nodes bilateral_device_emulation::bilateral_device_emulation)
  # Against the armband's own firmware logic (armband.c, what the AVR runs) and hand-written frames.
  bilateral_add_gtest(test_armband_link_node SOURCES test/test_armband_link_node.cpp LIBS bilateral_driver_nodes)
endif()

# bilateral_drivers: drivers of the real devices, each its own participant, and the device
# emulators the tests fly them against.
cmake_minimum_required(VERSION 3.16)
project(bilateral_drivers VERSION 0.2.0 LANGUAGES C CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
find_package(bilateral_components REQUIRED)
find_package(haptic_firmware REQUIRED)
find_package(bilateral_protocols REQUIRED)

set(APPS myo_driver myo_emulator ardrone_driver ardrone_emulator xsens_driver xsens_emulator optitrack_driver
  optitrack_emulator)
foreach(app ${APPS})
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE bilateral_protocols::bilateral_protocols bilateral_components::bilateral_app)
endforeach()

add_executable(haptic_driver apps/haptic_driver.cpp)
target_link_libraries(haptic_driver PRIVATE bilateral_components::bilateral_app haptic_firmware::haptic_common)

bilateral_install_package(TARGETS haptic_driver ${APPS} DEPENDENCIES bilateral_components)

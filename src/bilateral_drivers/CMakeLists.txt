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

# Drivers speak through bilateral_protocols; emulators through bilateral_device_emulation (the
# devices' side, written independently from the same documents).
set(DRIVERS myo_driver ardrone_driver xsens_driver optitrack_driver)
set(EMULATORS myo_emulator ardrone_emulator xsens_emulator optitrack_emulator)
foreach(app ${DRIVERS})
  add_executable(${app} apps/${app}.cpp)
  target_include_directories(${app} PRIVATE include)
  target_link_libraries(${app} PRIVATE bilateral_protocols::bilateral_protocols bilateral_components::bilateral_app)
endforeach()
foreach(app ${EMULATORS})
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE bilateral_device_emulation::bilateral_device_emulation
    bilateral_protocols::bilateral_protocols bilateral_components::bilateral_app)
endforeach()
set(APPS ${DRIVERS} ${EMULATORS})

add_executable(haptic_driver apps/haptic_driver.cpp)
target_link_libraries(haptic_driver PRIVATE bilateral_components::bilateral_app haptic_firmware::haptic_common)

bilateral_install_package(TARGETS haptic_driver ${APPS} DEPENDENCIES bilateral_components)

# bilateral_drivers: drivers of the real devices, each its own participant.
cmake_minimum_required(VERSION 3.16)
project(bilateral_drivers VERSION 0.1.0 LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(bilateral_components REQUIRED)
find_package(haptic_firmware REQUIRED)
find_package(bilateral_protocols REQUIRED)

foreach(app myo_driver myo_emulator ardrone_driver ardrone_emulator xsens_driver xsens_emulator optitrack_driver optitrack_emulator)
  add_executable(${app} apps/${app}.cpp)
  target_link_libraries(${app} PRIVATE bilateral_protocols::bilateral_protocols bilateral_components::bilateral_app)
  target_compile_options(${app} PRIVATE -Wall -Wextra)
endforeach()

add_executable(haptic_driver apps/haptic_driver.cpp)
target_link_libraries(haptic_driver PRIVATE bilateral_components::bilateral_app haptic_firmware::haptic_common)
target_compile_options(haptic_driver PRIVATE -Wall -Wextra)

install(TARGETS haptic_driver myo_driver myo_emulator ardrone_driver ardrone_emulator xsens_driver xsens_emulator optitrack_driver optitrack_emulator EXPORT bilateral_driversTargets RUNTIME DESTINATION bin)
install(EXPORT bilateral_driversTargets NAMESPACE bilateral_drivers:: DESTINATION share/bilateral_drivers/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/bilateral_driversConfig.cmake"
  "include(\"\${CMAKE_CURRENT_LIST_DIR}/bilateral_driversTargets.cmake\")\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_driversConfig.cmake" DESTINATION share/bilateral_drivers/cmake)

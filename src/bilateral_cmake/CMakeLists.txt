# bilateral_cmake: the one CMake convention of every package of the project (C++ standard,
# warnings, RPATH, tests, install and export with a version file), found by
# find_package(bilateral_cmake) as ament_cmake is in a ROS 2 workspace.
cmake_minimum_required(VERSION 3.16)
project(bilateral_cmake VERSION 0.2.0 LANGUAGES NONE)
include(CMakePackageConfigHelpers)
set(DEST share/bilateral_cmake/cmake)
configure_package_config_file(cmake/bilateral_cmakeConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_cmakeConfig.cmake" INSTALL_DESTINATION ${DEST})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/bilateral_cmakeConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES cmake/BilateralConventions.cmake cmake/BilateralPackageConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_cmakeConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_cmakeConfigVersion.cmake" DESTINATION ${DEST})

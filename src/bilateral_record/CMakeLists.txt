# bilateral_record: an MCAP writer/reader from the public spec (no DDS) and the recorder.
cmake_minimum_required(VERSION 3.16)
project(bilateral_record VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(bilateral_dds REQUIRED)

add_library(bilateral_mcap SHARED src/mcap.cpp)
target_include_directories(bilateral_mcap PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_compile_options(bilateral_mcap PRIVATE -Wall -Wextra)

add_executable(recorder apps/recorder.cpp)
target_link_libraries(recorder PRIVATE bilateral_mcap bilateral_dds::bilateral_dds)
target_compile_options(recorder PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS bilateral_mcap EXPORT bilateral_recordTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS recorder EXPORT bilateral_recordTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT bilateral_recordTargets NAMESPACE bilateral_record:: DESTINATION share/bilateral_record/cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/bilateral_recordConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_recordConfig.cmake" INSTALL_DESTINATION share/bilateral_record/cmake)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_recordConfig.cmake" DESTINATION share/bilateral_record/cmake)

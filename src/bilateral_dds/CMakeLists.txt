# bilateral_dds: the DDS layer every component uses (participants from named XML profiles,
# ROS 2 topic naming, QoS presets, typed publishers/subscribers, status counters, shutdown),
# plus the bilateral_topic command-line tool.
cmake_minimum_required(VERSION 3.16)
project(bilateral_dds VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Installed binaries find the project's libraries without sourcing setup.bash.
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(bilateral_msgs REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)

set(CONFIG_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../config" CACHE PATH "Root of config/")
get_filename_component(CONFIG_ROOT "${CONFIG_ROOT}" ABSOLUTE)
set(PROFILES_INSTALLED "${CMAKE_INSTALL_PREFIX}/share/bilateral_dds/dds/profiles.xml")

add_library(bilateral_dds SHARED
  src/args.cpp src/contract.cpp src/log.cpp src/message_text.cpp src/node.cpp src/pubsub.cpp
  src/qos.cpp src/shutdown.cpp)
target_include_directories(bilateral_dds PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_dds PUBLIC bilateral_msgs::bilateral_msgs fastrtps yaml-cpp)
target_compile_definitions(bilateral_dds PRIVATE BILATERAL_DDS_DEFAULT_PROFILES="${PROFILES_INSTALLED}")
target_compile_options(bilateral_dds PRIVATE -Wall -Wextra)

add_executable(bilateral_topic tools/bilateral_topic.cpp)
target_link_libraries(bilateral_topic PRIVATE bilateral_dds)
target_compile_options(bilateral_topic PRIVATE -Wall -Wextra)

include(GNUInstallDirs)
install(TARGETS bilateral_dds EXPORT bilateral_ddsTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bilateral_topic EXPORT bilateral_ddsTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${CONFIG_ROOT}/dds/" DESTINATION share/bilateral_dds/dds)
install(EXPORT bilateral_ddsTargets NAMESPACE bilateral_dds:: DESTINATION share/bilateral_dds/cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/bilateral_ddsConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_ddsConfig.cmake" INSTALL_DESTINATION share/bilateral_dds/cmake)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_ddsConfig.cmake" DESTINATION share/bilateral_dds/cmake)

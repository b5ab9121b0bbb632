# bilateral_record: an MCAP writer/reader from the public spec (no DDS) and the recorder.
cmake_minimum_required(VERSION 3.16)
project(bilateral_record VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
find_package(bilateral_dds REQUIRED)

add_library(bilateral_mcap SHARED src/mcap.cpp)
target_include_directories(bilateral_mcap PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")

add_executable(recorder apps/recorder.cpp)
target_link_libraries(recorder PRIVATE bilateral_mcap bilateral_dds::bilateral_dds)

install(DIRECTORY include/ DESTINATION include)
bilateral_install_package(TARGETS bilateral_mcap recorder DEPENDENCIES bilateral_dds)

if(BUILD_TESTING)
  bilateral_add_gtest(test_mcap SOURCES test/test_mcap.cpp LIBS bilateral_mcap)
endif()

# bilateral_tools: tools on recordings (plots of Fig. 11/12, replay).
cmake_minimum_required(VERSION 3.16)
project(bilateral_tools VERSION 0.1.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/lib")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(bilateral_components REQUIRED)
find_package(bilateral_record REQUIRED)
# The slim Debian OpenCV packages (setup.sh installs core/imgproc/imgcodecs/highgui, not the
# 673 MB libopencv-dev) ship no CMake config: find the headers and libraries directly.
find_path(OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs highgui)
  find_library(OPENCV_${m} opencv_${m} REQUIRED)
  add_library(opencv_${m} UNKNOWN IMPORTED)
  set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION "${OPENCV_${m}}"
    INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE}")
endforeach()

add_executable(bilateral_plots apps/plots.cpp)
target_link_libraries(bilateral_plots PRIVATE bilateral_components::bilateral_app bilateral_record::bilateral_mcap
  opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(bilateral_plots PRIVATE -Wall -Wextra)

add_executable(replay apps/replay.cpp)
target_link_libraries(replay PRIVATE bilateral_components::bilateral_app bilateral_record::bilateral_mcap)
target_compile_options(replay PRIVATE -Wall -Wextra)

add_library(bilateral_gui_render SHARED src/render.cpp)
target_include_directories(bilateral_gui_render PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_gui_render PUBLIC bilateral_core::bilateral_core opencv_core opencv_imgproc)
target_compile_options(bilateral_gui_render PRIVATE -Wall -Wextra)
set_target_properties(bilateral_gui_render PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(gui apps/gui.cpp)
target_link_libraries(gui PRIVATE bilateral_gui_render bilateral_components::bilateral_app opencv_highgui opencv_imgcodecs)
target_compile_options(gui PRIVATE -Wall -Wextra)

install(TARGETS bilateral_gui_render EXPORT bilateral_toolsTargets LIBRARY DESTINATION lib)
install(TARGETS bilateral_plots replay gui EXPORT bilateral_toolsTargets RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT bilateral_toolsTargets NAMESPACE bilateral_tools:: DESTINATION share/bilateral_tools/cmake)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/bilateral_toolsConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/bilateral_toolsConfig.cmake" INSTALL_DESTINATION share/bilateral_tools/cmake)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/bilateral_toolsConfig.cmake" DESTINATION share/bilateral_tools/cmake)

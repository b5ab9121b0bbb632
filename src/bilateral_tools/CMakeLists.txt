# bilateral_tools: tools on recordings (plots of Fig. 11/12, replay).
cmake_minimum_required(VERSION 3.16)
project(bilateral_tools VERSION 0.2.0 LANGUAGES CXX)
find_package(bilateral_cmake REQUIRED)
bilateral_conventions()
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

add_library(bilateral_plot_axes SHARED src/axes.cpp)
target_include_directories(bilateral_plot_axes PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")

add_executable(bilateral_plots apps/plots.cpp)
target_link_libraries(bilateral_plots PRIVATE bilateral_plot_axes bilateral_components::bilateral_app
  bilateral_record::bilateral_mcap opencv_core opencv_imgproc opencv_imgcodecs)

# Node replay: a recording fed through the lockstep runner's node objects, outputs compared.
add_library(bilateral_node_replay SHARED src/node_replay.cpp)
target_include_directories(bilateral_node_replay PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(bilateral_node_replay PUBLIC bilateral_components::bilateral_app bilateral_record::bilateral_mcap)
add_executable(node_replay apps/node_replay.cpp)
target_link_libraries(node_replay PRIVATE bilateral_node_replay)
add_executable(replay apps/replay.cpp)
target_link_libraries(replay PRIVATE bilateral_components::bilateral_app bilateral_record::bilateral_mcap)

add_library(bilateral_gui_render SHARED src/render.cpp)
target_include_directories(bilateral_gui_render PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>" "$<INSTALL_INTERFACE:include>")
target_link_libraries(bilateral_gui_render PUBLIC bilateral_core::bilateral_core opencv_core opencv_imgproc)

add_executable(gui apps/gui.cpp)
target_link_libraries(gui PRIVATE bilateral_gui_render bilateral_components::bilateral_app opencv_highgui opencv_imgcodecs)

install(DIRECTORY include/ DESTINATION include)
if(BUILD_TESTING)
  bilateral_add_gtest(test_axes SOURCES test/test_axes.cpp LIBS bilateral_plot_axes)
endif()

bilateral_install_package(TARGETS bilateral_plot_axes bilateral_gui_render bilateral_node_replay bilateral_plots replay node_replay gui
  DEPENDENCIES bilateral_components bilateral_record EXTRA_CONFIG [=[
# The slim OpenCV packages ship no CMake config: recreate the imported targets.
find_path(OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs highgui)
  if(NOT TARGET opencv_${m})
    find_library(OPENCV_${m} opencv_${m} REQUIRED)
    add_library(opencv_${m} UNKNOWN IMPORTED)
    set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION "${OPENCV_${m}}"
      INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE}")
  endif()
endforeach()]=])

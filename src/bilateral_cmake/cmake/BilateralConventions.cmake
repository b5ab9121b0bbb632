# The project's CMake convention, used by every package right after project():
#   bilateral_conventions()            C++17, warnings (-Werror with -DBILATERAL_WERROR=ON or
#                                      $BILATERAL_WERROR=1, as CI builds), RPATH to the install
#                                      prefix, GNUInstallDirs, tests (BUILD_TESTING, CTest).
#                                      The build type is not set here: the workspace's colcon.meta
#                                      sets it for every package (one place).
#   bilateral_add_gtest(NAME SOURCES... [LIBS ...] [DEFINES ...] [LABELS ...])
#                                      a GoogleTest executable registered with ctest, labelled
#                                      with the package name
#   bilateral_install_package([TARGETS ...] [DEPENDENCIES pkg...] [EXTRA_CONFIG text])
#                                      installs the targets' export set, a <pkg>Config.cmake that
#                                      finds the dependencies, and a <pkg>ConfigVersion.cmake
include_guard(GLOBAL)

macro(bilateral_conventions)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  include(GNUInstallDirs)
  # Installed binaries find the project's libraries without sourcing setup.bash.
  set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)
  set(_werror_default OFF)
  if("$ENV{BILATERAL_WERROR}" STREQUAL "1")
    set(_werror_default ON)
  endif()
  option(BILATERAL_WERROR "treat compiler warnings as errors (CI)" ${_werror_default})
  add_compile_options(-Wall -Wextra)
  if(BILATERAL_WERROR)
    add_compile_options(-Werror)
  endif()
  include(CTest)
endmacro()

function(bilateral_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;DEFINES;LABELS;ENVIRONMENT" ${ARGN})
  find_package(GTest REQUIRED)
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE ${T_DEFINES})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS "${PROJECT_NAME};${T_LABELS}")
  if(T_ENVIRONMENT)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
endfunction()

function(bilateral_install_package)
  cmake_parse_arguments(P "" "EXTRA_CONFIG" "TARGETS;DEPENDENCIES" ${ARGN})
  set(dest share/${PROJECT_NAME}/cmake)
  if(P_TARGETS)
    install(TARGETS ${P_TARGETS} EXPORT ${PROJECT_NAME}Targets
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    install(EXPORT ${PROJECT_NAME}Targets NAMESPACE ${PROJECT_NAME}:: DESTINATION ${dest})
  endif()
  set(BILATERAL_FIND_DEPENDENCIES "")
  foreach(dep ${P_DEPENDENCIES})
    string(APPEND BILATERAL_FIND_DEPENDENCIES "find_dependency(${dep})\n")
  endforeach()
  set(BILATERAL_EXTRA_CONFIG "${P_EXTRA_CONFIG}")
  include(CMakePackageConfigHelpers)
  configure_package_config_file("${bilateral_cmake_DIR}/BilateralPackageConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Config.cmake" INSTALL_DESTINATION ${dest})
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}ConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}Config.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/${PROJECT_NAME}ConfigVersion.cmake" DESTINATION ${dest})
endfunction()

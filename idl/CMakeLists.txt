# bilateral_idl: the IDL of every message (ROS 2 Jazzy standard types + bilateral_msgs), the
# single source of truth. Installed as data; bilateral_msgs generates its C++ from it and the
# ROS 2 interface package copies it (find_package(bilateral_idl): bilateral_idl_IDL_DIR).
cmake_minimum_required(VERSION 3.16)
project(bilateral_idl VERSION 0.2.0 LANGUAGES NONE)
find_package(bilateral_cmake REQUIRED)
install(DIRECTORY ./ DESTINATION share/bilateral_idl/idl FILES_MATCHING PATTERN "*.idl")
bilateral_install_package(EXTRA_CONFIG "set(bilateral_idl_IDL_DIR \"\${PACKAGE_PREFIX_DIR}/share/bilateral_idl/idl\")")

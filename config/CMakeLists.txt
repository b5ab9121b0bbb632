# bilateral_config: the parameter files of every component, the scenarios and the DDS profiles,
# installed as data (find_package(bilateral_config): bilateral_config_SHARE_DIR, with
# components/, scenarios/, dds/ and launch/ below it).
cmake_minimum_required(VERSION 3.16)
project(bilateral_config VERSION 0.2.0 LANGUAGES NONE)
find_package(bilateral_cmake REQUIRED)
install(DIRECTORY components scenarios dds launch DESTINATION share/bilateral_config)
bilateral_install_package(EXTRA_CONFIG "set(bilateral_config_SHARE_DIR \"\${PACKAGE_PREFIX_DIR}/share/bilateral_config\")")

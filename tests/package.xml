<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_tests</name>
  <version>0.2.0</version>
  <description>Multi-process tests of the bilateral UAV navigation stack: DDS between processes, drivers against emulators, recorder, GUI, firmware in simavr, Cyclone DDS interop and the system through the launch scripts.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_msgs_fastdds</depend>
  <depend>bilateral_dds</depend>
  <depend>bilateral_core</depend>
  <depend>bilateral_components</depend>
  <depend>bilateral_config</depend>
  <depend>bilateral_record</depend>
  <depend>bilateral_tools</depend>
  <depend>haptic_firmware</depend>
  <depend>bilateral_protocols</depend>
  <depend>bilateral_drivers</depend>
  <depend>bilateral_device_emulation</depend>
  <depend>yaml-cpp</depend>
  <depend>gtest</depend>
  <test_depend>cyclonedds</test_depend>
  <test_depend>nodejs</test_depend>
  <test_depend>openmpi</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

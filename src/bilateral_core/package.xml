<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_core</name>
  <version>0.2.0</version>
  <description>The algorithm core: maps, travel weight, A*, setpoint selection, controller, quadrotor model, operator logic, safety limits (no DDS, no files, no clock), map and configuration I/O, and the planner tool.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_components</name>
  <version>0.2.0</version>
  <description>One executable per block of the architecture (path generator, setpoint selector, position controller, parameter handler, task manager, feedback generator, simulated UAV and operator), the mission monitor and the Monte Carlo runner.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_core</depend>
  <depend>bilateral_dds</depend>
  <depend>bilateral_protocols</depend>
  <depend>bilateral_device_emulation</depend>
  <depend>bilateral_config</depend>
  <depend>openmpi</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

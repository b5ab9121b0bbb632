<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_device_emulation</name>
  <version>0.2.0</version>
  <description>The devices' side of their wire protocols (NatNet server, MVN streamer, AR.Drone navdata and AT reader, Myo streamer), written from the vendors' documents independently of bilateral_protocols, so the emulators test the drivers against something the drivers did not write; no DDS.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <test_depend>gtest</test_depend>
  <test_depend>bilateral_protocols</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

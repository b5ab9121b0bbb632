<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_drivers</name>
  <version>0.2.0</version>
  <description>Drivers of the real devices (AR.Drone, OptiTrack, XSens MVN, Myo streamer, haptic armband), each its own DDS participant, and their protocol emulators.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_components</depend>
  <depend>bilateral_protocols</depend>
  <depend>bilateral_device_emulation</depend>
  <depend>haptic_firmware</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

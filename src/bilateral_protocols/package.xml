<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_protocols</name>
  <version>0.2.0</version>
  <description>Wire protocols of the devices (Myo streamer, AR.Drone AT and navdata, XSens MVN, OptiTrack NatNet) as pure codecs, with a UDP socket; no DDS.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <test_depend>gtest</test_depend>
  <test_depend>clang</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_dds</name>
  <version>0.2.0</version>
  <description>The DDS layer: participants from named Fast DDS profiles, ROS 2 topic naming, QoS presets, typed publishers and subscribers, exit statistics, and the bilateral_topic tool.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_msgs_fastdds</depend>
  <depend>bilateral_config</depend>
  <depend>fastrtps</depend>
  <depend>yaml-cpp</depend>
  <depend>libssl-dev</depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

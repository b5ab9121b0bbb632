<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_msgs_fastdds</name>
  <version>0.2.0</version>
  <description>C++ types of every message of the topic contract, generated at build time from bilateral_idl by fastddsgen -typeros2 (ROS 2 type names), with generated field reflection.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <build_depend>bilateral_idl</build_depend>
  <build_depend>python3</build_depend>
  <depend>fastcdr</depend>
  <depend>fastrtps</depend>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>bilateral_msgs</name>
  <version>0.1.0</version>
  <description>C++ message types generated from idl/ by fastddsgen with ROS 2 type names.</description>
  <maintainer email="dev@example.com">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>bilateral_protocols</name>
  <version>0.1.0</version>
  <description>Wire protocols of the devices (codecs and UDP), no DDS.</description>
  <maintainer email="dev@example.com">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>bilateral_drivers</name>
  <version>0.1.0</version>
  <description>Drivers of the real devices (haptic armband).</description>
  <maintainer email="dev@example.com">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>bilateral_tools</name>
  <version>0.1.0</version>
  <description>Plots and replay of recordings.</description>
  <maintainer email="dev@example.com">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<package format="3">
  <name>haptic_firmware</name>
  <version>0.1.0</version>
  <description>Haptic armband firmware (ATmega328P) and its plain-C core.</description>
  <maintainer email="dev@example.com">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <export><build_type>cmake</build_type></export>
</package>

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>haptic_firmware</name>
  <version>1.0.0</version>
  <description>Haptic armband firmware (ATmega328P) built with avr-gcc, its plain-C core as a host library, and the simavr harness.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <buildtool_depend>gcc-avr</buildtool_depend>
  <build_depend>avr-libc</build_depend>
  <build_depend>pkg-config</build_depend>
  <test_depend>gtest</test_depend>
  <export><build_type>cmake</build_type></export>
</package>

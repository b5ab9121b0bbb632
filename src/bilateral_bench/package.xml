<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_bench</name>
  <version>0.2.0</version>
  <description>Benchmarks: planner against Boost and Moving AI, end-to-end latency.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_core</depend>
  <depend>bilateral_dds</depend>
  <depend>bilateral_components</depend>
  <depend>bilateral_config</depend>
  <build_depend>boost</build_depend>
  <export><build_type>cmake</build_type></export>
</package>

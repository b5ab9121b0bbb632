<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bilateral_tools</name>
  <version>0.2.0</version>
  <description>Tools on recordings and for the operator: Fig. 11/12 plots, replay, the GUI.</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>bilateral_cmake</buildtool_depend>
  <depend>bilateral_components</depend>
  <depend>bilateral_record</depend>
  <depend>libopencv-core-dev</depend>
  <depend>libopencv-imgproc-dev</depend>
  <depend>libopencv-imgcodecs-dev</depend>
  <export><build_type>cmake</build_type></export>
</package>

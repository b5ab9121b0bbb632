#!/usr/bin/env bash
# Turns idl/bilateral_msgs into a ROS 2 Jazzy interface package (rosidl, ament_cmake) named
# bilateral_msgs, so that `ros2 topic echo /uav/setpoint` and friends decode the custom topics:
# the DDS type names on the wire (bilateral_msgs::msg::dds_::Setpoint_) require that name. The
# project's own Fast DDS types are the package bilateral_msgs_fastdds, so both can live in one
# workspace.
#   launch_scripts/make_ros2_interface_package.sh ~/ros2_ws/src
#   cd ~/ros2_ws && colcon build --packages-select bilateral_msgs && source install/setup.bash
# Standard types (std_msgs, geometry_msgs, nav_msgs) come from ROS 2 itself: ours are identical.
set -euo pipefail
if [ $# -ne 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,10p' "$0"; [ $# -eq 1 ] && exit 0; exit 2
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$1/bilateral_msgs"
mkdir -p "$out/msg"
version="$(sed -n 's:.*<version>\(.*\)</version>.*:\1:p' "$root/idl/package.xml")"
python3 "$root/src/bilateral_msgs_fastdds/tools/idl_reflect.py" --msg "$out/msg" "$root/idl" "$root"/idl/bilateral_msgs/msg/*.idl
msgs=$(cd "$out" && ls msg/*.msg | sed 's/^/  "/; s/$/"/')
cat > "$out/package.xml" <<XML
<?xml version="1.0"?>
<package format="3">
  <name>bilateral_msgs</name>
  <version>$version</version>
  <description>ROS 2 interfaces of the bilateral UAV navigation stack's custom messages (generated from its idl/ by make_ros2_interface_package.sh).</description>
  <maintainer email="dev@bilateral-uav.org">bilateral team</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
XML
cat > "$out/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.8)
project(bilateral_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(\${PROJECT_NAME}
$msgs
  DEPENDENCIES std_msgs geometry_msgs)
ament_package()
CMAKE
echo "ROS 2 interface package written to $out"

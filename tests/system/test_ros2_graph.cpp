// The components as ROS 2 nodes, seen the way `ros2 node` and `ros2 param` see them:
// ros_discovery_info names every node with its endpoints, and the rcl_interfaces parameter
// services (matched by sample identity as rmw_fastrtps matches them) list, describe, get and set
// the components' parameters while the door experiment flies. bilateral_topic is the client
// (its ServiceClient writes requests as rmw_fastrtps's client does); the Cyclone DDS peer
// decodes ros_discovery_info in test_cyclone_interop.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "child_process.hpp"
#include "json_line.hpp"
#include "process_set.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::ProcessSet;
using bilateral::test::temp_path;
using bilateral::test::wait_until;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kConfig = CONFIG_DIR;

// One bilateral_topic call: its exit code and last JSON line.
struct Call {
  int rc;
  std::string json;
};
Call topic(std::vector<std::string> args, const std::string& tag) {
  std::vector<std::string> argv = {BILATERAL_TOPIC};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back("--json");
  if (args.front() != "echo" && args.front() != "nodes") {  // discovery and the answer: a loaded host is slow
    argv.push_back("--timeout");
    argv.push_back("10");
  }
  ChildProcess p(argv, temp_path(tag));
  const int rc = p.wait(30);
  return {rc, last_json_line(p.log())};
}

bool nodes_listed(const std::vector<std::string>& names) {
  const Call c = topic({"nodes", "--timeout", "1.5"}, "graph_nodes.log");
  if (c.rc != 0) return false;
  for (const auto& n : names)
    if (c.json.find("\"/" + n + "\"") == std::string::npos) return false;
  return true;
}

// The largest |x_sp - x_c| over n setpoints.
double largest_step(int n, const std::string& tag) {
  ChildProcess echo(
      {BILATERAL_TOPIC, "echo", "/uav/setpoint", "--json", "--count", std::to_string(n), "--timeout", "10"},
      temp_path(tag));
  echo.wait(15);
  std::istringstream lines(echo.log());
  std::string line;
  double largest = -1;
  while (std::getline(lines, line)) {
    if (line.find("\"x_sp\"") == std::string::npos) continue;
    const std::string c = line.substr(line.find("\"x_c\":"));
    const std::string sp = line.substr(line.find("\"x_sp\":"));
    const double dx = json_number(sp, "x") - json_number(c, "x"), dy = json_number(sp, "y") - json_number(c, "y");
    largest = std::max(largest, std::hypot(dx, dy));
  }
  return largest;
}
}  // namespace

// What a node publishes at start-up (parameter_handler's r_s, path_generator's /map) reaches a
// reader that joins later, within 1 s. Mutation checked: start() outside the shell's guard (the
// previous shells) leaves both queued until a first input, and both echoes time out.
TEST(Ros2Graph, ALoneNodesStartUpOutputsReachALateJoinerWithinOneSecond) {
  const std::string dir = temp_path("graph_lone");
  std::filesystem::create_directories(dir);
  ProcessSet set(kBin, kConfig, dir);
  set.start("parameter_handler");
  set.start("path_generator");
  ASSERT_TRUE(wait_until(
      [] {
        return nodes_listed({"parameter_handler", "path_generator"});
      },
      20))
      << set.log("parameter_handler") << set.log("path_generator");
  const Call rs = topic({"echo", "/uav/safety_distance", "--count", "1", "--timeout", "1"}, "graph_rs.log");
  EXPECT_EQ(rs.rc, 0) << "a lone parameter_handler's r_s within 1 s";
  EXPECT_NEAR(json_number(rs.json, "r_s"), 0.62, 1e-9) << rs.json;
  const Call map = topic({"echo", "/map", "--count", "1", "--timeout", "1"}, "graph_map.log");
  EXPECT_EQ(map.rc, 0) << "a lone path_generator's /map within 1 s";
}

// A running door experiment: every component is a node with its topics and parameter services.
// The operator waits 8 s before the first target, so R_max is set to 0.1 m through
// set_parameters before the flight: every setpoint step stays within 0.1 m while it flies; set
// back to 0.6 m, the steps lengthen at once. 50 m is refused with the range, a read-only
// parameter is refused, and the flight still ends at the target unharmed. Mutation checked: a
// set_parameters that is accepted but not applied to the selector (the shell's apply doing
// nothing) flies with 0.6 m steps and fails the 0.1 m check.
TEST(Ros2Graph, TheDoorExperimentsNodesAreListedAndRMaxIsSetWhileItFlies) {
  const std::string dir = temp_path("graph_door");
  std::filesystem::create_directories(dir);
  ProcessSet set(kBin, kConfig, dir);
  set.start_all({"operator_sim.start_delay=8"});
  ChildProcess monitor({kBin + "/mission_monitor", "--scenario", set.scenario(), "--out", dir}, dir + "/monitor.log");
  const std::vector<std::string> components = {
      "uav_sim",      "path_generator",     "setpoint_selector", "position_controller", "parameter_handler",
      "task_manager", "feedback_generator", "operator_sim",      "mission_monitor"};
  ASSERT_TRUE(wait_until([&] { return nodes_listed(components); }, 20)) << "every component is a node";

  const Call set_short = topic({"param", "set", "/setpoint_selector", "r_max", "0.1"}, "graph_set01.log");
  ASSERT_EQ(set_short.rc, 0) << set_short.json;
  const Call get = topic({"param", "get", "/setpoint_selector", "r_max"}, "graph_get.log");
  EXPECT_NE(get.json.find("\"value\":0.1}"), std::string::npos) << get.json;

  const Call info = topic({"node", "info", "/setpoint_selector"}, "graph_info.log");
  ASSERT_EQ(info.rc, 0) << info.json;
  EXPECT_NE(info.json.find("\"/uav/setpoint: bilateral_msgs/msg/Setpoint\""), std::string::npos) << info.json;
  EXPECT_NE(info.json.find("\"/uav/state: nav_msgs/msg/Odometry\""), std::string::npos) << info.json;
  EXPECT_NE(info.json.find("\"/setpoint_selector/set_parameters: rcl_interfaces/srv/SetParameters\""),
            std::string::npos)
      << info.json;
  const Call list = topic({"param", "list", "/setpoint_selector"}, "graph_list.log");
  ASSERT_EQ(list.rc, 0) << list.json;
  for (const char* p : {"r_max", "rate_hz", "blocked_time", "relocation_margin"})
    EXPECT_NE(list.json.find(std::string("\"") + p + "\""), std::string::npos) << p << ": " << list.json;
  const Call describe = topic({"param", "describe", "/setpoint_selector", "r_max"}, "graph_describe.log");
  EXPECT_NE(describe.json.find("\"range\":\"[0, 10]\""), std::string::npos) << describe.json;
  EXPECT_NE(describe.json.find("\"read_only\":false"), std::string::npos) << describe.json;
  const Call too_far = topic({"param", "set", "/setpoint_selector", "r_max", "50"}, "graph_set50.log");
  EXPECT_EQ(too_far.rc, 1);
  EXPECT_NE(too_far.json.find("\"successful\":false"), std::string::npos) << too_far.json;
  EXPECT_NE(too_far.json.find("(0, 10]"), std::string::npos) << "the refusal names the range: " << too_far.json;
  const Call read_only = topic({"param", "set", "/setpoint_selector", "rate_hz", "20.0"}, "graph_setro.log");
  EXPECT_EQ(read_only.rc, 1);
  EXPECT_NE(read_only.json.find("read-only"), std::string::npos) << read_only.json;

  // Flying with R_max 0.1 m: every step within it, and moving.
  ASSERT_TRUE(wait_until([&] { return largest_step(10, "graph_moving.log") > 0.05; }, 30)) << "the flight began";
  const double short_steps = largest_step(100, "graph_short.log");
  EXPECT_LE(short_steps, 0.1 + 1e-6) << "R_max 0.1 m while it flies";
  const Call set_back = topic({"param", "set", "/setpoint_selector", "r_max", "0.6"}, "graph_set06.log");
  ASSERT_EQ(set_back.rc, 0) << set_back.json;
  EXPECT_TRUE(wait_until([&] { return largest_step(25, "graph_long.log") > 0.15; }, 30))
      << "R_max 0.6 m again: longer steps";

  const int rc = monitor.wait(120);
  const std::string json = last_json_line(monitor.log());
  EXPECT_EQ(rc, 0) << json;
  EXPECT_EQ(json_number(json, "reached"), 1) << json;
  EXPECT_EQ(json_number(json, "collisions"), 0) << json;
}

// A driver is configured on the command line, not by a file: its options are its parameter table
// (bilateral_drivers/driver_params.hpp), and it serves the values it runs with read-only, so a
// ROS 2 user reads them with `ros2 param get`. myo_driver against a port nobody serves: it polls
// (and reports DEVICE_LOST), which does not matter here.
TEST(Ros2Graph, ADriverServesItsOptionsAsReadOnlyParameters) {
  const std::string dir = temp_path("graph_driver");
  std::filesystem::create_directories(dir);
  ChildProcess driver({kBin + "/myo_driver", "--rate", "20", "--port", "5999"}, dir + "/myo_driver.log");
  ASSERT_TRUE(wait_until([&] { return nodes_listed({"myo_driver"}); }, 20)) << driver.log();
  const Call rate = topic({"param", "get", "/myo_driver", "rate"}, "graph_driver_rate.log");
  ASSERT_EQ(rate.rc, 0) << rate.json;
  EXPECT_NE(rate.json.find("\"value\":20"), std::string::npos) << "the option given: " << rate.json;
  const Call timeout = topic({"param", "get", "/myo_driver", "timeout"}, "graph_driver_timeout.log");
  EXPECT_NE(timeout.json.find("\"value\":1"), std::string::npos) << "the table's default: " << timeout.json;
  const Call host = topic({"param", "get", "/myo_driver", "host"}, "graph_driver_host.log");
  EXPECT_NE(host.json.find("127.0.0.1"), std::string::npos) << host.json;
  const Call set = topic({"param", "set", "/myo_driver", "rate", "5.0"}, "graph_driver_set.log");
  EXPECT_EQ(set.rc, 1) << set.json;
  EXPECT_NE(set.json.find("read-only"), std::string::npos) << set.json;
}

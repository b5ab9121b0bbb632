// ardrone_oracle_vectors: what the project's AR.Drone driver says and reads, for node-ar-drone to
// judge (compare.mjs). One JSON document on stdout:
//  - "at": for each flight intent, the AT command ardrone_driver sends (protocols::at_ref and
//    at_pcmd, as ArdroneLinkNode sends them for a cmd_vel in the ardrone_autonomy convention);
//  - "navdata": the navdata datagrams the driver node tests feed the driver (from the device side,
//    bilateral_device_emulation), in hex, with the /uav/drone_status the driver node makes of
//    each (drivers::ArdroneLinkNode::on_navdata).
#include <cstdio>
#include <string>
#include <vector>

#include "bilateral_device_emulation/ardrone_device.hpp"
#include "bilateral_drivers/ardrone_link_node.hpp"
#include "bilateral_protocols/ardrone.hpp"

namespace pr = bilateral::protocols;
namespace dev = bilateral::device_side;

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\r')
      out += "\\r";
    else if (c == '"')
      out += "\\\"";
    else
      out += c;
  }
  return out + "\"";
}
std::string hex(const std::vector<uint8_t>& b) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (uint8_t x : b) {
    s += d[x >> 4];
    s += d[x & 15];
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1) {
    std::puts("usage: ardrone_oracle_vectors\nPrints the driver's AT commands and navdata readings as JSON.");
    return std::string(argv[1]) == "--help" ? 0 : 2;
  }
  struct Intent {
    const char* name;
    std::string at;
  };
  // cmd_vel (ardrone_autonomy): linear.x forward, linear.y left, linear.z up, angular.z counter-clockwise.
  const std::vector<Intent> intents = {
      {"takeoff", pr::at_ref(1, pr::kRefTakeoff)},
      {"land", pr::at_ref(1, pr::kRefBase)},
      {"emergency", pr::at_ref(1, pr::kRefEmergency)},
      {"hover", pr::at_pcmd(1, 0, 0, 0, 0)},
      {"front_0.5", pr::at_pcmd(1, 0.5, 0, 0, 0)},
      {"back_0.25", pr::at_pcmd(1, -0.25, 0, 0, 0)},
      {"left_0.4", pr::at_pcmd(1, 0, 0.4, 0, 0)},
      {"right_0.1", pr::at_pcmd(1, 0, -0.1, 0, 0)},
      {"up_0.2", pr::at_pcmd(1, 0, 0, 0.2, 0)},
      {"down_0.6", pr::at_pcmd(1, 0, 0, -0.6, 0)},
      {"clockwise_0.3", pr::at_pcmd(1, 0, 0, 0, -0.3)},
      {"counterClockwise_0.7", pr::at_pcmd(1, 0, 0, 0, 0.7)},
      {"front_0.5_left_0.4_up_0.2", pr::at_pcmd(1, 0.5, 0.4, 0.2, 0)},
  };
  std::string out = "{\"at\":{";
  for (std::size_t k = 0; k < intents.size(); ++k)
    out += std::string(k ? "," : "") + json_string(intents[k].name) + ":" + json_string(intents[k].at);
  out += "},\"navdata\":[";

  struct Case {
    uint32_t bits, control_state, battery;
    float pitch, roll, yaw;
    int32_t altitude;
    float vx, vy, vz;
  };
  const std::vector<Case> cases = {
      {0u, 2, 100, 0, 0, 0, 0, 0, 0, 0},
      {1u, 4, 87, -1500.0f, 2500.0f, 90000.0f, 1234, 100.0f, -50.0f, 5.0f},
      {1u | (1u << 6), 3, 55, 12345.5f, -678.25f, -179000.0f, 987, -431.5f, 12.25f, -3.5f},
      {(1u << 31), 0, 42, 0, 0, 45000.0f, 0, 0, 0, 0},
  };
  uint32_t sequence = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    dev::DroneTelemetry t;
    t.state_bits = c.bits;
    t.sequence = ++sequence;
    t.control_state = c.control_state;
    t.battery_percent = c.battery;
    t.pitch_mdeg = c.pitch;
    t.roll_mdeg = c.roll;
    t.yaw_mdeg = c.yaw;
    t.altitude_mm = c.altitude;
    t.vx_mm_s = c.vx;
    t.vy_mm_s = c.vy;
    t.vz_mm_s = c.vz;
    const auto bytes = dev::navdata_datagram(t);
    bilateral_msgs::msg::DroneStatus status;
    int published = 0;
    bilateral::drivers::ArdroneLinkNode node(
        {0.3, 1.0, false, "oracle"},
        {[&](const bilateral_msgs::msg::DroneStatus& s) {
           status = s;
           ++published;
         },
         [](const std::string&) {},
         [] {},
         [](const bilateral_msgs::msg::Warning&) {},
         {[](pr::DeviceFault, double, const std::string&, uint64_t) { return false; },
          [](pr::DeviceFault, const std::string&) {}}},
        bilateral::nodes::stamp_from_seconds);
    node.on_navdata(bytes.data(), bytes.size(), 0.0);
    char line[1024];
    std::snprintf(line, sizeof line,
                  "%s{\"hex\":\"%s\",\"published\":%d,\"state\":%u,\"emergency\":%s,"
                  "\"battery_percent\":%.6g,\"pitch_deg\":%.9g,\"roll_deg\":%.9g,\"yaw_deg\":%.9g,"
                  "\"altitude_m\":%.9g,\"vx_m_s\":%.9g,\"vy_m_s\":%.9g,\"sequence\":%u}",
                  k ? "," : "", hex(bytes).c_str(), published, static_cast<unsigned>(status.state()),
                  status.emergency() ? "true" : "false", static_cast<double>(status.battery_percent()),
                  static_cast<double>(status.pitch_deg()), static_cast<double>(status.roll_deg()),
                  static_cast<double>(status.yaw_deg()), static_cast<double>(status.altitude_m()),
                  static_cast<double>(status.vx_m_s()), static_cast<double>(status.vy_m_s()),
                  status.navdata_sequence());
    out += line;
  }
  out += "]}";
  std::puts(out.c_str());
  return 0;
}

#include "bilateral_device_emulation/ardrone_device.hpp"

#include <cstdlib>
#include <cstring>

#include "bilateral_device_emulation/byte_sink.hpp"

namespace bilateral::device_side {

std::vector<uint8_t> navdata_datagram(const DroneTelemetry& t) {
  ByteSink b(ByteSink::Order::Little);
  b.u32(0x55667788u);
  b.u32(t.state_bits);
  b.u32(t.sequence);
  b.u32(0);  // vision defined
  // navdata_demo_t: tag, size, ctrl_state, vbat_flying_percentage, theta, phi, psi, altitude,
  // vx, vy, vz, num_frames, detection_camera_rot[9], detection_camera_trans[3],
  // detection_tag_index, detection_camera_type, drone_camera_rot[9], drone_camera_trans[3]
  b.u16(0);
  b.u16(148);
  b.u32(t.control_state << 16);  // major state in the high half, minor state 0
  b.u32(t.battery_percent);
  b.f32(t.pitch_mdeg);
  b.f32(t.roll_mdeg);
  b.f32(t.yaw_mdeg);
  b.i32(t.altitude_mm);
  b.f32(t.vx_mm_s);
  b.f32(t.vy_mm_s);
  b.f32(t.vz_mm_s);
  b.u32(0);  // num_frames
  for (float r : {1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) b.f32(r);
  b.zeros(12);  // detection camera translation
  b.u32(0);     // tag index
  b.u32(0);     // camera type
  for (float r : {1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) b.f32(r);
  b.zeros(12);
  uint32_t sum = 0;
  for (uint8_t x : b.bytes()) sum += x;
  b.u16(0xFFFF);
  b.u16(8);
  b.u32(sum);
  return b.bytes();
}

std::vector<ReceivedAt> read_at_commands(const uint8_t* data, std::size_t size, std::size_t* bad) {
  std::vector<ReceivedAt> out;
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start < all.size()) {
    std::size_t cr = all.find('\r', start);
    if (cr == std::string::npos) {
      if (bad) ++*bad;  // an unterminated tail
      break;
    }
    const std::string line = all.substr(start, cr - start);
    start = cr + 1;
    const std::size_t eq = line.find('=');
    if (line.rfind("AT*", 0) != 0 || eq == std::string::npos || eq <= 3) {
      if (bad) ++*bad;
      continue;
    }
    ReceivedAt c;
    c.name = line.substr(3, eq - 3);
    std::vector<std::string> fields;
    std::size_t f = eq + 1;
    while (true) {
      const std::size_t comma = line.find(',', f);
      fields.push_back(line.substr(f, comma == std::string::npos ? std::string::npos : comma - f));
      if (comma == std::string::npos) break;
      f = comma + 1;
    }
    char* end = nullptr;
    const unsigned long seq = std::strtoul(fields[0].c_str(), &end, 10);
    if (fields[0].empty() || end == nullptr || *end != '\0') {
      if (bad) ++*bad;
      continue;
    }
    c.seq = static_cast<uint32_t>(seq);
    c.args.assign(fields.begin() + 1, fields.end());
    out.push_back(c);
  }
  return out;
}

float at_float_argument(const std::string& arg) {
  const int32_t bits = static_cast<int32_t>(std::strtol(arg.c_str(), nullptr, 10));
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace bilateral::device_side

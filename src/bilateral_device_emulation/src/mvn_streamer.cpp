#include "bilateral_device_emulation/mvn_streamer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "bilateral_device_emulation/byte_sink.hpp"

namespace bilateral::device_side {
namespace {
ByteSink header(int type, uint32_t sample, uint8_t datagram_counter, uint8_t items, uint32_t time_ms, uint8_t character,
                uint8_t body, uint8_t props, uint8_t fingers) {
  ByteSink h(ByteSink::Order::Big);
  char id[7];
  std::snprintf(id, sizeof id, "MXTP%02d", type);
  h.text(std::string(id, 6));
  h.u32(sample);
  h.u8(datagram_counter);
  h.u8(items);
  h.u32(time_ms);
  h.u8(character);
  h.u8(body);
  h.u8(props);
  h.u8(fingers);
  h.u16(0);  // reserved
  return h;  // the payload size (u16) follows
}

std::vector<uint8_t> finish(ByteSink h, const ByteSink& payload) {
  h.u16(static_cast<uint16_t>(payload.size()));
  h.text(std::string(payload.bytes().begin(), payload.bytes().end()));
  return h.bytes();
}

// Z-up -> the specification's Y-up (the inverse of the receiver's reading): (x, y, z)_yup =
// (y, z, x)_zup.
void to_yup(double& x, double& y, double& z) {
  const double a = x, b = y, c = z;
  x = b;
  y = c;
  z = a;
}

// Euler angles (degrees) of fixed-axis rotations about x, then y, then z, from a quaternion.
void quaternion_to_euler_xyz(double w, double x, double y, double z, double& rx, double& ry, double& rz) {
  const double r2d = 180.0 / M_PI;
  rx = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)) * r2d;
  ry = std::asin(std::max(-1.0, std::min(1.0, 2 * (w * y - z * x)))) * r2d;
  rz = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * r2d;
}

// Positions in metres, written as MVN Studio writes them: type 02 in m, types 01 and 03 in cm
// (what Xsens's own sample parser reads: EULERPOSITIONSCALE = 100 for 01 and 03 only).
void item(ByteSink& p, int type, const MvnSegmentPose& s) {
  const double unit = type == 2 ? 1.0 : 100.0;
  double x = unit * s.x, y = unit * s.y, z = unit * s.z;
  if (type == 2) {
    p.i32(s.segment_id);
    for (double c : {x, y, z, s.qw, s.qx, s.qy, s.qz}) p.f32(static_cast<float>(c));
    return;
  }
  to_yup(x, y, z);
  if (type == 3) {
    p.i32(256 * s.segment_id + 1);  // point 1 of the segment (spec 2.5.10)
    for (double c : {x, y, z}) p.f32(static_cast<float>(c));
    return;
  }
  double qx = s.qx, qy = s.qy, qz = s.qz;
  to_yup(qx, qy, qz);  // the rotation axis in the Y-up frame
  double rx, ry, rz;
  quaternion_to_euler_xyz(s.qw, qx, qy, qz, rx, ry, rz);
  p.i32(s.segment_id);
  for (double c : {x, y, z, rx, ry, rz}) p.f32(static_cast<float>(c));
}
}  // namespace

std::vector<std::vector<uint8_t>> mvn_pose_datagrams(const MvnStreamSettings& s, uint32_t sample, uint32_t time_ms,
                                                     const std::vector<MvnSegmentPose>& segments) {
  const std::size_t record = s.message_type == 1 ? 28 : s.message_type == 2 ? 32 : s.message_type == 3 ? 16 : 0;
  if (record == 0) throw std::invalid_argument("MVN pose message type must be 1, 2 or 3");
  std::size_t per = (s.max_datagram_bytes - 24) / record;
  per = std::max<std::size_t>(1, std::min<std::size_t>(per, 255));
  std::vector<std::vector<uint8_t>> out;
  const std::size_t parts = segments.empty() ? 1 : (segments.size() + per - 1) / per;
  for (std::size_t k = 0; k < parts; ++k) {
    const std::size_t first = k * per, last = std::min(segments.size(), first + per);
    const uint8_t counter = static_cast<uint8_t>(k | (k + 1 == parts ? 0x80 : 0x00));
    ByteSink h = header(s.message_type, sample, counter, static_cast<uint8_t>(last - first), time_ms, s.character,
                        s.body_segments, s.props, s.finger_segments);
    ByteSink p(ByteSink::Order::Big);
    for (std::size_t i = first; i < last; ++i) item(p, s.message_type, segments[i]);
    out.push_back(finish(h, p));
  }
  return out;
}

std::vector<uint8_t> mvn_meta_datagram(uint8_t character, uint32_t sample, const std::string& name) {
  ByteSink h = header(12, sample, 0x80, 1, 0, character, 23, 0, 0);
  ByteSink p(ByteSink::Order::Big);
  const std::string text = "name:" + name + "\nxmid:" + std::to_string(1000 + character) + "\n";
  p.i32(static_cast<int32_t>(text.size()));
  p.text(text);
  return finish(h, p);
}

std::vector<uint8_t> mvn_time_code_datagram(uint8_t character, uint32_t sample, uint32_t time_ms) {
  ByteSink h = header(25, sample, 0x80, 1, time_ms, character, 23, 0, 0);
  ByteSink p(ByteSink::Order::Big);
  char tc[16];
  std::snprintf(tc, sizeof tc, "%02u:%02u:%02u.%03u", time_ms / 3600000u, (time_ms / 60000u) % 60u,
                (time_ms / 1000u) % 60u, time_ms % 1000u);
  p.text(std::string(tc, 12));
  return finish(h, p);
}

std::vector<MvnSegmentPose> standing_person(double x, double y) {
  // Height and sideways offset (right is -y) of each segment's origin, m.
  static const double kZ[23] = {1.00, 1.10, 1.20, 1.30, 1.40, 1.55, 1.70, 1.45, 1.35, 1.10, 0.85, 1.45,
                                1.35, 1.10, 0.85, 0.90, 0.50, 0.08, 0.03, 0.90, 0.50, 0.08, 0.03};
  static const double kY[23] = {0,    0,    0,    0,     0,     0,     0,     -0.20, -0.22, -0.24, -0.25, 0.20,
                                0.22, 0.24, 0.25, -0.10, -0.10, -0.10, -0.10, 0.10,  0.10,  0.10,  0.10};
  std::vector<MvnSegmentPose> segs(23);
  for (int k = 0; k < 23; ++k) {
    auto& s = segs[static_cast<std::size_t>(k)];
    s.segment_id = k + 1;
    s.x = x;
    s.y = y + kY[k];
    s.z = kZ[k];
  }
  return segs;
}

}  // namespace bilateral::device_side

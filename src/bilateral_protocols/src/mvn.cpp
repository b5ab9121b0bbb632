#include "bilateral_protocols/mvn.hpp"

#include <cmath>
#include <cstring>

namespace bilateral::protocols {
namespace {
uint32_t be32(const uint8_t* p) {
  return (static_cast<uint32_t>(p[0]) << 24) | (static_cast<uint32_t>(p[1]) << 16) | (p[2] << 8) | p[3];
}
float bef(const uint8_t* p) {
  const uint32_t v = be32(p);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
std::optional<MvnDatagram> fail(std::string* e, const std::string& why) {
  if (e) *e = why;
  return std::nullopt;
}
bool documented_not_used(int type) {
  switch (type) {
    case 4:
    case 5:
    case 10:
    case 11:
    case 12:
    case 13:
    case 20:
    case 21:
    case 22:
    case 23:
    case 24:
    case 25:
      return true;
    default:
      return false;
  }
}
// Y-up (x, y, z) -> Z-up: (x_yup, y_yup, z_yup) = (y, z, x), so x = z_yup, y = x_yup, z = y_yup.
void yup_to_zup(float& x, float& y, float& z) {
  const float xs = x, ys = y, zs = z;
  x = zs;
  y = xs;
  z = ys;
}
// Quaternion of fixed-axis rotations about x, then y, then z (degrees): q = qz * qy * qx.
void euler_xyz_to_quaternion(float rx_deg, float ry_deg, float rz_deg, MvnItem& it) {
  const double k = M_PI / 360.0;  // half angle in radians
  const double cx = std::cos(rx_deg * k), sx = std::sin(rx_deg * k);
  const double cy = std::cos(ry_deg * k), sy = std::sin(ry_deg * k);
  const double cz = std::cos(rz_deg * k), sz = std::sin(rz_deg * k);
  it.qw = static_cast<float>(cz * cy * cx + sz * sy * sx);
  it.qx = static_cast<float>(cz * cy * sx - sz * sy * cx);
  it.qy = static_cast<float>(cz * sy * cx + sz * cy * sx);
  it.qz = static_cast<float>(sz * cy * cx - cz * sy * sx);
}
}  // namespace

std::optional<MvnDatagram> parse_mvn(const uint8_t* d, std::size_t n, std::string* error) {
  if (n < 24) return fail(error, "datagram of " + std::to_string(n) + " bytes is shorter than the 24-byte header");
  if (n > kMvnMaxDatagram) return fail(error, "datagram of " + std::to_string(n) + " bytes exceeds UDP's maximum");
  if (std::memcmp(d, "MXTP", 4) != 0) return fail(error, "no MXTP identifier");
  if (d[4] < '0' || d[4] > '9' || d[5] < '0' || d[5] > '9') return fail(error, "bad message type");
  MvnDatagram out;
  out.type = (d[4] - '0') * 10 + (d[5] - '0');
  out.sample = be32(d + 6);
  out.datagram_index = d[10] & 0x7F;
  out.last_of_sample = (d[10] & 0x80) != 0;
  const uint8_t items = d[11];
  out.time_ms = be32(d + 12);
  out.character = d[16];
  const uint16_t payload = static_cast<uint16_t>((d[22] << 8) | d[23]);
  if (payload != n - 24)
    return fail(error,
                "payload size field " + std::to_string(payload) + " but " + std::to_string(n - 24) + " bytes follow");
  const std::size_t record = out.type == 1 ? 28 : out.type == 2 ? 32 : out.type == 3 ? 16 : 0;
  if (record == 0) {
    if (documented_not_used(out.type)) return out;  // pose == false: skipped by its payload size
    return fail(error, "undocumented message type " + std::to_string(out.type));
  }
  out.pose = true;
  if (payload != items * record)
    return fail(error, std::to_string(items) + " items of " + std::to_string(record) + " bytes do not fill " +
                           std::to_string(payload) + " bytes");
  for (std::size_t k = 0; k < items; ++k) {
    const uint8_t* r = d + 24 + k * record;
    MvnItem it;
    it.id = static_cast<int32_t>(be32(r));
    it.x = bef(r + 4);
    it.y = bef(r + 8);
    it.z = bef(r + 12);
    if (out.type == 2) {
      it.has_orientation = true;
      it.qw = bef(r + 16);
      it.qx = bef(r + 20);
      it.qy = bef(r + 24);
      it.qz = bef(r + 28);
    } else {
      yup_to_zup(it.x, it.y, it.z);
      if (out.type == 1) {
        const float rx = bef(r + 16), ry = bef(r + 20), rz = bef(r + 24);
        if (!std::isfinite(rx) || !std::isfinite(ry) || !std::isfinite(rz)) return fail(error, "non-finite rotation");
        euler_xyz_to_quaternion(rx, ry, rz, it);  // in the Y-up frame
        yup_to_zup(it.qx, it.qy, it.qz);          // its axis turns with the frame
        it.has_orientation = true;
      }
    }
    for (float v : {it.x, it.y, it.z, it.qw, it.qx, it.qy, it.qz}) {
      if (!std::isfinite(v)) return fail(error, "non-finite position or orientation");
    }
    out.items.push_back(it);
  }
  return out;
}

std::optional<MvnSampleAssembler::Sample> MvnSampleAssembler::add(const MvnDatagram& d) {
  if (!d.pose) return std::nullopt;
  if (d.datagram_index == 0 && d.last_of_sample) {  // the usual case: the whole sample in one
    return Sample{d.type, d.character, d.sample, d.time_ms, d.items};
  }
  Pending& p = pending_[{d.character, d.type}];
  if (!p.parts.empty() && p.sample != d.sample) {
    ++incomplete_;  // a newer sample began before the older one was complete
    p = Pending{};
  }
  p.sample = d.sample;
  p.time_ms = d.time_ms;
  p.parts[d.datagram_index] = d.items;
  if (d.last_of_sample) p.last_index = d.datagram_index;
  if (p.last_index < 0 || p.parts.size() != static_cast<std::size_t>(p.last_index) + 1 ||
      p.parts.rbegin()->first != p.last_index)
    return std::nullopt;
  Sample s{d.type, d.character, p.sample, p.time_ms, {}};
  for (auto& [index, items] : p.parts) s.items.insert(s.items.end(), items.begin(), items.end());
  pending_.erase({d.character, d.type});
  return s;
}

}  // namespace bilateral::protocols

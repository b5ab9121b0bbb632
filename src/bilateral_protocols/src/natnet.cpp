#include "bilateral_protocols/natnet.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace bilateral::protocols {
namespace {
struct Reader {
  const uint8_t* p;
  std::size_t n, i = 0;
  void need(std::size_t k) {
    if (i + k > n) throw std::out_of_range("truncated");
  }
  uint16_t u16() {
    need(2);
    const uint16_t v = static_cast<uint16_t>(p[i] | (p[i + 1] << 8));
    i += 2;
    return v;
  }
  int32_t i32() {
    need(4);
    const uint32_t v = p[i] | (p[i + 1] << 8) | (p[i + 2] << 16) | (static_cast<uint32_t>(p[i + 3]) << 24);
    i += 4;
    return static_cast<int32_t>(v);
  }
  float f32() {
    const int32_t v = i32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  }
  void skip(std::size_t k) {
    need(k);
    i += k;
  }
  void skip_string() {
    const void* z = std::memchr(p + i, 0, n - i);
    if (!z) throw std::out_of_range("unterminated name");
    i = static_cast<std::size_t>(static_cast<const uint8_t*>(z) - p) + 1;
  }
};
struct Writer {
  std::vector<uint8_t> b;
  void u16(uint16_t v) {
    b.push_back(static_cast<uint8_t>(v));
    b.push_back(static_cast<uint8_t>(v >> 8));
  }
  void i32(int32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(static_cast<uint32_t>(v) >> (8 * k)));
  }
  void f32(float f) {
    int32_t v;
    std::memcpy(&v, &f, 4);
    i32(v);
  }
  std::vector<uint8_t> packet(uint16_t id) const {
    Writer w;
    w.u16(id);
    w.u16(static_cast<uint16_t>(b.size()));
    w.b.insert(w.b.end(), b.begin(), b.end());
    return w.b;
  }
};
bool at_least(NatNetVersion v, int major, int minor) {
  return v.major > major || (v.major == major && v.minor >= minor);
}
}  // namespace

std::vector<uint8_t> encode_connect() {
  Writer w;
  for (char c : std::string("bilateral_optitrack_driver")) w.b.push_back(static_cast<uint8_t>(c));
  w.b.resize(256, 0);
  return w.packet(kNatConnect);
}

std::vector<uint8_t> encode_server_info(const std::string& app, NatNetVersion v) {
  Writer w;
  std::string name = app.substr(0, 255);
  w.b.assign(name.begin(), name.end());
  w.b.resize(256, 0);
  for (uint8_t x : {uint8_t{2}, uint8_t{0}, uint8_t{0}, uint8_t{0}}) w.b.push_back(x);  // app version
  for (uint8_t x : {v.major, v.minor, uint8_t{0}, uint8_t{0}}) w.b.push_back(x);        // NatNet version
  return w.packet(kNatServerInfo);
}

std::optional<NatNetVersion> parse_server_info(const uint8_t* d, std::size_t n, std::string* error) {
  if (n < 4 + 256 + 8) {
    if (error) *error = "server info packet too short";
    return std::nullopt;
  }
  if ((d[0] | (d[1] << 8)) != kNatServerInfo) {
    if (error) *error = "not a server info packet";
    return std::nullopt;
  }
  return NatNetVersion{d[4 + 256 + 4], d[4 + 256 + 5]};
}

std::vector<uint8_t> encode_frame(const NatNetFrame& f, NatNetVersion v) {
  Writer w;
  w.i32(f.frame);
  w.i32(0);  // marker sets
  w.i32(0);  // legacy unlabeled markers
  w.i32(static_cast<int32_t>(f.bodies.size()));
  for (const auto& b : f.bodies) {
    w.i32(b.id);
    for (float x : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw}) w.f32(x);
    if (v.major < 3) w.i32(0);         // no per-body markers
    if (v.major >= 2) w.f32(0.0005f);  // mean marker error
    if (at_least(v, 2, 6)) w.u16(b.tracking_valid ? 1 : 0);
  }
  if (at_least(v, 2, 1)) w.i32(0);   // skeletons
  if (at_least(v, 2, 3)) w.i32(0);   // labeled markers
  if (at_least(v, 2, 9)) w.i32(0);   // force plates
  if (at_least(v, 2, 11)) w.i32(0);  // devices
  if (v.major < 3) w.f32(0.0f);      // latency
  w.i32(0);
  w.i32(0);  // timecode, subframe
  if (at_least(v, 2, 7)) {
    for (int k = 0; k < 8; ++k) w.b.push_back(0);  // timestamp (double)
  } else {
    w.f32(0.0f);
  }
  if (v.major >= 3) {
    for (int k = 0; k < 24; ++k) w.b.push_back(0);  // three high-resolution timestamps
    w.u16(0);                                       // frame params
  }
  return w.packet(kNatFrameOfData);
}

std::optional<NatNetFrame> parse_frame(const uint8_t* d, std::size_t n, NatNetVersion v, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<NatNetFrame> {
    if (error) *error = why;
    return std::nullopt;
  };
  try {
    Reader r{d, n};
    if (r.u16() != kNatFrameOfData) return fail("not a frame of data");
    const uint16_t size = r.u16();
    if (size != n - 4)
      return fail("payload size field " + std::to_string(size) + " but " + std::to_string(n - 4) + " bytes follow");
    NatNetFrame f;
    f.frame = r.i32();
    const int32_t sets = r.i32();
    if (sets < 0 || sets > 1000) return fail("implausible marker set count");
    for (int32_t s = 0; s < sets; ++s) {
      r.skip_string();
      const int32_t markers = r.i32();
      if (markers < 0 || markers > 10000) return fail("implausible marker count");
      r.skip(12 * static_cast<std::size_t>(markers));
    }
    const int32_t unlabeled = r.i32();
    if (unlabeled < 0 || unlabeled > 100000) return fail("implausible unlabeled marker count");
    r.skip(12 * static_cast<std::size_t>(unlabeled));
    const int32_t bodies = r.i32();
    if (bodies < 0 || bodies > 1000) return fail("implausible rigid body count");
    for (int32_t k = 0; k < bodies; ++k) {
      NatNetRigidBody b;
      b.id = r.i32();
      b.x = r.f32();
      b.y = r.f32();
      b.z = r.f32();
      b.qx = r.f32();
      b.qy = r.f32();
      b.qz = r.f32();
      b.qw = r.f32();
      if (v.major < 3) {
        const int32_t markers = r.i32();
        if (markers < 0 || markers > 1000) return fail("implausible rigid body marker count");
        r.skip(12 * static_cast<std::size_t>(markers));
        if (v.major >= 2) r.skip(8 * static_cast<std::size_t>(markers));  // ids + sizes
      }
      if (v.major >= 2) r.f32();  // mean error
      if (at_least(v, 2, 6)) b.tracking_valid = (r.u16() & 1) != 0;
      for (float x : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw}) {
        if (!std::isfinite(x)) return fail("non-finite rigid body pose");
      }
      f.bodies.push_back(b);
    }
    return f;  // skeletons, labeled markers and timing follow; a rigid-body client stops here
  } catch (const std::out_of_range& e) {
    return fail(std::string("packet ") + e.what());
  }
}

}  // namespace bilateral::protocols

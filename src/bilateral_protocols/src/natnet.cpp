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
    if (k > n - i) throw std::out_of_range("truncated");
  }
  uint16_t u16() {
    need(2);
    const uint16_t v = static_cast<uint16_t>(p[i] | (p[i + 1] << 8));
    i += 2;
    return v;
  }
  uint32_t u32() {
    need(4);
    const uint32_t v = p[i] | (p[i + 1] << 8) | (p[i + 2] << 16) | (static_cast<uint32_t>(p[i + 3]) << 24);
    i += 4;
    return v;
  }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  float f32() {
    const uint32_t v = u32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  }
  double f64() {
    need(8);
    uint64_t v = 0;
    for (int k = 7; k >= 0; --k) v = (v << 8) | p[i + static_cast<std::size_t>(k)];
    i += 8;
    double d;
    std::memcpy(&d, &v, 8);
    return d;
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
struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};
bool at_least(NatNetVersion v, int major, int minor) {
  return v.major > major || (v.major == major && v.minor >= minor);
}
int32_t count(Reader& r, int32_t max, const char* what) {
  const int32_t c = r.i32();
  if (c < 0 || c > max) throw Malformed(std::string("implausible ") + what + " count");
  return c;
}
// From 4.1 on every section's count is followed by its size in bytes; the parsed length must
// agree with it (a wrong layout assumption shows here, not as garbage further on).
struct Section {
  Reader& r;
  bool sized;
  std::size_t start = 0;
  int32_t bytes = -1;
  const char* name;
  Section(Reader& reader, NatNetVersion v, const char* what) : r(reader), sized(at_least(v, 4, 1)), name(what) {
    if (sized) {
      bytes = r.i32();
      if (bytes < 0) throw Malformed(std::string("negative size of the ") + what + " section");
    }
    start = r.i;
  }
  void end() const {
    if (sized && r.i - start != static_cast<std::size_t>(bytes))
      throw Malformed(std::string("the ") + name + " section declares " + std::to_string(bytes) + " bytes but holds " +
                      std::to_string(r.i - start));
  }
};
NatNetRigidBody rigid_body(Reader& r, NatNetVersion v) {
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
    const int32_t markers = count(r, 1000, "rigid body marker");
    r.skip(12 * static_cast<std::size_t>(markers));
    if (v.major >= 2) r.skip(8 * static_cast<std::size_t>(markers));  // ids + sizes
  }
  if (v.major >= 2) r.f32();  // mean marker error
  if (at_least(v, 2, 6)) b.tracking_valid = (r.u16() & 1) != 0;
  for (float x : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw}) {
    if (!std::isfinite(x)) throw Malformed("non-finite rigid body pose");
  }
  return b;
}
// Force plates and devices share a layout: id, channels, each channel a frame count and floats.
void analog_section(Reader& r, NatNetVersion v, const char* what) {
  const int32_t items = count(r, 1000, what);
  Section s(r, v, what);
  for (int32_t k = 0; k < items; ++k) {
    r.i32();  // id
    const int32_t channels = count(r, 1000, "channel");
    for (int32_t c = 0; c < channels; ++c) r.skip(4 * static_cast<std::size_t>(count(r, 100000, "channel frame")));
  }
  s.end();
}
}  // namespace

int natnet_message_id(const uint8_t* d, std::size_t n) { return n < 4 ? -1 : (d[0] | (d[1] << 8)); }

std::vector<uint8_t> encode_connect() {
  std::vector<uint8_t> b = {static_cast<uint8_t>(kNatConnect), 0, 0, 0};
  const std::string name = "bilateral_optitrack_driver";
  b.insert(b.end(), name.begin(), name.end());
  b.resize(4 + 256, 0);
  b[2] = 0;  // payload size 256, little-endian
  b[3] = 1;
  return b;
}

std::vector<uint8_t> encode_keepalive() { return {static_cast<uint8_t>(kNatKeepAlive), 0, 0, 0}; }

std::optional<NatNetVersion> parse_server_info(const uint8_t* d, std::size_t n, std::string* error) {
  if (natnet_message_id(d, n) != kNatServerInfo) {
    if (error) *error = "not a server info packet";
    return std::nullopt;
  }
  if (n < 4 + 256 + 8) {
    if (error) *error = "server info packet too short";
    return std::nullopt;
  }
  return NatNetVersion{d[4 + 256 + 4], d[4 + 256 + 5]};
}

std::string natnet_version_supported(NatNetVersion v) {
  if (v.major >= 2 && v.major <= 4) return "";
  return "NatNet " + std::to_string(v.major) + "." + std::to_string(v.minor) +
         " is not supported (this driver parses NatNet 2.0 to 4.x streams)";
}

std::optional<NatNetFrame> parse_frame(const uint8_t* d, std::size_t n, NatNetVersion v, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<NatNetFrame> {
    if (error) *error = why;
    return std::nullopt;
  };
  const std::string unsupported = natnet_version_supported(v);
  if (!unsupported.empty()) return fail(unsupported);
  try {
    Reader r{d, n};
    if (r.u16() != kNatFrameOfData) return fail("not a frame of data");
    const uint16_t size = r.u16();
    if (size != n - 4)
      return fail("payload size field " + std::to_string(size) + " but " + std::to_string(n - 4) + " bytes follow");
    NatNetFrame f;
    f.frame = r.i32();
    {
      const int32_t sets = count(r, 1000, "marker set");
      Section s(r, v, "marker set");
      for (int32_t k = 0; k < sets; ++k) {
        r.skip_string();
        r.skip(12 * static_cast<std::size_t>(count(r, 10000, "marker")));
      }
      s.end();
    }
    {
      const int32_t unlabeled = count(r, 100000, "unlabeled marker");
      Section s(r, v, "unlabeled marker");
      r.skip(12 * static_cast<std::size_t>(unlabeled));
      s.end();
    }
    {
      const int32_t bodies = count(r, 1000, "rigid body");
      Section s(r, v, "rigid body");
      for (int32_t k = 0; k < bodies; ++k) f.bodies.push_back(rigid_body(r, v));
      s.end();
    }
    if (at_least(v, 2, 1)) {
      const int32_t skeletons = count(r, 1000, "skeleton");
      Section s(r, v, "skeleton");
      for (int32_t k = 0; k < skeletons; ++k) {
        r.i32();  // skeleton id
        const int32_t bones = count(r, 1000, "skeleton bone");
        for (int32_t b = 0; b < bones; ++b) rigid_body(r, v);
      }
      s.end();
    }
    if (at_least(v, 4, 1)) {  // assets (Motive 3.1): skipped by their declared size
      count(r, 1000, "asset");
      const int32_t bytes = r.i32();
      if (bytes < 0) return fail("negative size of the asset section");
      r.skip(static_cast<std::size_t>(bytes));
    }
    if (at_least(v, 2, 3)) {
      const int32_t labeled = count(r, 100000, "labeled marker");
      Section s(r, v, "labeled marker");
      const std::size_t each = 4 + 12 + 4 + (at_least(v, 2, 6) ? 2 : 0) + (v.major >= 3 ? 4 : 0);
      r.skip(each * static_cast<std::size_t>(labeled));
      s.end();
    }
    if (at_least(v, 2, 9)) analog_section(r, v, "force plate");
    if (at_least(v, 2, 11)) analog_section(r, v, "device");
    // The suffix as PacketClient.cpp's UnpackFrameSuffixData reads it, per version.
    if (v.major < 3) r.f32();  // software latency (removed in 3.0)
    r.u32();                   // timecode
    r.u32();                   // timecode subframe
    if (at_least(v, 2, 6)) {   // the 2.5 sample reads no timestamp and no params
      f.timestamp_s = at_least(v, 2, 7) ? r.f64() : r.f32();
      f.has_timestamp = true;
      if (!std::isfinite(f.timestamp_s)) return fail("non-finite frame timestamp");
    }
    if (v.major >= 3) r.skip(24);  // camera mid-exposure, data received, transmit (u64 each)
    // The precision timestamp (seconds, fraction): PacketClient reads it from 4.1 (its 4.0 suffix
    // is 3.x's), the SDK's Python client from 4.0. A 4.0 frame is read either way: with it the
    // suffix is 8 bytes longer (10 or 14 bytes left here instead of 2 or 6), so the two readings
    // cannot be mistaken for each other.
    const std::size_t left = n - r.i;
    if (at_least(v, 4, 1) || (v.major == 4 && (left == 10 || left == 14))) r.skip(8);
    if (at_least(v, 2, 6)) r.u16();  // frame params
    // The end-of-data tag: the SDK's PacketClient.cpp ("end of data tag") and mocap_optitrack's
    // natnet_messages.cpp ("eod") read an int32 (0) here, so Motive sends it; the SDK's Python
    // client NatNetClient.py stops at the frame params and the SDK's packet description leaves it
    // out. Both readings are accepted.
    if (n - r.i == 4) {
      const int32_t eod = r.i32();
      if (eod != 0) return fail("end-of-data tag " + std::to_string(eod) + " where 0 is sent");
    }
    if (r.i != n) return fail(std::to_string(n - r.i) + " bytes after the end of the frame");
    return f;
  } catch (const Malformed& e) {
    return fail(e.what());
  } catch (const std::out_of_range& e) {
    return fail(std::string("packet ") + e.what());
  }
}

}  // namespace bilateral::protocols

#include "bilateral_device_emulation/natnet_server.hpp"

#include "bilateral_device_emulation/byte_sink.hpp"

namespace bilateral::device_side {
namespace {
constexpr uint16_t kServerInfo = 1, kFrameOfData = 7;

struct Version {
  int major, minor;
  bool since(int ma, int mi) const { return major > ma || (major == ma && minor >= mi); }
};

// A section: its count, then (NatNet 4.1 on) its size in bytes, patched in once it is written.
class Section {
 public:
  Section(ByteSink& out, Version v, int32_t count) : out_(out), sized_(v.since(4, 1)) {
    out_.i32(count);
    if (sized_) {
      at_ = out_.size();
      out_.u32(0);
    }
  }
  ~Section() {
    if (sized_) out_.patch(at_, out_.size() - at_ - 4, 4);
  }

 private:
  ByteSink& out_;
  bool sized_;
  std::size_t at_ = 0;
};

void rigid_body(ByteSink& out, const MocapRigidBody& b, Version v) {
  out.i32(b.id);
  for (float c : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw}) out.f32(c);
  if (v.major < 3) {  // before 3.0 the body's markers travel with it
    const int32_t n = static_cast<int32_t>(b.markers.size() / 3);
    out.i32(n);
    for (float c : b.markers) out.f32(c);
    if (v.major >= 2) {
      for (int32_t k = 0; k < n; ++k) out.i32(k + 1);   // marker ids
      for (int32_t k = 0; k < n; ++k) out.f32(0.014f);  // marker sizes
    }
  }
  if (v.major >= 2) out.f32(b.mean_error_m);
  if (v.since(2, 6)) out.u16(b.tracked ? 0x01 : 0x00);
}
}  // namespace

bool natnet_is_message(const uint8_t* d, std::size_t n, uint16_t id) {
  return n >= 4 && static_cast<uint16_t>(d[0] | (d[1] << 8)) == id;
}

std::vector<uint8_t> natnet_server_info(const std::string& app_name, uint8_t major, uint8_t minor) {
  ByteSink p(ByteSink::Order::Little);
  std::string name = app_name.substr(0, 255);
  p.text(name);
  p.zeros(256 - name.size());
  for (uint8_t b : {uint8_t{3}, uint8_t{1}, uint8_t{0}, uint8_t{0}}) p.u8(b);  // Motive version
  for (uint8_t b : {major, minor, uint8_t{0}, uint8_t{0}}) p.u8(b);            // NatNet version
  if (major >= 3) {
    p.u64(10000000);  // high-resolution clock frequency (Hz)
    p.u16(1511);      // data port
    p.u8(0);          // unicast
    for (uint8_t b : {uint8_t{239}, uint8_t{255}, uint8_t{42}, uint8_t{99}}) p.u8(b);
  }
  ByteSink packet(ByteSink::Order::Little);
  packet.u16(kServerInfo);
  packet.u16(static_cast<uint16_t>(p.size()));
  packet.text(std::string(p.bytes().begin(), p.bytes().end()));
  return packet.bytes();
}

std::vector<uint8_t> natnet_frame(const MocapFrame& f, uint8_t major, uint8_t minor) {
  const Version v{major, minor};
  ByteSink p(ByteSink::Order::Little);
  p.i32(f.number);
  {  // marker sets: Motive's "all" set and one per rigid body, when there are markers
    std::vector<float> all;
    for (const auto& b : f.bodies) all.insert(all.end(), b.markers.begin(), b.markers.end());
    Section s(p, v, all.empty() ? 0 : static_cast<int32_t>(f.bodies.size() + 1));
    if (!all.empty()) {
      p.text("all");
      p.u8(0);
      p.i32(static_cast<int32_t>(all.size() / 3));
      for (float c : all) p.f32(c);
      for (const auto& b : f.bodies) {
        p.text("body" + std::to_string(b.id));
        p.u8(0);
        p.i32(static_cast<int32_t>(b.markers.size() / 3));
        for (float c : b.markers) p.f32(c);
      }
    }
  }
  {  // legacy "other" (unlabeled) markers
    Section s(p, v, static_cast<int32_t>(f.unlabeled.size() / 3));
    for (float c : f.unlabeled) p.f32(c);
  }
  {
    Section s(p, v, static_cast<int32_t>(f.bodies.size()));
    for (const auto& b : f.bodies) rigid_body(p, b, v);
  }
  if (v.since(2, 1)) Section s(p, v, 0);  // skeletons
  if (v.since(4, 1)) Section s(p, v, 0);  // assets
  if (v.since(2, 3)) {                    // labeled markers: every body marker
    int32_t n = 0;
    for (const auto& b : f.bodies) n += static_cast<int32_t>(b.markers.size() / 3);
    Section s(p, v, n);
    for (const auto& b : f.bodies) {
      for (std::size_t k = 0; k + 2 < b.markers.size(); k += 3) {
        p.i32((b.id << 16) | static_cast<int32_t>(k / 3 + 1));  // model id << 16 | marker id
        p.f32(b.markers[k]);
        p.f32(b.markers[k + 1]);
        p.f32(b.markers[k + 2]);
        p.f32(0.014f);                     // size
        if (v.since(2, 6)) p.u16(0x04);    // model solved
        if (v.major >= 3) p.f32(0.0002f);  // residual
      }
    }
  }
  if (v.since(2, 9)) Section s(p, v, 0);   // force plates
  if (v.since(2, 11)) Section s(p, v, 0);  // devices
  if (v.major < 3) p.f32(0.004f);          // latency
  p.u32(0);                                // SMPTE timecode
  p.u32(0);                                // timecode subframe
  if (v.since(2, 7))
    p.f64(f.timestamp_s);
  else if (v.since(2, 6))  // before 2.6 no timestamp (nor frame params)
    p.f32(static_cast<float>(f.timestamp_s));
  if (v.major >= 3) {
    const uint64_t ticks = static_cast<uint64_t>(f.timestamp_s * 1e7);
    p.u64(ticks);          // camera mid-exposure
    p.u64(ticks + 20000);  // data received
    p.u64(ticks + 30000);  // transmit
  }
  if (v.since(4, 1)) {                            // 4.0's suffix is 3.x's
    p.u32(static_cast<uint32_t>(f.timestamp_s));  // precision timestamp, whole seconds
    p.u32(0);                                     // and fraction
  }
  if (v.since(2, 6)) p.u16(0);  // frame params
  p.i32(0);                     // end-of-data tag: Motive sends it, every public client reads it
  ByteSink packet(ByteSink::Order::Little);
  packet.u16(kFrameOfData);
  packet.u16(static_cast<uint16_t>(p.size()));
  packet.text(std::string(p.bytes().begin(), p.bytes().end()));
  return packet.bytes();
}

}  // namespace bilateral::device_side

#include "bilateral_protocols/ardrone.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace bilateral::protocols {
namespace {
uint32_t rd32(const uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24); }
uint16_t rd16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
float rdf(const uint8_t* p) {
  const uint32_t v = rd32(p);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
std::optional<Navdata> fail(std::string* e, const std::string& why) {
  if (e) *e = why;
  return std::nullopt;
}
constexpr std::size_t kDemoSize = 4 + 4 * 10;  // id + size, then ten 32-bit fields (the demo option's head)
}  // namespace

int32_t float_as_int(float f) {
  int32_t i;
  std::memcpy(&i, &f, 4);
  return i;
}

std::string at_ref(uint32_t seq, uint32_t bits) {
  return "AT*REF=" + std::to_string(seq) + "," + std::to_string(bits) + "\r";
}

std::string at_pcmd(uint32_t seq, double lx, double ly, double lz, double az) {
  auto c = [](double v) { return static_cast<float>(std::clamp(v, -1.0, 1.0)); };
  // 0 - v, not -v: a negated zero would travel as -2147483648 (the bits of -0.0f).
  const float roll = 0.0f - c(ly), pitch = 0.0f - c(lx), gaz = c(lz) + 0.0f, yaw = 0.0f - c(az);
  const bool hover = roll == 0 && pitch == 0 && gaz == 0 && yaw == 0;
  return "AT*PCMD=" + std::to_string(seq) + "," + (hover ? "0" : "1") + "," + std::to_string(float_as_int(roll)) + "," +
         std::to_string(float_as_int(pitch)) + "," + std::to_string(float_as_int(gaz)) + "," +
         std::to_string(float_as_int(yaw)) + "\r";
}

std::string at_comwdg(uint32_t seq) { return "AT*COMWDG=" + std::to_string(seq) + "\r"; }

std::string at_config(uint32_t seq, const std::string& key, const std::string& value) {
  return "AT*CONFIG=" + std::to_string(seq) + ",\"" + key + "\",\"" + value + "\"\r";
}

std::optional<Navdata> parse_navdata(const uint8_t* d, std::size_t n, std::string* error) {
  if (n < 16 + 8) return fail(error, "datagram of " + std::to_string(n) + " bytes is shorter than header + checksum");
  if (n > 4096) return fail(error, "datagram of " + std::to_string(n) + " bytes is oversized");
  if (rd32(d) != kNavdataHeader) return fail(error, "bad navdata header");
  Navdata out;
  out.state = rd32(d + 4);
  out.sequence = rd32(d + 8);
  std::size_t pos = 16;
  bool checked = false;
  while (pos + 4 <= n) {
    const uint16_t id = rd16(d + pos), size = rd16(d + pos + 2);
    if (size < 4 || pos + size > n) return fail(error, "option " + std::to_string(id) + " overruns the datagram");
    if (id == 0xFFFF) {
      if (size != 8) return fail(error, "checksum option of size " + std::to_string(size));
      uint32_t sum = 0;
      for (std::size_t i = 0; i < pos; ++i) sum += d[i];
      if (sum != rd32(d + pos + 4)) return fail(error, "checksum mismatch");
      checked = true;
      break;
    }
    if (id == 0) {
      if (size < kDemoSize) return fail(error, "demo option truncated");
      const uint8_t* p = d + pos + 4;
      out.has_demo = true;
      out.ctrl_state = rd32(p);
      out.battery_percent = rd32(p + 4);
      out.theta_mdeg = rdf(p + 8);
      out.phi_mdeg = rdf(p + 12);
      out.psi_mdeg = rdf(p + 16);
      out.altitude_mm = static_cast<int32_t>(rd32(p + 20));
      out.vx_mm_s = rdf(p + 24);
      out.vy_mm_s = rdf(p + 28);
      out.vz_mm_s = rdf(p + 32);
    }
    pos += size;
  }
  if (!checked) return fail(error, "no checksum option");
  return out;
}

}  // namespace bilateral::protocols

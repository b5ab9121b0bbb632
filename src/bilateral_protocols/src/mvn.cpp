#include "bilateral_protocols/mvn.hpp"

#include <cmath>
#include <cstring>

namespace bilateral::protocols {
namespace {
uint32_t be32(const uint8_t* p) { return (static_cast<uint32_t>(p[0]) << 24) | (p[1] << 16) | (p[2] << 8) | p[3]; }
float bef(const uint8_t* p) {
  const uint32_t v = be32(p);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
void put32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 3; i >= 0; --i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void putf(std::vector<uint8_t>& b, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put32(b, v);
}
std::optional<MvnDatagram> fail(std::string* e, const std::string& why) {
  if (e) *e = why;
  return std::nullopt;
}
}  // namespace

std::optional<MvnDatagram> parse_mvn(const uint8_t* d, std::size_t n, std::string* error) {
  if (n < 24) return fail(error, "datagram of " + std::to_string(n) + " bytes is shorter than the 24-byte header");
  if (std::memcmp(d, "MXTP", 4) != 0) return fail(error, "no MXTP identifier");
  if (d[4] < '0' || d[4] > '9' || d[5] < '0' || d[5] > '9') return fail(error, "bad message type");
  MvnDatagram out;
  out.type = (d[4] - '0') * 10 + (d[5] - '0');
  const std::size_t record = out.type == 1 ? 28 : out.type == 2 ? 32 : out.type == 3 ? 16 : 0;
  if (record == 0) return fail(error, "unsupported message type " + std::to_string(out.type));
  out.sample = static_cast<int32_t>(be32(d + 6));
  const uint8_t items = d[11];
  out.time_ms = be32(d + 12);
  const uint16_t payload = static_cast<uint16_t>((d[22] << 8) | d[23]);
  if (payload != n - 24)
    return fail(error,
                "payload size field " + std::to_string(payload) + " but " + std::to_string(n - 24) + " bytes follow");
  if (payload != items * record)
    return fail(error, std::to_string(items) + " items do not fill " + std::to_string(payload) + " bytes");
  for (std::size_t k = 0; k < items; ++k) {
    const uint8_t* r = d + 24 + k * record;
    MvnItem it{static_cast<int32_t>(be32(r)), bef(r + 4), bef(r + 8), bef(r + 12)};
    if (!std::isfinite(it.x) || !std::isfinite(it.y) || !std::isfinite(it.z)) return fail(error, "non-finite position");
    out.items.push_back(it);
  }
  return out;
}

std::vector<uint8_t> encode_mvn_quaternion(int32_t sample, uint32_t time_ms, const std::vector<MvnItem>& segments) {
  std::vector<uint8_t> b = {'M', 'X', 'T', 'P', '0', '2'};
  put32(b, static_cast<uint32_t>(sample));
  b.push_back(0x80);  // datagram counter: the last (only) datagram of the sample
  b.push_back(static_cast<uint8_t>(segments.size()));
  put32(b, time_ms);
  b.push_back(0);                                      // character ID
  b.push_back(static_cast<uint8_t>(segments.size()));  // body segments
  b.push_back(0);                                      // props
  b.push_back(0);                                      // finger segments
  b.push_back(0);
  b.push_back(0);  // reserved
  const uint16_t payload = static_cast<uint16_t>(segments.size() * 32);
  b.push_back(static_cast<uint8_t>(payload >> 8));
  b.push_back(static_cast<uint8_t>(payload));
  for (const auto& s : segments) {
    put32(b, static_cast<uint32_t>(s.id));
    putf(b, s.x);
    putf(b, s.y);
    putf(b, s.z);
    putf(b, 1.0f);  // quaternion w x y z: identity
    putf(b, 0.0f);
    putf(b, 0.0f);
    putf(b, 0.0f);
  }
  return b;
}

}  // namespace bilateral::protocols

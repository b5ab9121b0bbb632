#include "bilateral_protocols/myo_streamer.hpp"

#include <cstring>

namespace bilateral::protocols {
namespace {
struct Name {
  const char* text;
  uint8_t value;
};
constexpr Name kPoses[] = {{"rest", 0},          {"fist", 1},      {"waveIn", 2},   {"waveOut", 3},
                           {"fingersSpread", 4}, {"doubleTap", 5}, {"unknown", 255}};
constexpr Name kArms[] = {{"None", 0}, {"Right Arm", 1}, {"Left Arm", 2}};

bool lookup(const std::string& s, const Name* names, std::size_t n, uint8_t& out) {
  for (std::size_t i = 0; i < n; ++i) {
    if (s == names[i].text) {
      out = names[i].value;
      return true;
    }
  }
  return false;
}
bool angle(const std::string& s, uint8_t& out) {
  if (s.empty() || s.size() > 2) return false;
  int v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  if (v > 18) return false;
  out = static_cast<uint8_t>(v);
  return true;
}
std::optional<MyoSample> fail(std::string* error, const std::string& why) {
  if (error) *error = why;
  return std::nullopt;
}
}  // namespace

std::optional<MyoSample> parse_myo_reply(const uint8_t* data, std::size_t size, std::string* error) {
  if (size != kMyoReplySize) return fail(error, "datagram of " + std::to_string(size) + " bytes, expected 100");
  const void* nul = std::memchr(data, 0, size);
  if (nul == nullptr) return fail(error, "no NUL terminator in the 100 bytes");
  const std::string text(reinterpret_cast<const char*>(data), static_cast<const uint8_t*>(nul) - data);
  std::vector<std::string> f;
  std::size_t start = 0;
  while (true) {
    const std::size_t sep = text.find(" ; ", start);
    f.push_back(text.substr(start, sep == std::string::npos ? std::string::npos : sep - start));
    if (sep == std::string::npos) break;
    start = sep + 3;
  }
  if (f.size() != 6) return fail(error, "expected 6 fields separated by ' ; ', got " + std::to_string(f.size()));
  MyoSample s;
  if (f[0] == "Not on arm") {
    s.on_arm = false;
    s.pose = 255;
  } else if (lookup(f[0], kPoses, sizeof kPoses / sizeof kPoses[0], s.pose)) {
    s.on_arm = true;
  } else {
    return fail(error, "unknown pose '" + f[0] + "'");
  }
  if (!lookup(f[1], kArms, sizeof kArms / sizeof kArms[0], s.arm)) return fail(error, "unknown arm '" + f[1] + "'");
  if (f[2] == "Unlocked")
    s.unlocked = true;
  else if (f[2] == "Locked" || f[2] == "Nothing")
    s.unlocked = false;
  else
    return fail(error, "unknown lock state '" + f[2] + "'");
  if (!angle(f[3], s.roll) || !angle(f[4], s.pitch) || !angle(f[5], s.yaw)) {
    return fail(error, "roll/pitch/yaw must be integers 0..18");
  }
  return s;
}

}  // namespace bilateral::protocols

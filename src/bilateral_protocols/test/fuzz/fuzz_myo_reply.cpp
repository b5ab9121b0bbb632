// libFuzzer target: the Myo streamer reply parser must never crash, and whatever it accepts
// must round-trip through the encoder.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "bilateral_protocols/myo_streamer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  const auto s = bilateral::protocols::parse_myo_reply(data, size, &why);
  if (s) {
    const auto again = bilateral::protocols::encode_myo_reply(*s);
    const auto back = bilateral::protocols::parse_myo_reply(again.data(), again.size(), &why);
    if (!back || back->pose != s->pose || back->roll != s->roll || back->arm != s->arm) std::abort();
  }
  bilateral::protocols::is_myo_request(data, size);
  return 0;
}

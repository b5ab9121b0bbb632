// libFuzzer target: the Myo streamer reply parser must never crash, and whatever it accepts
// must be within the protocol's ranges.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "bilateral_protocols/myo_streamer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string why;
  const auto s = bilateral::protocols::parse_myo_reply(data, size, &why);
  if (s && (s->roll > 18 || s->pitch > 18 || s->yaw > 18 || s->arm > 2 || (!s->on_arm && s->pose != 255))) std::abort();
  return 0;
}

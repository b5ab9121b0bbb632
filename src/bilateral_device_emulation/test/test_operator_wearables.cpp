// The simulated operator's worn devices, read by the drivers' parsers (bilateral_protocols,
// written separately from the same documents): the suit's right hand is where the operator
// points, at segment 11 of the 23-segment model; the Myo streamer answers GET DATA (the
// thesis's 8-byte request) with the held pose and roll, and nothing else.
#include <gtest/gtest.h>

#include <cstring>

#include "bilateral_device_emulation/operator_wearables.hpp"
#include "bilateral_protocols/mvn.hpp"
#include "bilateral_protocols/myo_streamer.hpp"

namespace pr = bilateral::protocols;
namespace dev = bilateral::device_side;

TEST(OperatorWearables, TheSuitStreamsTheHandWhereTheOperatorPoints) {
  dev::OperatorWearables w;
  const auto datagrams = w.suit_sample(2.5, -1.25, 40);
  ASSERT_FALSE(datagrams.empty());
  int hands = 0, items = 0;
  for (const auto& d : datagrams) {
    std::string why;
    const auto m = pr::parse_mvn(d.data(), d.size(), &why);
    ASSERT_TRUE(m.has_value()) << why;
    EXPECT_EQ(m->type, 2);
    EXPECT_EQ(m->time_ms, 40u);
    for (const auto& it : m->items) {
      ++items;
      if (it.id != pr::kMvnRightHand) continue;
      ++hands;
      EXPECT_NEAR(it.x, 2.5, 1e-5);
      EXPECT_NEAR(it.y, -1.25, 1e-5);
      EXPECT_NEAR(it.z, 1.2, 1e-5);
    }
  }
  EXPECT_EQ(items, 23);
  EXPECT_EQ(hands, 1);
  EXPECT_EQ(w.samples_sent(), 1);
}

TEST(OperatorWearables, TheMyoStreamerAnswersGetDataWithTheHeldPose) {
  const auto reply =
      dev::OperatorWearables::myo_reply(reinterpret_cast<const uint8_t*>(pr::kMyoRequest), 8, 1, 14);  // a fist, rolled
  ASSERT_TRUE(reply.has_value());
  std::string why;
  const auto s = pr::parse_myo_reply(reply->data(), reply->size(), &why);
  ASSERT_TRUE(s.has_value()) << why;
  EXPECT_EQ(s->pose, 1);
  EXPECT_EQ(s->roll, 14);
  const auto unknown = dev::OperatorWearables::myo_reply(reinterpret_cast<const uint8_t*>(pr::kMyoRequest), 8, 200, 9);
  ASSERT_TRUE(unknown.has_value());
  EXPECT_EQ(pr::parse_myo_reply(unknown->data(), unknown->size(), &why)->pose, 255) << "no such pose: unknown";
  const uint8_t other[8] = {'G', 'E', 'T', ' ', 'T', 'I', 'M', 'E'};
  EXPECT_FALSE(dev::OperatorWearables::myo_reply(other, 8, 1, 9).has_value());
}

// AR.Drone AT commands byte for byte (the SDK guide's float encoding: -0.8 -> -1085485875) and
// the navdata parser against its encoder, with every corruption rejected.
#include <gtest/gtest.h>

#include "bilateral_protocols/ardrone.hpp"

namespace pr = bilateral::protocols;

TEST(ArdroneAt, FloatsTravelAsTheirIeeeBits) {
  EXPECT_EQ(pr::float_as_int(-0.8f), -1085485875);  // the example of the developer guide
  EXPECT_EQ(pr::float_as_int(0.0f), 0);
  EXPECT_EQ(pr::float_as_int(1.0f), 1065353216);
  EXPECT_EQ(pr::float_as_int(-1.0f), -1082130432);
}

TEST(ArdroneAt, CommandsInTheArdroneAutonomyConvention) {
  EXPECT_EQ(pr::at_ref(1, pr::kRefTakeoff), "AT*REF=1,290718208\r");
  EXPECT_EQ(pr::at_ref(2, pr::kRefBase), "AT*REF=2,290717696\r");  // land
  EXPECT_EQ(pr::at_ref(3, pr::kRefEmergency), "AT*REF=3,290717952\r");
  // Forward (linear.x > 0) is a negative pitch; left (linear.y > 0) a negative roll.
  EXPECT_EQ(pr::at_pcmd(4, 0.8, 0.0, 0.0, 0.0), "AT*PCMD=4,1,0,-1085485875,0,0\r");
  EXPECT_EQ(pr::at_pcmd(5, 0.0, -0.8, 0.0, 0.0), "AT*PCMD=5,1,1061997773,0,0,0\r");
  EXPECT_EQ(pr::at_pcmd(6, 0.0, 0.0, 0.0, 0.0), "AT*PCMD=6,0,0,0,0,0\r") << "all zero: hover mode";
  EXPECT_EQ(pr::at_pcmd(7, 3.0, 0.0, 0.0, 0.0), "AT*PCMD=7,1,0,-1082130432,0,0\r") << "clamped to -1";
  EXPECT_EQ(pr::at_comwdg(8), "AT*COMWDG=8\r");
  EXPECT_EQ(pr::at_config(9, "general:navdata_demo", "TRUE"), "AT*CONFIG=9,\"general:navdata_demo\",\"TRUE\"\r");
}

TEST(ArdroneNavdata, DemoOptionRoundTripsAndCorruptionIsRejected) {
  pr::Navdata n;
  n.state = 0x80000001;
  n.sequence = 4242;
  n.ctrl_state = 0x40000;
  n.battery_percent = 73;
  n.theta_mdeg = -1500.5f;
  n.phi_mdeg = 250.25f;
  n.psi_mdeg = 90000.0f;
  n.altitude_mm = 1012;
  n.vx_mm_s = 312.5f;
  n.vy_mm_s = -40.0f;
  auto bytes = pr::encode_navdata(n);
  std::string why;
  const auto back = pr::parse_navdata(bytes.data(), bytes.size(), &why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_TRUE(back->has_demo);
  EXPECT_EQ(back->sequence, 4242u);
  EXPECT_EQ(back->battery_percent, 73u);
  EXPECT_FLOAT_EQ(back->theta_mdeg, -1500.5f);
  EXPECT_EQ(back->altitude_mm, 1012);
  EXPECT_FLOAT_EQ(back->vy_mm_s, -40.0f);
  auto corrupt = bytes;
  corrupt[30] ^= 1;
  EXPECT_FALSE(pr::parse_navdata(corrupt.data(), corrupt.size(), &why).has_value());
  EXPECT_EQ(why, "checksum mismatch");
  EXPECT_FALSE(pr::parse_navdata(bytes.data(), bytes.size() - 8, &why).has_value());
  EXPECT_EQ(why, "no checksum option");
  corrupt = bytes;
  corrupt[0] = 0;
  EXPECT_FALSE(pr::parse_navdata(corrupt.data(), corrupt.size(), &why).has_value());
  EXPECT_EQ(why, "bad navdata header");
  corrupt = bytes;
  corrupt[18] = 0xFF;  // demo option size beyond the datagram
  EXPECT_FALSE(pr::parse_navdata(corrupt.data(), corrupt.size(), &why).has_value());
  EXPECT_NE(why.find("overruns"), std::string::npos);
  EXPECT_FALSE(pr::parse_navdata(bytes.data(), 10, &why).has_value());
}

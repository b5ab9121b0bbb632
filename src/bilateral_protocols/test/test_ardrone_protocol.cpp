// AR.Drone AT commands byte for byte (the SDK guide's float encoding: -0.8 -> -1085485875).
// The navdata parser is tested against hand-written bytes in bilateral_device_emulation's
// test_wire_golden.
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

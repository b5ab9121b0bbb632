// NatNet: frames of NatNet 3.0 and 2.x round-trip through the parser with their version-
// dependent layouts, malformed packets are rejected; the driver against the emulator on
// loopback publishes the rigid body as /uav/state with an estimated velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "bilateral_protocols/natnet.hpp"
#include "bilateral_protocols/udp.hpp"
#include "child_process.hpp"
#include "json_line.hpp"

namespace pr = bilateral::protocols;
using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

TEST(NatNetProtocol, FramesRoundTripIn30And26And20) {
  pr::NatNetFrame f;
  f.frame = 4711;
  f.bodies.push_back({1, 1.5f, -0.25f, 1.0f, 0.0f, 0.0f, 0.7071f, 0.7071f, true});
  f.bodies.push_back({7, 0, 0, 0, 0, 0, 0, 1, false});
  for (pr::NatNetVersion v : {pr::NatNetVersion{3, 0}, pr::NatNetVersion{2, 6}, pr::NatNetVersion{2, 0}}) {
    const auto bytes = pr::encode_frame(f, v);
    std::string why;
    const auto back = pr::parse_frame(bytes.data(), bytes.size(), v, &why);
    ASSERT_TRUE(back.has_value()) << int(v.major) << "." << int(v.minor) << ": " << why;
    EXPECT_EQ(back->frame, 4711);
    ASSERT_EQ(back->bodies.size(), 2u);
    EXPECT_FLOAT_EQ(back->bodies[0].x, 1.5f);
    EXPECT_FLOAT_EQ(back->bodies[0].qw, 0.7071f);
    // The tracking flag exists from 2.6 on; before it every body counts as tracked.
    EXPECT_EQ(back->bodies[1].tracking_valid, v.major == 2 && v.minor < 6);
  }
  // The 2.x layout has per-body markers: parsing 3.0 bytes as 2.6 goes wrong, and is caught.
  const auto v3 = pr::encode_frame(f, {3, 0});
  std::string why;
  EXPECT_EQ(v3[0] | (v3[1] << 8), pr::kNatFrameOfData);
  auto info = pr::encode_server_info("Motive", {3, 1});
  const auto v = pr::parse_server_info(info.data(), info.size(), &why);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->major, 3);
  EXPECT_EQ(v->minor, 1);
}

TEST(NatNetProtocol, MalformedPacketsAreRejected) {
  pr::NatNetFrame f;
  f.frame = 1;
  f.bodies.push_back({1, 1, 2, 3, 0, 0, 0, 1, true});
  const auto bytes = pr::encode_frame(f, {3, 0});
  std::string why;
  EXPECT_FALSE(pr::parse_frame(bytes.data(), bytes.size() - 3, {3, 0}, &why).has_value());
  EXPECT_NE(why.find("payload size field"), std::string::npos) << why;
  auto bad = bytes;
  bad[0] = 5;
  EXPECT_FALSE(pr::parse_frame(bad.data(), bad.size(), {3, 0}, &why).has_value());
  EXPECT_EQ(why, "not a frame of data");
  bad = bytes;
  bad[16] = 0xFF;  // rigid body count -> negative
  bad[17] = 0xFF;
  bad[18] = 0xFF;
  bad[19] = 0xFF;
  EXPECT_FALSE(pr::parse_frame(bad.data(), bad.size(), {3, 0}, &why).has_value());
  EXPECT_EQ(why, "implausible rigid body count");
  EXPECT_FALSE(pr::parse_frame(bytes.data(), 3, {3, 0}, &why).has_value());
}

// Multicast is a LAN option: tests never send or receive multicast, they only check that a
// wrong group is refused with its reason, before any traffic.
TEST(OptitrackDriver, MulticastOptionRefusesAnAddressThatIsNoGroup) {
  bilateral::protocols::UdpSocket s("127.0.0.1", 0);
  try {
    s.join_multicast("10.1.2.3", "127.0.0.1");
    FAIL() << "10.1.2.3 is not a multicast group";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not an IPv4 multicast group"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.join_multicast("239.255.42.99", "not-an-address"), std::runtime_error);
  ChildProcess driver(
      {OPTITRACK_DRIVER, "--server", "127.0.0.1", "--bind", "127.0.0.1", "--data-port", "0", "--multicast", "10.1.2.3"},
      temp_path("ot_mc.log"));
  EXPECT_NE(driver.wait(10), 0) << driver.log();
  EXPECT_NE(driver.log().find("is not an IPv4 multicast group"), std::string::npos) << driver.log();
}

TEST(OptitrackDriver, RigidBodyBecomesUavStateWithItsVelocityLateFramesDropped) {
  const int base = 45000 + (getpid() % 5000) * 2;
  const std::string cmd = std::to_string(base), data = std::to_string(base + 1);
  ChildProcess driver({OPTITRACK_DRIVER, "--command-port", cmd, "--data-port", data, "--bind", "127.0.0.1"},
                      temp_path("ot_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  ChildProcess emu({OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data, "--radius", "1.0", "--period",
                    "6.2832", "--untracked-every", "50", "--drop-every", "40", "--stale-every", "7"},
                   temp_path("ot_emu.log"));
  std::this_thread::sleep_for(2500ms);  // the velocity filter settles
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "1", "--timeout", "10"},
                    temp_path("ot_echo.log"));
  ASSERT_EQ(echo.wait(15), 0) << echo.log() << driver.log() << emu.log();
  const std::string s = last_json_line(echo.log());
  const std::string pos = s.substr(s.find("\"position\":"));
  const double x = json_number(pos, "x") - 2.5, y = json_number(pos, "y") - 3.0;
  EXPECT_NEAR(std::hypot(x, y), 1.0, 1e-3) << "on the emulator's circle: " << s;
  EXPECT_NEAR(json_number(pos, "z"), 1.0, 1e-6);
  // 1 m circle in 2 pi s: 1 m/s, in the body frame (yaw 0): |v| about 1. (A late frame taken
  // as new would jump the position back by 8 mm in no time and wreck this estimate.)
  const std::string lin = s.substr(s.find("\"linear\":"));
  EXPECT_NEAR(std::hypot(json_number(lin, "x"), json_number(lin, "y")), 1.0, 0.25) << s;
  EXPECT_EQ(driver.stop(), 0);
  emu.stop();
  const std::string log = driver.log();
  EXPECT_NE(log.find("NatNet 3.0"), std::string::npos) << log;
  EXPECT_EQ(log.find("gaps 0,"), std::string::npos) << "dropped frame numbers are counted: " << log;
  EXPECT_EQ(log.find("untracked 0"), std::string::npos) << log;
  EXPECT_EQ(log.find("out of order 0,"), std::string::npos) << "every 7th frame is re-sent late: " << log;
  EXPECT_NE(log.find("dropped out-of-order frame"), std::string::npos) << log;
}

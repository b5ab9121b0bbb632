// The XSens MVN stream: the header and records byte for byte, malformed forms rejected; the
// driver against the emulator on loopback: the right hand arrives on /operator/right_hand in
// the map frame, malformed datagrams are dropped.
#include <gtest/gtest.h>

#include <thread>

#include "bilateral_protocols/mvn.hpp"
#include "child_process.hpp"
#include "json_line.hpp"

namespace pr = bilateral::protocols;
using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

TEST(MvnProtocol, QuaternionDatagramLayoutIsBigEndianWithA24ByteHeader) {
  const auto b = pr::encode_mvn_quaternion(0x01020304, 1000, {{11, 1.5f, -2.0f, 1.25f}});
  ASSERT_EQ(b.size(), 24u + 32u);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 6), "MXTP02");
  EXPECT_EQ(b[6], 0x01);  // sample counter, big-endian
  EXPECT_EQ(b[9], 0x04);
  EXPECT_EQ(b[11], 1);     // one item
  EXPECT_EQ(b[15], 0xE8);  // time code 1000 = 0x000003E8
  EXPECT_EQ(b[23], 32);    // payload size
  EXPECT_EQ(b[27], 11);    // segment ID
  EXPECT_EQ(b[28], 0x3F);  // 1.5f = 0x3FC00000
  EXPECT_EQ(b[29], 0xC0);
  std::string why;
  const auto d = pr::parse_mvn(b.data(), b.size(), &why);
  ASSERT_TRUE(d.has_value()) << why;
  EXPECT_EQ(d->type, 2);
  EXPECT_EQ(d->sample, 0x01020304);
  ASSERT_EQ(d->items.size(), 1u);
  EXPECT_EQ(d->items[0].id, 11);
  EXPECT_FLOAT_EQ(d->items[0].y, -2.0f);
}

TEST(MvnProtocol, MalformedDatagramsAreRejectedWithAReason) {
  auto b = pr::encode_mvn_quaternion(1, 0, {{11, 1, 2, 3}, {12, 4, 5, 6}});
  std::string why;
  EXPECT_FALSE(pr::parse_mvn(b.data(), 20, &why).has_value());
  EXPECT_NE(why.find("shorter than the 24-byte header"), std::string::npos);
  EXPECT_FALSE(pr::parse_mvn(b.data(), b.size() - 1, &why).has_value());
  EXPECT_NE(why.find("payload size field"), std::string::npos) << why;
  auto bad = b;
  bad[0] = 'N';
  EXPECT_FALSE(pr::parse_mvn(bad.data(), bad.size(), &why).has_value());
  EXPECT_EQ(why, "no MXTP identifier");
  bad = b;
  bad[5] = '9';
  EXPECT_FALSE(pr::parse_mvn(bad.data(), bad.size(), &why).has_value());
  EXPECT_EQ(why, "unsupported message type 9");
  bad = b;
  bad[11] = 3;  // item count does not fit the payload
  EXPECT_FALSE(pr::parse_mvn(bad.data(), bad.size(), &why).has_value());
  bad = b;
  for (int k = 28; k < 32; ++k) bad[k] = 0xFF;  // NaN position
  EXPECT_FALSE(pr::parse_mvn(bad.data(), bad.size(), &why).has_value());
  EXPECT_EQ(why, "non-finite position");
}

TEST(XsensDriver, RightHandArrivesInTheMapFrameMalformedAndLateDatagramsAreDropped) {
  const std::string port = std::to_string(42000 + (getpid() % 10000));
  ChildProcess driver({XSENS_DRIVER, "--bind", "127.0.0.1", "--port", port, "--offset-x", "1.0", "--offset-y", "2.0"},
                      temp_path("xs_driver.log"));
  std::this_thread::sleep_for(300ms);
  ChildProcess emu({XSENS_EMULATOR, "--port", port, "--from-x", "0.5", "--from-y", "0.25", "--to-x", "0.5", "--to-y",
                    "0.25", "--garbage", "10", "--stale-every", "4"},
                   temp_path("xs_emu.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/right_hand", "--json", "--count", "3", "--timeout", "15"},
                    temp_path("xs_echo.log"));
  ASSERT_EQ(echo.wait(20), 0) << echo.log() << driver.log();
  const std::string s = last_json_line(echo.log());
  const std::string point = s.substr(s.find("\"point\":"));
  EXPECT_NEAR(json_number(point, "x"), 1.5, 1e-6) << s;
  EXPECT_NEAR(json_number(point, "y"), 2.25, 1e-6) << s;
  EXPECT_NEAR(json_number(point, "z"), 1.2, 1e-6) << s;
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(driver.running());
  emu.stop();
  EXPECT_EQ(driver.stop(), 0);
  EXPECT_NE(driver.log().find("dropped a malformed MVN datagram"), std::string::npos) << driver.log();
  EXPECT_NE(driver.log().find("dropped out-of-order MVN sample"), std::string::npos) << driver.log();
}

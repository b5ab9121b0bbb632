// The Myo streamer protocol: byte-exact replies, every malformed form rejected with a reason;
// and the driver against the emulator on loopback: poses become /operator/myo and gesture
// events, malformed replies are counted and dropped, a silent streamer raises DEVICE_LOST.
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "bilateral_protocols/myo_streamer.hpp"
#include "child_process.hpp"

namespace pr = bilateral::protocols;
using bilateral::test::ChildProcess;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

TEST(MyoProtocol, ReplyIsThe100ByteTextOfTheStreamer) {
  pr::MyoSample s;
  s.on_arm = true;
  s.pose = 4;
  s.arm = 1;
  s.unlocked = true;
  s.roll = 12;
  s.pitch = 9;
  s.yaw = 0;
  const auto b = pr::encode_myo_reply(s);
  ASSERT_EQ(b.size(), 100u);
  EXPECT_STREQ(reinterpret_cast<const char*>(b.data()), "fingersSpread ; Right Arm ; Unlocked ; 12 ; 9 ; 0");
  std::string why;
  const auto back = pr::parse_myo_reply(b.data(), b.size(), &why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_EQ(back->pose, 4);
  EXPECT_EQ(back->arm, 1);
  EXPECT_TRUE(back->unlocked);
  EXPECT_EQ(back->roll, 12);
  EXPECT_EQ(back->yaw, 0);
  EXPECT_TRUE(pr::is_myo_request(reinterpret_cast<const uint8_t*>("GET DATA"), 8));
  EXPECT_TRUE(pr::is_myo_request(reinterpret_cast<const uint8_t*>("GET DATA\0"), 9)) << "the Python client's NUL";
  EXPECT_FALSE(pr::is_myo_request(reinterpret_cast<const uint8_t*>("GET DAT"), 7));
}

TEST(MyoProtocol, NotOnArmAndMalformedReplies) {
  std::vector<uint8_t> b(100, 0);
  auto put = [&](const char* text) {
    std::fill(b.begin(), b.end(), 0);
    std::memcpy(b.data(), text, std::strlen(text));
  };
  std::string why;
  put("Not on arm ; None ; Nothing ; 0 ; 0 ; 0");
  auto s = pr::parse_myo_reply(b.data(), b.size(), &why);
  ASSERT_TRUE(s.has_value()) << why;
  EXPECT_FALSE(s->on_arm);
  EXPECT_EQ(s->pose, 255);
  struct Bad {
    const char* text;
    const char* reason;
  };
  for (const Bad& c : {Bad{"fist ; Right Arm ; Unlocked ; 19 ; 0 ; 0", "0..18"},
                       Bad{"fist ; Right Arm ; Unlocked ; -1 ; 0 ; 0", "0..18"},
                       Bad{"punch ; Right Arm ; Unlocked ; 1 ; 0 ; 0", "unknown pose 'punch'"},
                       Bad{"fist ; Third Arm ; Unlocked ; 1 ; 0 ; 0", "unknown arm"},
                       Bad{"fist ; Right Arm ; Open ; 1 ; 0 ; 0", "unknown lock state"},
                       Bad{"fist ; Right Arm ; Unlocked ; 1 ; 0", "expected 6 fields"}}) {
    put(c.text);
    EXPECT_FALSE(pr::parse_myo_reply(b.data(), b.size(), &why).has_value()) << c.text;
    EXPECT_NE(why.find(c.reason), std::string::npos) << c.text << ": " << why;
  }
  EXPECT_FALSE(pr::parse_myo_reply(b.data(), 64, &why).has_value());
  EXPECT_EQ(why, "datagram of 64 bytes, expected 100");
  std::vector<uint8_t> full(100, 'x');
  EXPECT_FALSE(pr::parse_myo_reply(full.data(), full.size(), &why).has_value());
  EXPECT_EQ(why, "no NUL terminator in the 100 bytes");
}

TEST(MyoDriver, EmulatedPosesBecomeMyoStateAndGestureEventsMalformedOnesAreDropped) {
  const std::string port = std::to_string(20000 + (getpid() % 20000));
  ChildProcess emu(
      {MYO_EMULATOR, "--port", port, "--script", "0:rest:9,1.5:fist:9,2.0:fist:12,3.0:rest:12", "--garbage", "4"},
      temp_path("myo_emu.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/gesture", "--json", "--count", "2", "--timeout", "20"},
                    temp_path("myo_echo.log"));
  std::this_thread::sleep_for(300ms);
  ChildProcess driver({MYO_DRIVER, "--port", port}, temp_path("myo_driver.log"));
  ASSERT_EQ(echo.wait(25), 0) << echo.log() << driver.log();
  const std::string log = echo.log();
  EXPECT_NE(log.find("\"gesture\":1,\"previous\":0"), std::string::npos) << "rest -> fist\n" << log;
  EXPECT_NE(log.find("\"gesture\":0,\"previous\":1"), std::string::npos) << "fist -> rest\n" << log;
  EXPECT_EQ(emu.stop(), 0);
  // Silence: DEVICE_LOST within the 1 s timeout.
  ChildProcess lost({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "1", "--timeout", "10"},
                    temp_path("myo_lost.log"));
  ASSERT_EQ(lost.wait(15), 0) << lost.log() << driver.log();
  EXPECT_NE(lost.log().find("\"code\":5"), std::string::npos) << lost.log();
  EXPECT_TRUE(driver.running()) << "malformed replies and silence never crash the driver";
  EXPECT_EQ(driver.stop(), 0);
  EXPECT_NE(driver.log().find("dropped a malformed reply"), std::string::npos) << driver.log();
}

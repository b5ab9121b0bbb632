// ardrone_driver against ardrone_emulator on loopback: take-off, cmd_vel forward becomes a
// forward flight reported by navdata on /uav/drone_status, corrupt navdata is counted and
// dropped, and SIGTERM lands the drone.
#include <gtest/gtest.h>

#include <thread>

#include "child_process.hpp"
#include "json_line.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

TEST(ArdroneDriver, TakesOffFliesForwardOnCmdVelReportsNavdataAndLandsOnShutdown) {
  const int base = 30000 + (getpid() % 10000) * 2;
  const std::string at = std::to_string(base), nav = std::to_string(base + 1);
  ChildProcess emu({ARDRONE_EMULATOR, "--at-port", at, "--navdata-port", nav, "--garbage", "7"}, temp_path("ar_emu.log"));
  std::this_thread::sleep_for(200ms);
  ChildProcess driver({ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", nav, "--takeoff"},
                      temp_path("ar_driver.log"));
  std::this_thread::sleep_for(3000ms);  // take-off to about 1 m
  ChildProcess forward({BILATERAL_TOPIC, "pub", "/uav/cmd_vel", "{linear: {x: 0.5}}", "--count", "100", "--rate", "50",
                        "--wait-match", "5"},
                       temp_path("ar_cmd.log"));
  std::this_thread::sleep_for(1500ms);
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "1", "--timeout", "10"},
                    temp_path("ar_echo.log"));
  ASSERT_EQ(echo.wait(15), 0) << echo.log() << driver.log() << emu.log();
  const std::string s = last_json_line(echo.log());
  EXPECT_TRUE(json_number(s, "state") == 3 || json_number(s, "state") == 4) << "flying or hovering: " << s;
  EXPECT_NEAR(json_number(s, "altitude_m"), 1.0, 0.25) << s;
  EXPECT_GT(json_number(s, "vx_m_s"), 0.2) << "forward, in the body frame: " << s;
  EXPECT_LT(json_number(s, "pitch_deg"), -1.0) << "nose down (AR.Drone sign): " << s;
  EXPECT_GT(json_number(s, "navdata_errors"), 0) << "every 7th datagram is corrupt";
  EXPECT_NE(s.find("\"connected\":true"), std::string::npos);
  ASSERT_EQ(forward.wait(10), 0);
  EXPECT_EQ(driver.stop(), 0) << driver.log();
  std::this_thread::sleep_for(300ms);
  EXPECT_NE(emu.log().find("taking off"), std::string::npos) << emu.log();
  EXPECT_NE(emu.log().find("landing"), std::string::npos) << "SIGTERM lands the drone\n" << emu.log();
  EXPECT_NE(driver.log().find("dropped navdata (checksum mismatch)"), std::string::npos) << driver.log();
}

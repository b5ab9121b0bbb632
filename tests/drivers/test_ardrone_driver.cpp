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
  ChildProcess emu(
      {ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav, "--garbage", "7", "--stale-every", "5"},
      temp_path("ar_emu.log"));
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
  EXPECT_NE(driver.log().find("dropped out-of-order navdata"), std::string::npos) << driver.log();
}

namespace {
// One /uav/drone_status sample, read by bilateral_topic (JSON line).
std::string drone_status(const std::string& tag) {
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "1", "--timeout", "10"},
                    temp_path(tag));
  if (echo.wait(15) != 0) return "";
  return last_json_line(echo.log());
}
int flight_command(int command) {
  ChildProcess pub({BILATERAL_TOPIC, "pub", "/uav/flight_command",
                    "{command: " + std::to_string(command) + ", source: test}", "--wait-match", "5"},
                   temp_path("ar_fc.log"));
  return pub.wait(10);
}
}  // namespace

TEST(ArdroneDriver, TakesOffAndLandsOnFlightCommandsAndIgnoresCmdVelWhileLanded) {
  const int base = 30000 + (getpid() % 10000) * 2 + 1;  // not the ports of the test above
  const std::string at = std::to_string(base + 2), nav = std::to_string(base + 3);
  ChildProcess emu({ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav}, temp_path("ar2_emu.log"));
  std::this_thread::sleep_for(200ms);
  ChildProcess driver({ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", nav},
                      temp_path("ar2_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  // cmd_vel forward all along: it must move the drone only while it is meant to fly.
  ChildProcess forward({BILATERAL_TOPIC, "pub", "/uav/cmd_vel", "{linear: {x: 0.3}}", "--count", "600", "--rate", "50",
                        "--wait-match", "5"},
                       temp_path("ar2_cmd.log"));
  std::this_thread::sleep_for(1500ms);
  std::string s = drone_status("ar2_s0.log");
  ASSERT_FALSE(s.empty()) << driver.log() << emu.log();
  EXPECT_EQ(json_number(s, "state"), 2) << "landed until asked: " << s;
  EXPECT_LT(json_number(s, "altitude_m"), 0.05) << s;

  ASSERT_EQ(flight_command(1), 0);  // TAKEOFF
  std::this_thread::sleep_for(3000ms);
  s = drone_status("ar2_s1.log");
  ASSERT_FALSE(s.empty());
  EXPECT_TRUE(json_number(s, "state") == 3 || json_number(s, "state") == 4) << "flying: " << s;
  EXPECT_GT(json_number(s, "altitude_m"), 0.7) << s;

  ASSERT_EQ(flight_command(2), 0);  // LAND, with cmd_vel still arriving
  std::this_thread::sleep_for(2500ms);
  s = drone_status("ar2_s2.log");
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(json_number(s, "state"), 2) << "landed on request: " << s << driver.log() << emu.log();
  EXPECT_LT(json_number(s, "altitude_m"), 0.05) << s;
  EXPECT_NEAR(json_number(s, "vx_m_s"), 0.0, 0.01) << "cmd_vel does not move a landed drone: " << s;
  EXPECT_TRUE(driver.running()) << "landing is not a shutdown";
  EXPECT_NE(driver.log().find("land requested by test"), std::string::npos) << driver.log();

  ASSERT_EQ(flight_command(1), 0);  // up again, then the motors cut
  std::this_thread::sleep_for(2000ms);
  ASSERT_EQ(flight_command(3), 0);  // EMERGENCY
  std::this_thread::sleep_for(800ms);
  s = drone_status("ar2_s3.log");
  ASSERT_FALSE(s.empty());
  EXPECT_NE(s.find("\"emergency\":true"), std::string::npos) << s << emu.log();
  ASSERT_EQ(flight_command(4), 0);  // RESET_EMERGENCY
  std::this_thread::sleep_for(800ms);
  s = drone_status("ar2_s4.log");
  ASSERT_FALSE(s.empty());
  EXPECT_NE(s.find("\"emergency\":false"), std::string::npos) << s << emu.log();
  EXPECT_EQ(json_number(s, "state"), 2) << "reset leaves it landed: " << s;
  forward.stop();
  EXPECT_EQ(driver.stop(), 0) << driver.log();
}

// ardrone_driver against ardrone_emulator on loopback: take-off, cmd_vel forward becomes a
// forward flight reported by navdata on /uav/drone_status, corrupt navdata is counted and
// dropped, and SIGTERM lands the drone.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <thread>

#include "child_process.hpp"
#include "json_line.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

namespace {
// One /uav/drone_status sample, read by bilateral_topic (JSON line); "" when none came.
std::string drone_status(const std::string& tag) {
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "1", "--timeout", "10"},
                    temp_path(tag));
  if (echo.wait(15) != 0) return "";
  return last_json_line(echo.log());
}
// The first status (polled) for which holds(status) is true, within timeout_s; "" if none.
std::string status_when(const std::function<bool(const std::string&)>& holds, double timeout_s,
                        const std::string& tag) {
  std::string s;
  const bool ok = bilateral::test::wait_until(
      [&] {
        s = drone_status(tag);
        return !s.empty() && holds(s);
      },
      timeout_s);
  return ok ? s : "";
}
bool flying(const std::string& s) { return json_number(s, "state") == 3 || json_number(s, "state") == 4; }
}  // namespace

// The flight phases are waited for on the drone's own status (a take-off takes about 3 s in the
// emulator), never on fixed sleeps.
TEST(ArdroneDriver, TakesOffFliesForwardOnCmdVelReportsNavdataAndLandsOnShutdown) {
  const int base = 30000 + (getpid() % 10000) * 2;
  const std::string at = std::to_string(base), nav = std::to_string(base + 1);
  ChildProcess emu(
      {ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav, "--garbage", "7", "--stale-every", "5"},
      temp_path("ar_emu.log"));
  // The driver asks for navdata again every second: it may start before the emulator listens.
  ChildProcess driver({ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", nav, "--takeoff"},
                      temp_path("ar_driver.log"));
  ASSERT_FALSE(
      status_when([](const std::string& s) { return flying(s) && json_number(s, "altitude_m") > 0.8; }, 20, "ar_up.log")
          .empty())
      << "take-off to about 1 m\n"
      << driver.log() << emu.log();
  ChildProcess forward({BILATERAL_TOPIC, "pub", "/uav/cmd_vel", "{linear: {x: 0.5}}", "--count", "100", "--rate", "50",
                        "--wait-match", "5"},
                       temp_path("ar_cmd.log"));
  const std::string s =
      status_when([](const std::string& x) { return json_number(x, "vx_m_s") > 0.2; }, 10, "ar_fwd.log");
  ASSERT_FALSE(s.empty()) << "forward flight on cmd_vel\n" << driver.log() << emu.log();
  EXPECT_TRUE(flying(s)) << "flying or hovering: " << s;
  EXPECT_NEAR(json_number(s, "altitude_m"), 1.0, 0.25) << s;
  EXPECT_GT(json_number(s, "vx_m_s"), 0.2) << "forward, in the body frame: " << s;
  EXPECT_LT(json_number(s, "pitch_deg"), -1.0) << "nose down (AR.Drone sign): " << s;
  EXPECT_GT(json_number(s, "navdata_errors"), 0) << "every 7th datagram is corrupt";
  EXPECT_NE(s.find("\"connected\":true"), std::string::npos);
  ASSERT_EQ(forward.wait(10), 0);
  EXPECT_EQ(driver.stop(), 0) << driver.log();
  EXPECT_NE(emu.log().find("taking off"), std::string::npos) << emu.log();
  EXPECT_TRUE(bilateral::test::wait_until([&] { return emu.log().find("landing") != std::string::npos; }, 5))
      << "SIGTERM lands the drone\n"
      << emu.log();
  EXPECT_NE(driver.log().find("dropped navdata (checksum mismatch)"), std::string::npos) << driver.log();
  EXPECT_NE(driver.log().find("dropped out-of-order navdata"), std::string::npos) << driver.log();
}

namespace {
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
  ChildProcess driver({ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", nav},
                      temp_path("ar2_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  // cmd_vel forward all along: it must move the drone only while it is meant to fly.
  ChildProcess forward({BILATERAL_TOPIC, "pub", "/uav/cmd_vel", "{linear: {x: 0.3}}", "--count", "600", "--rate", "50",
                        "--wait-match", "5"},
                       temp_path("ar2_cmd.log"));
  // Connected (navdata arriving) with cmd_vel flowing for a second: still landed.
  std::string s = status_when([](const std::string& x) { return x.find("\"connected\":true") != std::string::npos; },
                              20, "ar2_s0.log");
  ASSERT_FALSE(s.empty()) << driver.log() << emu.log();
  ChildProcess cmd_seen({BILATERAL_TOPIC, "echo", "/uav/cmd_vel", "--count", "50", "--timeout", "10"},
                        temp_path("ar2_cmdseen.log"));
  ASSERT_EQ(cmd_seen.wait(15), 0) << "a second of cmd_vel";
  s = drone_status("ar2_s0b.log");
  EXPECT_EQ(json_number(s, "state"), 2) << "landed until asked: " << s;
  EXPECT_LT(json_number(s, "altitude_m"), 0.05) << s;

  ASSERT_EQ(flight_command(1), 0);  // TAKEOFF
  s = status_when([](const std::string& x) { return flying(x) && json_number(x, "altitude_m") > 0.7; }, 20,
                  "ar2_s1.log");
  ASSERT_FALSE(s.empty()) << "flying after TAKEOFF\n" << emu.log();

  ASSERT_EQ(flight_command(2), 0);  // LAND, with cmd_vel still arriving
  s = status_when([](const std::string& x) { return json_number(x, "state") == 2; }, 20, "ar2_s2.log");
  ASSERT_FALSE(s.empty()) << "landed on request\n" << driver.log() << emu.log();
  EXPECT_LT(json_number(s, "altitude_m"), 0.05) << s;
  EXPECT_NEAR(json_number(s, "vx_m_s"), 0.0, 0.01) << "cmd_vel does not move a landed drone: " << s;
  EXPECT_TRUE(driver.running()) << "landing is not a shutdown";
  EXPECT_NE(driver.log().find("land requested by test"), std::string::npos) << driver.log();

  ASSERT_EQ(flight_command(1), 0);  // up again, then the motors cut
  ASSERT_FALSE(status_when(flying, 20, "ar2_s3a.log").empty()) << emu.log();
  ASSERT_EQ(flight_command(3), 0);  // EMERGENCY
  s = status_when([](const std::string& x) { return x.find("\"emergency\":true") != std::string::npos; }, 10,
                  "ar2_s3.log");
  ASSERT_FALSE(s.empty()) << "emergency\n" << emu.log();
  ASSERT_EQ(flight_command(4), 0);  // RESET_EMERGENCY
  s = status_when([](const std::string& x) { return x.find("\"emergency\":false") != std::string::npos; }, 10,
                  "ar2_s4.log");
  ASSERT_FALSE(s.empty()) << "emergency reset\n" << emu.log();
  EXPECT_EQ(json_number(s, "state"), 2) << "reset leaves it landed: " << s;
  forward.stop();
  EXPECT_EQ(driver.stop(), 0) << driver.log();
}

TEST(ArdroneDriver, NoResetEdgeOnAFlyingDroneAndNoTakeOffAfterAReconnection) {
  // Defects found against an independent emulator: RESET_EMERGENCY on a drone flying normally
  // cut its motors (the edge toggles the emergency), and after the drone came back (a battery
  // swap) the driver took off again by itself.
  using bilateral::test::wait_until;
  const int base = 30000 + (getpid() % 10000) * 2 + 5000;
  const std::string at = std::to_string(base), nav = std::to_string(base + 1);
  auto emulator = [&](const std::string& tag) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav},
        temp_path(tag));
  };
  auto emu = emulator("ar3_emu.log");
  ChildProcess driver({ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", nav},
                      temp_path("ar3_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  auto state_is = [&](std::initializer_list<int> wanted, const std::string& tag) {
    const std::string s = drone_status(tag);
    if (s.empty()) return false;
    const int st = static_cast<int>(json_number(s, "state"));
    for (int w : wanted) {
      if (st == w && s.find("\"emergency\":false") != std::string::npos) return true;
    }
    return false;
  };
  ASSERT_TRUE(wait_until([&] { return state_is({2}, "ar3_a.log"); }, 20)) << driver.log();
  ASSERT_EQ(flight_command(1), 0);  // TAKEOFF
  ASSERT_TRUE(wait_until([&] { return state_is({3, 4}, "ar3_b.log"); }, 20)) << emu->log();
  ASSERT_EQ(flight_command(4), 0);  // RESET_EMERGENCY while flying: refused
  // Still flying and not in emergency over the next 30 status samples (2 s at ~15 Hz).
  ChildProcess watch({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "30", "--timeout", "10"},
                     temp_path("ar3_watch.log"));
  ASSERT_EQ(watch.wait(15), 0);
  EXPECT_EQ(watch.log().find("\"emergency\":true"), std::string::npos) << watch.log();
  EXPECT_EQ(watch.log().find("\"state\":2,"), std::string::npos) << "it did not drop: " << watch.log();
  EXPECT_NE(driver.log().find("refused flight command 4"), std::string::npos) << driver.log();

  // The drone goes away (battery swap) and comes back landed: it stays landed. The driver first
  // hovers blind for 2 s, then lands (the failsafe, DEVICE_FAULT with REASON_FAILSAFE_ACTION);
  // a battery swap takes longer than that.
  ChildProcess lost({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "2", "--timeout", "15"},
                    temp_path("ar3_lost.log"));
  // A late echo still gets the loss: the driver announces its open fault to every new reader.
  EXPECT_EQ(emu->stop(), 0);
  ASSERT_EQ(lost.wait(20), 0) << "DEVICE_LOST within the 1 s navdata timeout, then the failsafe landing";
  const std::string first = lost.log().substr(0, lost.log().find('\n'));
  EXPECT_EQ(json_number(first, "code"), 5) << lost.log();
  EXPECT_EQ(json_number(last_json_line(lost.log()), "reason"), 11) << lost.log();
  emu = emulator("ar3_emu2.log");
  ASSERT_TRUE(wait_until([&] { return state_is({2}, "ar3_c.log"); }, 20)) << driver.log();
  ChildProcess after({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "45", "--timeout", "10"},
                     temp_path("ar3_after.log"));
  ASSERT_EQ(after.wait(15), 0);
  EXPECT_EQ(after.log().find("\"state\":6,"), std::string::npos) << "no take-off without a request: " << after.log();
  EXPECT_EQ(after.log().find("\"state\":4,"), std::string::npos) << after.log();
  EXPECT_EQ(driver.stop(), 0);
  EXPECT_EQ(emu->stop(), 0);
  EXPECT_EQ(emu->log().find("taking off"), std::string::npos) << emu->log();
  EXPECT_NE(emu->log().find("command ack clear"), std::string::npos) << "AT*CTRL answered the CONFIG: " << emu->log();
}

// The emergency stop over a lossy link: udp_relay between the driver and the drone drops the
// first datagram that carries the emergency bit (AT*REF=...,290717952). The driver holds the bit
// until navdata shows the emergency, so the next REF, 30 ms later, cuts the motors (the node test
// counts the cycles; here the whole chain over UDP shows it happen). Mutation checked: the bit
// for one cycle only (the previous driver) leaves the drone flying and this test failing.
TEST(ArdroneDriver, AnEmergencyWhoseFirstDatagramIsLostStillCutsTheMotors) {
  using bilateral::test::wait_until;
  const int base = 30000 + (getpid() % 10000) * 2 + 11000;
  const std::string at = std::to_string(base), nav = std::to_string(base + 1);
  const std::string relay_at = std::to_string(base + 2), relay_nav = std::to_string(base + 3);
  ChildProcess emu({ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav}, temp_path("ar5_emu.log"));
  const std::string at_stats = temp_path("ar5_relay_at.json");
  ChildProcess at_relay({UDP_RELAY, "--listen", relay_at, "--to", "127.0.0.1:" + at, "--impair", "up",
                         "--drop-first-matching", "290717952", "--stats", at_stats},
                        temp_path("ar5_relay_at.log"));
  ChildProcess nav_relay({UDP_RELAY, "--listen", relay_nav, "--to", "127.0.0.1:" + nav},
                         temp_path("ar5_relay_nav.log"));
  ChildProcess driver(
      {ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", relay_at, "--navdata-port", relay_nav, "--takeoff"},
      temp_path("ar5_driver.log"));
  auto status = [&](const std::string& tag) { return drone_status(tag); };
  ASSERT_TRUE(wait_until(
      [&] {
        const std::string s = status("ar5_a.log");
        return !s.empty() && (json_number(s, "state") == 3 || json_number(s, "state") == 4);
      },
      20))
      << driver.log() << emu.log();
  ASSERT_EQ(flight_command(3), 0);  // EMERGENCY
  ASSERT_TRUE(wait_until(
      [&] {
        const std::string s = status("ar5_b.log");
        return s.find("\"emergency\":true") != std::string::npos;
      },
      5))
      << "the emergency was lost with its first datagram: " << driver.log() << emu.log();
  EXPECT_EQ(driver.stop(), 0);
  EXPECT_EQ(at_relay.stop(), 0);
  nav_relay.stop();
  emu.stop();
  const std::string relay = last_json_line(at_relay.log());
  EXPECT_NE(relay.find("\"matched\":true"), std::string::npos) << "the first emergency datagram was dropped: " << relay;
  // The drone acts on the next REF with the bit: on the wire it follows the lost one within a
  // cycle or two (30 ms each), well inside 0.2 s.
  const double resent = json_number(relay, "resent_after_ms");
  EXPECT_GE(resent, 0) << relay;
  EXPECT_LT(resent, 200) << "the emergency bit again within 0.2 s of the lost datagram: " << relay;
  // And the drone's motors: cut within 0.2 s of the lost datagram, on the host's monotonic clock
  // (the relay's drop and the emulator's motor cut, each process's own record).
  const std::string drone = last_json_line(emu.log());
  const double cut = json_number(drone, "motors_cut_steady_s"), lost = json_number(relay, "dropped_at_steady_s");
  ASSERT_GT(cut, 0) << drone;
  EXPECT_GT(cut, lost) << drone << relay;
  EXPECT_LT(cut - lost, 0.2) << "the motors cut within 0.2 s of the lost emergency datagram: " << drone << relay;
}

// A 1.5 s navdata outage in flight (the relay on the navdata port silent both ways, AT commands
// still arriving): the driver hovers blind and the flight goes on when navdata is back; it does
// not land (the policy: ArdroneFlight, about 2 s of blind hover before a failsafe landing).
// Mutation checked: landing on the loss (the previous policy) shows state 8 or 2 here.
TEST(ArdroneDriver, ANavdataOutageOfOneAndAHalfSecondsInFlightIsHoveredThroughNotLanded) {
  using bilateral::test::wait_until;
  const int base = 30000 + (getpid() % 10000) * 2 + 13000;
  const std::string at = std::to_string(base), nav = std::to_string(base + 1), relay_nav = std::to_string(base + 3);
  ChildProcess emu({ARDRONE_EMULATOR, "--no-room", "--at-port", at, "--navdata-port", nav}, temp_path("ar6_emu.log"));
  ChildProcess nav_relay(
      {UDP_RELAY, "--listen", relay_nav, "--to", "127.0.0.1:" + nav, "--silence-at", "7", "--silence-ms", "1500"},
      temp_path("ar6_relay_nav.log"));
  ChildProcess driver(
      {ARDRONE_DRIVER, "--host", "127.0.0.1", "--at-port", at, "--navdata-port", relay_nav, "--takeoff"},
      temp_path("ar6_driver.log"));
  auto flying = [&](const std::string& tag) {
    const std::string s = drone_status(tag);
    return !s.empty() && (json_number(s, "state") == 3 || json_number(s, "state") == 4);
  };
  ASSERT_TRUE(wait_until([&] { return flying("ar6_a.log"); }, 6)) << driver.log() << emu.log();
  // Every status from here over the outage and 1.5 s after it (the relay's clock started with
  // the first trigger, about when the driver started).
  ChildProcess watch({BILATERAL_TOPIC, "echo", "/uav/drone_status", "--json", "--count", "1000", "--timeout", "6"},
                     temp_path("ar6_watch.log"));
  watch.wait(12);
  const std::string log = watch.log();
  EXPECT_EQ(log.find("\"state\":8,"), std::string::npos) << "landing after the outage: " << log;
  EXPECT_EQ(log.find("\"state\":2,"), std::string::npos) << "landed after the outage: " << log;
  EXPECT_TRUE(flying("ar6_b.log")) << "still flying after the outage";
  EXPECT_EQ(driver.stop(), 0);
  EXPECT_EQ(nav_relay.stop(), 0);
  const std::string relay = last_json_line(nav_relay.log());
  EXPECT_GT(json_number(relay, "silenced"), 10) << "the outage happened: " << relay;
  emu.stop();
}

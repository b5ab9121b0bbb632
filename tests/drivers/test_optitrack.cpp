// optitrack_driver against the NatNet server emulator (bilateral_device_emulation, written from
// the NatNet SDK's packet description, not from the driver's codec) on loopback: the rigid body
// as /uav/state with its full orientation and a velocity from the frames' timestamps, in NatNet
// 2.6, 3.0, 4.0 and 4.1 streams, Y-up with --up-axis y, frames sent to the command socket,
// frames in bursts, a unicast subscription kept alive; and every device fault on /uav/warning
// with its reason: no server, a server that never streams, an absent body, a Y-up stream taken
// as Z-up, an unsupported version. Counts from the exit statistics, not from log text.
#include <gtest/gtest.h>

#include <chrono>

#include <cmath>
#include <memory>
#include <vector>

#include "bilateral_protocols/udp.hpp"
#include "child_process.hpp"
#include "driver_run.hpp"
#include "json_line.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::json_section;
using bilateral::test::last_json_line;
using bilateral::test::read_file;
using bilateral::test::temp_path;
using bilateral::test::wait_until;

namespace {
struct StateRun {
  std::string state, stats;
};
// Emulator: a 1 m circle in 2 pi s around (2.5, 3.0), 1 m high, heading along the circle.
StateRun run_state(const std::string& tag, int slot, std::vector<std::string> emu_args,
                   std::vector<std::string> driver_args = {}, double settle_s = 2.5) {
  const int base = bilateral::test::test_port(45000, slot * 2);
  const std::string cmd = std::to_string(base), data = std::to_string(base + 1);
  const std::string stats = temp_path("ot_stats_" + tag + ".json");
  std::vector<std::string> d = {OPTITRACK_DRIVER, "--command-port", cmd,       "--data-port", data,
                                "--bind",         "127.0.0.1",      "--stats", stats};
  d.insert(d.end(), driver_args.begin(), driver_args.end());
  ChildProcess driver(d, temp_path("ot_driver_" + tag + ".log"));
  std::vector<std::string> e = {OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data, "--radius", "1.0",
                                "--period",         "6.2832"};
  e.insert(e.end(), emu_args.begin(), emu_args.end());
  ChildProcess emu(e, temp_path("ot_emu_" + tag + ".log"));
  // The velocity filter settles over ~10 frames; take a state well after the first one.
  ChildProcess first({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "1", "--timeout", "10"},
                     temp_path("ot_first_" + tag + ".log"));
  EXPECT_EQ(first.wait(15), 0) << tag << "\n" << first.log() << driver.log() << emu.log();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(settle_s);
  wait_until([&] { return std::chrono::steady_clock::now() >= until || !driver.running(); }, settle_s + 1);
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "1", "--timeout", "10"},
                    temp_path("ot_echo_" + tag + ".log"));
  EXPECT_EQ(echo.wait(15), 0) << tag << "\n" << echo.log() << driver.log();
  StateRun r{last_json_line(echo.log()), ""};
  EXPECT_TRUE(driver.running()) << tag;
  EXPECT_EQ(driver.stop(), 0) << tag;
  emu.stop();
  r.stats = read_file(stats);
  return r;
}

// On the circle, 1 m up, |v| = 1 m/s (in the body frame, whose x is the heading: vx = 1, vy = 0),
// heading = the circle's tangent, level (qx = qy = 0).
void expect_on_circle(const StateRun& r, const std::string& tag) {
  ASSERT_FALSE(r.state.empty()) << tag;
  const std::string pos = r.state.substr(r.state.find("\"position\":"));
  const double x = json_number(pos, "x") - 2.5, y = json_number(pos, "y") - 3.0;
  EXPECT_NEAR(std::hypot(x, y), 1.0, 1e-3) << tag << ": " << r.state;
  EXPECT_NEAR(json_number(pos, "z"), 1.0, 1e-5) << tag;
  const std::string q = r.state.substr(r.state.find("\"orientation\":"));
  const double yaw = 2 * std::atan2(json_number(q, "z"), json_number(q, "w"));
  const double tangent = std::atan2(y, x) + M_PI / 2;
  EXPECT_NEAR(std::remainder(yaw - tangent, 2 * M_PI), 0, 0.02) << tag << ": heading along the circle " << r.state;
  EXPECT_NEAR(json_number(q, "x"), 0, 1e-5) << tag;
  EXPECT_NEAR(json_number(q, "y"), 0, 1e-5) << tag;
  const std::string lin = r.state.substr(r.state.find("\"linear\":"));
  EXPECT_NEAR(json_number(lin, "x"), 1.0, 0.1) << tag << ": " << r.state;
  EXPECT_NEAR(json_number(lin, "y"), 0.0, 0.1) << tag << ": " << r.state;
}

std::string wait_for_reason(ChildProcess& warnings, int reason, double timeout_s) {
  const std::string key = "\"reason\":" + std::to_string(reason);
  if (!wait_until([&] { return warnings.log().find(key) != std::string::npos; }, timeout_s)) return "";
  const std::string log = warnings.log();
  const auto at = log.find(key);
  return log.substr(log.rfind('{', at), log.find('\n', at) - log.rfind('{', at));
}
}  // namespace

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
}

TEST(OptitrackDriver, RigidBodyBecomesUavStateWithOrientationAndVelocityFaultyFramesCounted) {
  const StateRun r = run_state("basic", 0, {"--untracked-every", "50", "--drop-every", "40", "--stale-every", "7"});
  expect_on_circle(r, "NatNet 3.0");
  const std::string dev = json_section(r.stats, "device");
  EXPECT_GT(json_number(dev, "gaps"), 0) << "dropped frame numbers are counted: " << r.stats;
  EXPECT_GT(json_number(dev, "untracked"), 0) << r.stats;
  EXPECT_GT(json_number(dev, "out_of_order"), 0) << "every 7th frame is re-sent late: " << r.stats;
  EXPECT_NE(r.stats.find("\"natnet\":\"3.0\""), std::string::npos) << r.stats;
}

TEST(OptitrackDriver, EveryStreamVersionAndModeGivesTheSamePoseAndVelocity) {
  expect_on_circle(run_state("v41", 1, {"--natnet-major", "4", "--natnet-minor", "1"}), "NatNet 4.1");
  expect_on_circle(run_state("v26", 2, {"--natnet-major", "2", "--natnet-minor", "6"}), "NatNet 2.6");
  const StateRun cmd =
      run_state("cmdsock", 3, {"--natnet-major", "4", "--natnet-minor", "0", "--stream-to", "command"});
  expect_on_circle(cmd, "NatNet 4.0, frames to the command socket");
  EXPECT_GT(json_number(json_section(cmd.stats, "device"), "on_command_socket"), 100) << cmd.stats;
  expect_on_circle(run_state("yup", 4, {"--up-axis", "y"}, {"--up-axis", "y"}), "Y-up stream, --up-axis y");
  // Frames in pairs back to back: arrival times say 0 s apart, the frame timestamps 1/120 s.
  expect_on_circle(run_state("burst", 5, {"--burst", "2"}), "bursts of two frames");
}

TEST(OptitrackDriver, KeepAlivesHoldAUnicastSubscriptionThatWouldExpire) {
  const StateRun r = run_state("keepalive", 6, {"--expire", "1.5"}, {}, 4.0);
  expect_on_circle(r, "server expiring silent clients after 1.5 s");
  EXPECT_EQ(json_number(json_section(r.stats, "device_faults"), "no_data"), 0) << r.stats;
}

TEST(OptitrackDriver, DeviceFaultsReachUavWarningWithTheirReason) {
  struct Case {
    std::string tag;
    std::vector<std::string> emu;  // empty: no server at all
    std::vector<std::string> driver;
    int reason;
    std::string text;
  };
  const std::vector<Case> cases = {
      {"noserver", {}, {}, 1, "no NatNet server answers"},
      {"nostream", {"--no-stream"}, {}, 2, "answers but streams no frames"},
      {"absent", {"--rigid-body", "7"}, {}, 3, "bodies present: 7"},
      {"wrongup", {"--up-axis", "y"}, {}, 4, "--up-axis y"},
      {"v5", {"--natnet-major", "5", "--natnet-minor", "0"}, {}, 7, "NatNet 5.0 is not supported"},
  };
  int slot = 10;
  for (const auto& c : cases) {
    const int base = bilateral::test::test_port(45000, 2 * slot++);
    const std::string cmd = std::to_string(base), data = std::to_string(base + 1);
    const std::string stats = temp_path("ot_fault_" + c.tag + ".json");
    ChildProcess warnings({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "20", "--timeout", "20"},
                          temp_path("ot_fault_warn_" + c.tag + ".log"));
    ChildProcess driver(
        {OPTITRACK_DRIVER, "--command-port", cmd, "--data-port", data, "--bind", "127.0.0.1", "--stats", stats},
        temp_path("ot_fault_driver_" + c.tag + ".log"));
    std::unique_ptr<ChildProcess> emu;
    if (!c.emu.empty()) {
      std::vector<std::string> e = {OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data};
      e.insert(e.end(), c.emu.begin(), c.emu.end());
      emu = std::make_unique<ChildProcess>(e, temp_path("ot_fault_emu_" + c.tag + ".log"));
    }
    const std::string w = wait_for_reason(warnings, c.reason, 15);
    EXPECT_FALSE(w.empty()) << c.tag << ": no warning with reason " << c.reason << "\n"
                            << warnings.log() << driver.log();
    EXPECT_NE(w.find(c.text), std::string::npos) << c.tag << ": " << w;
    EXPECT_TRUE(driver.running()) << c.tag;
    EXPECT_EQ(driver.stop(), 0) << c.tag;
    if (emu) emu->stop();
    const std::string faults = json_section(read_file(stats), "device_faults");
    const char* names[] = {"",
                           "no_answer",
                           "no_data",
                           "item_absent",
                           "wrong_up_axis",
                           "malformed_data",
                           "device_emergency",
                           "unsupported_version"};
    EXPECT_GT(json_number(faults, names[c.reason]), 0) << c.tag << ": " << faults;
  }
}

// After a reconnect another server may answer (Motive upgraded, another PC): its frames must
// be parsed with its version, learned from its server info, never with the old one's. The new
// server streams unasked (as a multicast server does), so its 4.1 frames reach the driver
// before its server info: a driver that kept the old 3.0 parses them as 3.0.
TEST(OptitrackDriver, AfterAReconnectTheNewServersVersionIsLearnedBeforeItsFramesAreParsed) {
  const int base = bilateral::test::test_port(45000, 40);
  const std::string cmd = std::to_string(base), data = std::to_string(base + 1);
  const std::string stats = temp_path("ot_reconnect.json");
  ChildProcess driver(
      {OPTITRACK_DRIVER, "--command-port", cmd, "--data-port", data, "--bind", "127.0.0.1", "--stats", stats},
      temp_path("ot_reconnect_driver.log"));
  {
    ChildProcess old_server({OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data, "--natnet-major", "3"},
                            temp_path("ot_reconnect_old.log"));
    ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "5", "--timeout", "10"},
                      temp_path("ot_reconnect_echo1.log"));
    ASSERT_EQ(echo.wait(15), 0) << echo.log() << driver.log();
    old_server.stop();
  }
  ChildProcess warnings({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "5", "--timeout", "10"},
                        temp_path("ot_reconnect_warn.log"));
  EXPECT_FALSE(wait_for_reason(warnings, 2, 10).empty()) << "the stream went silent: " << warnings.log();
  ChildProcess new_server({OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data, "--natnet-major", "4",
                           "--natnet-minor", "1", "--stream-unasked"},
                          temp_path("ot_reconnect_new.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "5", "--timeout", "10"},
                    temp_path("ot_reconnect_echo2.log"));
  ASSERT_EQ(echo.wait(15), 0) << echo.log() << driver.log();
  EXPECT_EQ(driver.stop(), 0);
  new_server.stop();
  const std::string s = read_file(stats);
  EXPECT_NE(s.find("\"natnet\":\"4.1\""), std::string::npos) << s;
  EXPECT_EQ(json_number(json_section(s, "device_faults"), "malformed_data"), 0)
      << "no 4.1 frame was parsed as 3.0: " << s;
  // The new server's frames until the driver's next CONNECT (once a second) are dropped, not
  // parsed: about 120 at 120 Hz (measured 120-122; without the fix 1, the old server's first).
  EXPECT_GE(json_number(json_section(s, "device"), "before_version"), 10)
      << "the frames before the new server's info were dropped, not parsed as 3.0: " << s;
}

// Two mocap outages within 5 s, each announced on /uav/warning: lost, back, lost again (a
// consumer must never see lost -> back -> back). Before DeviceFaultLog's episodes, the 5 s rate
// limit of the first report swallowed the second outage while its "cleared" went out. Mutation
// checked: DeviceFaultLog rate-limiting across episodes (the old behaviour) fails this.
TEST(OptitrackDriver, ASecondMocapOutageWithinFiveSecondsIsAnnouncedAgain) {
  using bilateral::test::wait_until;
  using Clock = std::chrono::steady_clock;
  const int base = bilateral::test::test_port(45000, 44);
  const std::string cmd = std::to_string(base), data = std::to_string(base + 1);
  ChildProcess warnings({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "40", "--timeout", "40"},
                        temp_path("ot_twice_warn.log"));
  ChildProcess driver({OPTITRACK_DRIVER, "--command-port", cmd, "--data-port", data, "--bind", "127.0.0.1"},
                      temp_path("ot_twice_driver.log"));
  // The no_data (reason 2) reports on the warning stream, in order: true for a loss, false for its end.
  auto episodes = [&] {
    std::vector<bool> out;
    const std::string log = warnings.log();
    for (std::size_t at = log.find("\"reason\":2"); at != std::string::npos; at = log.find("\"reason\":2", at + 1)) {
      const std::size_t from = log.rfind("{\"header\"", at);  // the start of this warning's line
      out.push_back(log.substr(from, log.find('\n', at) - from).find("\"active\":true") != std::string::npos);
    }
    return out;
  };
  auto streams = [&](const std::string& tag) {
    ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/state", "--json", "--count", "5", "--timeout", "10"},
                      temp_path("ot_twice_echo_" + tag + ".log"));
    return echo.wait(15) == 0;
  };
  Clock::time_point lost_at[2];
  for (int k = 0; k < 2; ++k) {
    {
      ChildProcess emu({OPTITRACK_EMULATOR, "--command-port", cmd, "--data-port", data},
                       temp_path("ot_twice_emu" + std::to_string(k) + ".log"));
      ASSERT_TRUE(streams(std::to_string(k))) << driver.log();
      if (k == 1) {
        ASSERT_TRUE(wait_until(
            [&] {
              return episodes() == std::vector<bool>{true, false};
            },
            5))
            << "the first outage's end announced: " << warnings.log();
      }
      emu.stop();  // the outage
    }
    const std::vector<bool> expected = k == 0 ? std::vector<bool>{true} : std::vector<bool>{true, false, true};
    ASSERT_TRUE(wait_until([&] { return episodes() == expected; }, 10))
        << "outage " << k + 1 << " announced: " << warnings.log();
    lost_at[k] = Clock::now();
  }
  EXPECT_LT(std::chrono::duration<double>(lost_at[1] - lost_at[0]).count(), 5.0)
      << "the second outage fell inside the first report's 5 s: the case the rate limit swallowed";
  EXPECT_EQ(driver.stop(), 0);
}

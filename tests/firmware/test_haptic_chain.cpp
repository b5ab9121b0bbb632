// The whole chain: a blocked UAV's help request on /uav/warning -> feedback_generator ->
// /operator/haptic -> haptic_driver -> serial frames -> the firmware in simavr -> the wave on
// the motor pins, once every 3 s while the request holds; and the driver's reconnection when
// the armband's port disappears and returns.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "child_process.hpp"
#include "json_line.hpp"
#include "text_file.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::temp_path;
using bilateral::test::wait_until;
using namespace std::chrono_literals;

namespace {
bool wait_for_log(ChildProcess& p, const std::string& text, std::chrono::milliseconds timeout) {
  return wait_until([&] { return p.log().find(text) != std::string::npos; }, timeout);
}
// The simulator's pty exists once it is ready for the driver.
bool pty_ready(const std::string& pty) {
  return wait_until([&] { return std::filesystem::exists(pty); }, 5.0);
}
std::vector<std::pair<long, long>> motor_on(const std::string& trace, int motor) {
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<long, long>> out;
  long start = -1;
  while (std::getline(in, line)) {
    long ms;
    int d[4];
    if (std::sscanf(line.c_str(), "%ld,%d,%d,%d,%d", &ms, &d[0], &d[1], &d[2], &d[3]) != 5) continue;
    if (d[motor] > 0 && start < 0) start = ms;
    if (d[motor] == 0 && start >= 0) {
      out.push_back({start, ms});
      start = -1;
    }
  }
  return out;
}
}  // namespace

TEST(HapticChain, HelpRequestBecomesAWaveEveryThreeSecondsOnTheArmband) {
  const std::string pty = temp_path("chain_pty"), trace = temp_path("chain.csv");
  ChildProcess sim({HAPTIC_SIM, "--elf", FIRMWARE_ELF, "--pty", pty, "--trace", trace, "--duration", "14"},
                   temp_path("chain_sim.log"));
  ASSERT_TRUE(pty_ready(pty)) << sim.log();
  ChildProcess driver({HAPTIC_DRIVER, "--port", pty}, temp_path("chain_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  ChildProcess feedback({FEEDBACK_GENERATOR, "--config", FEEDBACK_CONFIG}, temp_path("chain_feedback.log"));
  ASSERT_TRUE(wait_for_log(driver, "armband connected", 5000ms)) << driver.log() << sim.log();
  // feedback_generator's cue writer and the driver's reader have matched: the driver is in the
  // generator's ROS graph view as ours (bilateral_topic sees both nodes).
  ASSERT_TRUE(wait_until(
      [&] {
        ChildProcess nodes({BILATERAL_TOPIC, "nodes", "--json", "--timeout", "1"}, temp_path("chain_nodes.log"));
        nodes.wait(10);
        return nodes.log().find("/haptic_driver") != std::string::npos &&
               nodes.log().find("/feedback_generator") != std::string::npos;
      },
      20))
      << "both nodes discovered";
  ChildProcess help(
      {BILATERAL_TOPIC, "pub", "/uav/warning",
       "{code: 1, severity: 1, active: true, source: setpoint_selector, text: blocked}", "--wait-match", "5"},
      temp_path("chain_help.log"));
  ASSERT_EQ(help.wait(15), 0) << help.log();
  // Cues at about 0 s and 3 s: both on the first motor.
  ASSERT_TRUE(wait_until([&] { return motor_on(trace, 0).size() >= 2; }, 8.0)) << driver.log();
  ChildProcess solved(
      {BILATERAL_TOPIC, "pub", "/uav/warning",
       "{code: 1, severity: 0, active: false, source: setpoint_selector, text: moving}", "--wait-match", "5"},
      temp_path("chain_solved.log"));
  ASSERT_EQ(solved.wait(15), 0);
  // No third cue after the solution: none within a period and a half (the next would come 3 s
  // after the second).
  EXPECT_FALSE(wait_until([&] { return motor_on(trace, 0).size() > 2; }, 3.5)) << "a cue after the solution";
  EXPECT_EQ(driver.stop(), 0) << driver.log();
  feedback.stop();
  sim.stop();
  const auto m0 = motor_on(trace, 0), m3 = motor_on(trace, 3);
  ASSERT_EQ(m0.size(), 2u) << driver.log();
  ASSERT_EQ(m3.size(), 2u);
  // Cues are 3 s apart in real time; the simulator keeps real-time pace, a loaded host may
  // let it fall a little behind.
  EXPECT_NEAR(m0[1].first - m0[0].first, 3000, 250) << "one cue every 3 s while it holds";
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(m3[k].first - m0[k].first, 666, 5) << "the wave reaches the last motor after 666 ms";
  }
  EXPECT_NE(driver.log().find("cue 1: pattern 2"), std::string::npos) << driver.log();
}

TEST(HapticChain, DriverReportsTheLostArmbandAndReconnects) {
  const std::string pty = temp_path("reconnect_pty");
  auto sim = std::make_unique<ChildProcess>(std::vector<std::string>{HAPTIC_SIM, "--elf", FIRMWARE_ELF, "--pty", pty},
                                            temp_path("rc_sim1.log"));
  ASSERT_TRUE(pty_ready(pty));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "2", "--timeout", "30"},
                    temp_path("rc_echo.log"));
  ChildProcess driver({HAPTIC_DRIVER, "--port", pty}, temp_path("rc_driver.log"), {"BILATERAL_LOG_LEVEL=info"});
  ASSERT_TRUE(wait_for_log(driver, "armband connected", 5000ms)) << driver.log();
  // The echo may match the driver's warning writer after the loss: the driver announces its
  // open fault to every reader that joins.
  sim->stop();  // the port disappears (USB unplugged)
  ASSERT_TRUE(wait_for_log(driver, "lost", 5000ms)) << driver.log();
  sim = std::make_unique<ChildProcess>(std::vector<std::string>{HAPTIC_SIM, "--elf", FIRMWARE_ELF, "--pty", pty},
                                       temp_path("rc_sim2.log"));
  const auto log = driver.log();
  const auto first = log.find("armband connected");
  EXPECT_TRUE(wait_until([&] { return driver.log().find("armband connected", first + 1) != std::string::npos; }, 10))
      << "reconnected\n"
      << driver.log();
  ASSERT_EQ(echo.wait(20), 0) << echo.log();
  EXPECT_NE(echo.log().find("\"code\":5,\"severity\":2,\"active\":true"), std::string::npos) << echo.log();
  EXPECT_NE(echo.log().find("\"code\":5,\"severity\":0,\"active\":false"), std::string::npos) << echo.log();
  EXPECT_NE(echo.log().find("\"reason\":2"), std::string::npos) << "no_data (the port closed), with its reason code\n"
                                                                << echo.log();
  driver.stop();
  sim->stop();
}

// An armband missing at start (no such port) is reported with its reason (no_answer, 1) before
// any reader exists, and a reader that joins later still gets it within 2 s (the driver
// announces its open faults to every reader that matches).
TEST(HapticChain, AMissingArmbandAtStartReachesAReaderThatJoinsLaterWithItsReason) {
  ChildProcess driver({HAPTIC_DRIVER, "--port", temp_path("no_such_armband")}, temp_path("late_driver.log"));
  ChildProcess early({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "1", "--timeout", "15"},
                     temp_path("late_early.log"));
  ASSERT_EQ(early.wait(20), 0) << "the missing armband is reported: " << driver.log();
  EXPECT_EQ(json_number(last_json_line(early.log()), "reason"), 1) << early.log();
  ChildProcess late({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "1", "--timeout", "2"},
                    temp_path("late_late.log"));
  ASSERT_EQ(late.wait(10), 0) << "a reader joining after the fault gets it within 2 s: " << late.log();
  const std::string w = last_json_line(late.log());
  EXPECT_EQ(json_number(w, "code"), 5) << w;
  EXPECT_EQ(json_number(w, "reason"), 1) << w;
  EXPECT_NE(w.find("\"active\":true"), std::string::npos) << w;
  EXPECT_EQ(driver.stop(), 0);
}

// A fleet's operator station with its one armband (supervision_router between the devices'
// topics and two UAVs' namespaces): a double tap gives the operator's gestures to UAV 2 and UAV
// 1 hears none of them; UAV 2's help request, while UAV 2 is not yet the one supervised or after,
// reaches the armband as UAV 2's: two taps on every motor, the pause, then the wave.
TEST(HapticChain, AFleetsHelpRequestTapsItsUavsNumberAndGesturesReachTheSupervisedUavOnly) {
  const std::string pty = temp_path("fleet_pty"), trace = temp_path("fleet.csv");
  ChildProcess sim({HAPTIC_SIM, "--elf", FIRMWARE_ELF, "--pty", pty, "--trace", trace, "--duration", "40"},
                   temp_path("fleet_sim.log"));
  ASSERT_TRUE(pty_ready(pty)) << sim.log();
  const std::string driver_stats = temp_path("fleet_driver.json"), router_stats = temp_path("fleet_router.json");
  ChildProcess driver({HAPTIC_DRIVER, "--port", pty, "--stats", driver_stats}, temp_path("fleet_driver.log"),
                      {"BILATERAL_LOG_LEVEL=info"});
  ChildProcess router({SUPERVISION_ROUTER, "--fleet", "/uav1,/uav2", "--stats", router_stats},
                      temp_path("fleet_router.log"));
  ChildProcess fb1({FEEDBACK_GENERATOR, "--config", FEEDBACK_CONFIG, "--ns", "/uav1"}, temp_path("fleet_fb1.log"));
  ChildProcess fb2({FEEDBACK_GENERATOR, "--config", FEEDBACK_CONFIG, "--ns", "/uav2"}, temp_path("fleet_fb2.log"));
  ChildProcess echo1({BILATERAL_TOPIC, "echo", "/operator/gesture", "--ns", "/uav1", "--json", "--timeout", "60"},
                     temp_path("fleet_echo1.log"));
  ChildProcess echo2({BILATERAL_TOPIC, "echo", "/operator/gesture", "--ns", "/uav2", "--json", "--timeout", "60"},
                     temp_path("fleet_echo2.log"));
  ASSERT_TRUE(wait_for_log(driver, "armband connected", 5000ms)) << driver.log() << sim.log();

  // The double tap: UAV 2 supervised, announced on /operator/supervised (latched).
  ChildProcess tap({BILATERAL_TOPIC, "pub", "/operator/gesture", "{gesture: 5, source: myo}", "--wait-match", "10"},
                   temp_path("fleet_tap.log"));
  ASSERT_EQ(tap.wait(20), 0) << tap.log();
  ChildProcess supervised(
      {BILATERAL_TOPIC, "echo", "/operator/supervised", "--json", "--count", "1", "--timeout", "10"},
      temp_path("fleet_supervised.log"));
  ASSERT_EQ(supervised.wait(15), 0) << supervised.log();
  const std::string s = last_json_line(supervised.log());
  EXPECT_EQ(json_number(s, "index"), 2) << s;
  EXPECT_EQ(json_number(s, "reason"), 1) << "by the gesture: " << s;
  EXPECT_NE(s.find("\"uav\":\"/uav2\""), std::string::npos) << s;

  // Fist and rest until UAV 2's echo has one (its reader matched the router's writer), at most 10 times.
  int sent = 0;
  for (; sent < 10 && last_json_line(echo2.log()).empty(); ++sent) {
    for (const char* g : {"{gesture: 1, source: myo}", "{gesture: 0, source: myo}"}) {
      ChildProcess pub({BILATERAL_TOPIC, "pub", "/operator/gesture", g, "--wait-match", "5"},
                       temp_path("fleet_fist.log"));
      ASSERT_EQ(pub.wait(15), 0) << pub.log();
    }
    wait_until([&] { return !last_json_line(echo2.log()).empty(); }, 1.0);
  }
  ASSERT_FALSE(last_json_line(echo2.log()).empty()) << "UAV 2 got the operator's gestures: " << router.log();
  EXPECT_NE(echo2.log().find("\"gesture\":1"), std::string::npos) << echo2.log();

  // UAV 2's help request: its cues every 3 s, each with UAV 2's number first.
  ChildProcess help({BILATERAL_TOPIC, "pub", "/uav/warning",
                     "{code: 1, severity: 1, active: true, source: setpoint_selector, text: blocked}", "--ns", "/uav2",
                     "--wait-match", "10"},
                    temp_path("fleet_help.log"));
  ASSERT_EQ(help.wait(20), 0) << help.log();
  ASSERT_TRUE(wait_until([&] { return motor_on(trace, 0).size() >= 3 && motor_on(trace, 3).size() >= 3; }, 10.0))
      << driver.log();
  ChildProcess solved({BILATERAL_TOPIC, "pub", "/uav/warning",
                       "{code: 1, severity: 0, active: false, source: setpoint_selector, text: moving}", "--ns",
                       "/uav2", "--wait-match", "5"},
                      temp_path("fleet_solved.log"));
  ASSERT_EQ(solved.wait(15), 0);
  EXPECT_EQ(router.stop(), 0) << router.log();
  const std::string stats = bilateral::test::read_file(router_stats);
  EXPECT_EQ(json_number(stats, "switches"), 1) << stats;
  EXPECT_EQ(json_number(stats, "supervised"), 2) << stats;
  EXPECT_GE(json_number(stats, "cues_forwarded"), 1) << stats;
  EXPECT_EQ(driver.stop(), 0) << driver.log();
  const std::string armband = bilateral::test::read_file(driver_stats);
  EXPECT_GE(json_number(armband, "cues_sent"), 1) << armband;
  EXPECT_EQ(json_number(armband, "cues_unidentified"), 0) << armband;
  echo1.stop();
  echo2.stop();
  fb1.stop();
  fb2.stop();
  sim.stop();
  EXPECT_TRUE(last_json_line(echo1.log()).empty()) << "UAV 1 heard the gestures made for UAV 2: " << echo1.log();

  // On the pins: two 80 ms taps 200 ms apart on every motor, the wave 700 ms after the first tap
  // (two taps, then the 300 ms pause), on the last motor 666 ms after that.
  const auto m0 = motor_on(trace, 0), m3 = motor_on(trace, 3);
  ASSERT_GE(m0.size(), 3u);
  ASSERT_GE(m3.size(), 3u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(m0[k].second - m0[k].first, 80, 6) << "tap " << k;
    EXPECT_NEAR(m3[k].first, m0[k].first, 3) << "every motor taps together";
  }
  EXPECT_NEAR(m0[1].first - m0[0].first, 200, 5);
  EXPECT_NEAR(m0[2].first - m0[0].first, 700, 12) << "two taps, not one or three, before the wave";
  EXPECT_GT(m0[2].second - m0[2].first, 250) << "the wave's half sine, not a tap";
  EXPECT_NEAR(m3[2].first - m0[2].first, 666, 12) << "the wave travels around the arm";
}

// xsens_driver against the MVN streamer emulator (bilateral_device_emulation, written from the
// MVN streaming protocol specification, not from the driver's codec) on loopback: the right hand
// in the map frame with its orientation, in every pose type (01 Euler Y-up, 02 quaternion, 03
// point positions), from samples split over datagrams, from datagrams larger than 2048 bytes,
// from the configured one of two characters, with meta-data and time-code datagrams skipped;
// malformed and late datagrams dropped and counted (exit statistics, /uav/warning reason).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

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

namespace {
struct HandRun {
  std::string point, pose, stats;
};
// The driver (map offset (1, 2)) and the emulator with extra arguments; the hand at MVN (0.5,
// 0.25, 1.2), heading 30 deg. Returns the last hand point and pose and the driver's statistics.
HandRun run_hand(const std::string& tag, int slot, std::vector<std::string> emu_args,
                 std::vector<std::string> driver_args = {}, bool with_orientation = true) {
  const std::string port = std::to_string(bilateral::test::test_port(42000, slot));
  const std::string stats = temp_path("xs_stats_" + tag + ".json");
  std::vector<std::string> d = {XSENS_DRIVER, "--bind",     "127.0.0.1", "--port",  port, "--offset-x",
                                "1.0",        "--offset-y", "2.0",       "--stats", stats};
  d.insert(d.end(), driver_args.begin(), driver_args.end());
  ChildProcess driver(d, temp_path("xs_driver_" + tag + ".log"));
  std::vector<std::string> e = {XSENS_EMULATOR, "--port", port,  "--from-x", "0.5", "--from-y",
                                "0.25",         "--to-x", "0.5", "--to-y",   "0.25"};
  e.insert(e.end(), emu_args.begin(), emu_args.end());
  std::vector<std::string> pose_args = {BILATERAL_TOPIC,
                                        "echo",
                                        "/operator/right_hand_pose",
                                        "--json",
                                        "--count",
                                        with_orientation ? "3" : "1",
                                        "--timeout",
                                        with_orientation ? "15" : "1"};
  ChildProcess pose_echo(pose_args, temp_path("xs_pose_" + tag + ".log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/right_hand", "--json", "--count", "3", "--timeout", "15"},
                    temp_path("xs_echo_" + tag + ".log"));
  ChildProcess emu(e, temp_path("xs_emu_" + tag + ".log"));
  HandRun r;
  EXPECT_EQ(echo.wait(20), 0) << tag << "\n" << echo.log() << driver.log();
  // Point positions (type 03) carry no orientation: no pose then.
  EXPECT_EQ(pose_echo.wait(20) == 0, with_orientation) << tag << "\n" << pose_echo.log() << driver.log();
  r.point = last_json_line(echo.log());
  r.pose = last_json_line(pose_echo.log());
  EXPECT_TRUE(driver.running()) << tag;
  emu.stop();
  EXPECT_EQ(driver.stop(), 0) << tag;
  r.stats = read_file(stats);
  return r;
}

void expect_hand(const HandRun& r, const std::string& tag) {
  ASSERT_FALSE(r.point.empty()) << tag;
  const std::string p = r.point.substr(r.point.find("\"point\":"));
  EXPECT_NEAR(json_number(p, "x"), 1.5, 1e-5) << tag << ": " << r.point;
  EXPECT_NEAR(json_number(p, "y"), 2.25, 1e-5) << tag << ": " << r.point;
  EXPECT_NEAR(json_number(p, "z"), 1.2, 1e-5) << tag << ": " << r.point;
}

void expect_heading_30(const HandRun& r, const std::string& tag) {
  ASSERT_FALSE(r.pose.empty()) << tag;
  const std::string q = r.pose.substr(r.pose.find("\"orientation\":"));
  const double yaw = 2 * std::atan2(json_number(q, "z"), json_number(q, "w"));
  EXPECT_NEAR(yaw * 180 / M_PI, 30.0, 0.01) << tag << ": " << r.pose;
  EXPECT_NEAR(json_number(q, "x"), 0, 1e-5) << tag;
  EXPECT_NEAR(json_number(q, "y"), 0, 1e-5) << tag;
}
}  // namespace

TEST(XsensDriver, RightHandAndItsOrientationArriveInTheMapFrameMalformedAndLateDatagramsAreCounted) {
  const HandRun r = run_hand("basic", 0, {"--garbage", "10", "--stale-every", "4"});
  expect_hand(r, "type 02");
  expect_heading_30(r, "type 02");
  const std::string device = json_section(r.stats, "device");
  EXPECT_GT(json_number(device, "out_of_order"), 0) << "every 4th sample is re-sent late: " << r.stats;
  EXPECT_GT(json_number(json_section(r.stats, "device_faults"), "malformed_data"), 0) << r.stats;
  EXPECT_GT(json_number(json_section(r.stats, "written"), "samples"), 0) << r.stats;
}

TEST(XsensDriver, EulerYUpAndPointPositionsGiveTheSameHandAsQuaternions) {
  const HandRun euler = run_hand("euler", 1, {"--type", "1"});
  expect_hand(euler, "type 01 (Y-up)");
  expect_heading_30(euler, "type 01 (Y-up)");
  const HandRun points = run_hand("points", 2, {"--type", "3"}, {}, false);
  expect_hand(points, "type 03 (Y-up, point 256*11+1)");
  EXPECT_EQ(json_number(json_section(points.stats, "device_faults"), "malformed_data"), 0) << points.stats;
}

TEST(XsensDriver, SplitSamplesBigDatagramsTwoCharactersAndNonPoseTypesAreHandled) {
  // Props and fingers: 63 segments of 32 bytes split over two datagrams of at most 1500 bytes;
  // a second character on the port (the operator is character 1); meta data and time codes.
  const HandRun split =
      run_hand("split", 3, {"--props", "1", "--fingers", "--characters", "2", "--character", "1", "--extras"},
               {"--character", "1"});
  expect_hand(split, "split, character 1 of 2");
  const std::string dev = json_section(split.stats, "device");
  EXPECT_GT(json_number(dev, "other_character"), 0) << split.stats;
  EXPECT_GT(json_number(dev, "not_used"), 0) << "meta data and time codes are skipped: " << split.stats;
  EXPECT_EQ(json_number(json_section(split.stats, "device_faults"), "malformed_data"), 0) << split.stats;
  // Four props and fingers in one datagram: 24 + 67 * 32 = 2168 bytes.
  const HandRun big = run_hand("big", 4, {"--props", "4", "--fingers", "--max-datagram", "65507"});
  expect_hand(big, "2168-byte datagrams");
  EXPECT_EQ(json_number(json_section(big.stats, "device_faults"), "malformed_data"), 0) << big.stats;
}

TEST(XsensDriver, AnAbsentCharacterIsReportedWithItsReason) {
  const std::string port = std::to_string(bilateral::test::test_port(42000, 5));
  ChildProcess warning({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "5", "--timeout", "15"},
                       temp_path("xs_absent_warning.log"));
  ChildProcess driver({XSENS_DRIVER, "--bind", "127.0.0.1", "--port", port, "--character", "3"},
                      temp_path("xs_absent_driver.log"));
  ChildProcess emu({XSENS_EMULATOR, "--port", port}, temp_path("xs_absent_emu.log"));
  // (A DEVICE_LOST may come first if the emulator starts late; the absent character follows.)
  ASSERT_TRUE(
      bilateral::test::wait_until([&] { return warning.log().find("\"reason\":3") != std::string::npos; }, 15.0))
      << "REASON_ITEM_ABSENT expected: " << warning.log() << driver.log();
  const std::string w = warning.log().substr(warning.log().rfind("{", warning.log().find("\"reason\":3")));
  EXPECT_NE(w.find("characters seen: 0"), std::string::npos) << w;
  emu.stop();
  EXPECT_EQ(driver.stop(), 0);
}

// MVN Studio's stream stopped and started again at once (a new emulator process, its sample
// counter from 0, the hand elsewhere): the new stream's hand is published within 1 s. Mutation
// checked: the window-only order filter (the previous driver) drops the new stream's samples
// until their counter passes the old stream's (3 s here).
TEST(XsensDriver, ARestartedStreamIsBackWithinOneSecond) {
  using bilateral::test::wait_until;
  const std::string port = std::to_string(bilateral::test::test_port(42000, 6));
  ChildProcess driver({XSENS_DRIVER, "--bind", "127.0.0.1", "--port", port, "--offset-x", "1.0"},
                      temp_path("xs_restart_driver.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/right_hand", "--json", "--count", "100000", "--timeout", "30"},
                    temp_path("xs_restart_echo.log"));
  auto emulator = [&](const std::string& x, const std::string& tag) {
    return std::make_unique<ChildProcess>(std::vector<std::string>{XSENS_EMULATOR, "--port", port, "--from-x", x,
                                                                   "--to-x", x, "--from-y", "0.25", "--to-y", "0.25"},
                                          temp_path(tag));
  };
  auto first = emulator("0.5", "xs_restart_emu1.log");
  ASSERT_TRUE(wait_until([&] { return echo.log().find("\"x\":1.5") != std::string::npos; }, 15)) << driver.log();
  // Three seconds of the first stream: its counter reaches about 300.
  ASSERT_TRUE(wait_until(
      [&] {
        const std::string log = echo.log();
        return std::count(log.begin(), log.end(), '\n') > 300;
      },
      15));
  EXPECT_EQ(first->stop(), 0);
  auto second = emulator("0.75", "xs_restart_emu2.log");
  EXPECT_TRUE(wait_until([&] { return echo.log().find("\"x\":1.75") != std::string::npos; }, 1.0))
      << "the restarted stream's hand within 1 s: " << driver.log();
  second->stop();
  EXPECT_EQ(driver.stop(), 0);
}

// A fault found before any reader matched (the suit not streaming at start) reaches a reader
// that joins later, within 2 s (DeviceWarnings publishes open episodes again to new readers).
// Mutation checked: without DdsBinder::announce_faults the late reader gets nothing (the loss is
// one edge, announced once).
TEST(XsensDriver, AFaultFoundBeforeAnyReaderReachesAReaderThatJoinsLater) {
  const std::string port = std::to_string(bilateral::test::test_port(42000, 7));
  ChildProcess driver({XSENS_DRIVER, "--bind", "127.0.0.1", "--port", port}, temp_path("xs_late_driver.log"));
  ChildProcess early({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "1", "--timeout", "15"},
                     temp_path("xs_late_early.log"));
  ASSERT_EQ(early.wait(20), 0) << "the silent suit is reported: " << driver.log();
  ASSERT_EQ(json_number(last_json_line(early.log()), "reason"), 2) << early.log();
  ChildProcess late({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "1", "--timeout", "2"},
                    temp_path("xs_late_late.log"));
  ASSERT_EQ(late.wait(10), 0) << "a reader joining after the fault gets it within 2 s: " << late.log();
  EXPECT_EQ(json_number(last_json_line(late.log()), "reason"), 2) << late.log();
  EXPECT_EQ(json_number(last_json_line(late.log()), "code"), 5) << late.log();
  EXPECT_EQ(driver.stop(), 0);
}

// myo_driver against the Myo streamer emulator (bilateral_device_emulation, from the thesis's
// appendix D, not from the driver's codec) on loopback: poses become /operator/myo and gesture
// events; malformed replies are counted and dropped; stray and late replies are drained so the
// published pose is the current one (bounded lag); "Not on arm" is told apart from "unknown";
// a silent streamer raises DEVICE_LOST. Counts from the exit statistics.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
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
using bilateral::test::wait_until;

TEST(MyoDriver, EmulatedPosesBecomeMyoStateAndGestureEventsMalformedOnesAreDropped) {
  const std::string port = std::to_string(bilateral::test::test_port(20000, 0));
  const std::string stats = temp_path("myo_stats.json");
  ChildProcess emu(
      {MYO_EMULATOR, "--port", port, "--script", "0:rest:9,1.5:fist:9,2.0:fist:12,3.0:rest:12", "--garbage", "4"},
      temp_path("myo_emu.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/gesture", "--json", "--count", "2", "--timeout", "20"},
                    temp_path("myo_echo.log"));
  ChildProcess driver({MYO_DRIVER, "--port", port, "--stats", stats}, temp_path("myo_driver.log"));
  ASSERT_EQ(echo.wait(25), 0) << echo.log() << driver.log();
  const std::string log = echo.log();
  EXPECT_NE(log.find("\"gesture\":1,\"previous\":0"), std::string::npos) << "rest -> fist\n" << log;
  EXPECT_NE(log.find("\"gesture\":0,\"previous\":1"), std::string::npos) << "fist -> rest\n" << log;
  EXPECT_EQ(emu.stop(), 0);
  // Silence: DEVICE_LOST (code 5, REASON_NO_DATA) within the 1 s timeout.
  ChildProcess lost({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "5", "--timeout", "10"},
                    temp_path("myo_lost.log"));
  EXPECT_TRUE(wait_until([&] { return lost.log().find("\"code\":5") != std::string::npos; }, 10.0))
      << lost.log() << driver.log();
  EXPECT_NE(lost.log().find("\"reason\":2"), std::string::npos) << lost.log();
  EXPECT_TRUE(driver.running()) << "malformed replies and silence never crash the driver";
  EXPECT_EQ(driver.stop(), 0);
  const std::string s = read_file(stats);
  EXPECT_GT(json_number(json_section(s, "device"), "malformed"), 0) << s;
  EXPECT_GT(json_number(json_section(s, "device_faults"), "malformed_data"), 0) << s;
}

TEST(MyoDriver, StrayAndLateRepliesAreDrainedAndThePublishedPoseIsTheCurrentOne) {
  // Three stray "waveOut" replies at the first request, every 5th reply 300 ms late (after its
  // 50 ms window): a driver that read one datagram per poll would publish stale poses for the
  // rest of the run. The arm is at rest the whole time.
  const std::string port = std::to_string(bilateral::test::test_port(20000, 1));
  const std::string stats = temp_path("myo_late_stats.json");
  ChildProcess emu({MYO_EMULATOR, "--port", port, "--script", "0:rest:9", "--stray", "3", "--late-every", "5"},
                   temp_path("myo_late_emu.log"));
  ChildProcess driver({MYO_DRIVER, "--port", port, "--stats", stats}, temp_path("myo_late_driver.log"));
  // Wait past the strays, then 20 states (2 s): every one is the current pose, rest (0).
  ChildProcess first({BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", "5", "--timeout", "10"},
                     temp_path("myo_late_first.log"));
  ASSERT_EQ(first.wait(15), 0) << first.log() << driver.log();
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", "20", "--timeout", "10"},
                    temp_path("myo_late_echo.log"));
  ASSERT_EQ(echo.wait(15), 0) << echo.log();
  EXPECT_EQ(echo.log().find("\"pose\":3"), std::string::npos) << "a stale waveOut was published: " << echo.log();
  EXPECT_EQ(driver.stop(), 0);
  emu.stop();
  const std::string s = read_file(stats);
  // Strays within the first window are superseded by the newest reply; later ones answer an
  // unanswered request (late) or none (stray) and are drained before the next request. Which
  // of the three depends on the scheduling; none was published (above).
  const std::string dev = json_section(s, "device");
  EXPECT_GE(json_number(dev, "late") + json_number(dev, "superseded") + json_number(dev, "stray"), 3)
      << "the strays: " << s;
  EXPECT_GT(json_number(json_section(s, "device_faults"), "late_replies"), 0) << "every 5th reply is late: " << s;
}

TEST(MyoDriver, NotOnArmIsPublishedAsSuchAndUnknownStaysOnTheArm) {
  const std::string port = std::to_string(bilateral::test::test_port(20000, 2));
  ChildProcess emu({MYO_EMULATOR, "--port", port, "--script", "0:notOnArm:9,2:unknown:9"},
                   temp_path("myo_arm_emu.log"));
  ChildProcess driver({MYO_DRIVER, "--port", port}, temp_path("myo_arm_driver.log"));
  ChildProcess off({BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", "1", "--timeout", "10"},
                   temp_path("myo_arm_off.log"));
  ASSERT_EQ(off.wait(15), 0) << off.log() << driver.log();
  const std::string a = last_json_line(off.log());
  EXPECT_NE(a.find("\"on_arm\":false"), std::string::npos) << a;
  EXPECT_EQ(json_number(a, "pose"), 255) << a;
  ChildProcess on({BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", "40", "--timeout", "10"},
                  temp_path("myo_arm_on.log"));
  EXPECT_TRUE(wait_until([&] { return on.log().find("\"on_arm\":true") != std::string::npos; }, 10.0)) << on.log();
  const std::string log = on.log();
  const std::string b = log.substr(log.rfind('{', log.find("\"on_arm\":true")));
  EXPECT_EQ(json_number(b, "pose"), 255) << "unknown on the arm: " << b;
  EXPECT_EQ(driver.stop(), 0);
  emu.stop();
}

// A streamer slower than the poll window (every reply 70 ms after its request, the window 50 ms):
// each reply is published one period late, at the poll rate, and the streamer is never lost.
// Mutation checked: discarding waiting replies (the previous driver) publishes nothing and
// reports DEVICE_LOST for good.
TEST(MyoDriver, AStreamerSlowerThanThePollWindowIsPublishedAtThePollRateAndNeverLost) {
  const std::string port = std::to_string(bilateral::test::test_port(20000, 3));
  const std::string stats = temp_path("myo_slow_stats.json");
  ChildProcess emu({MYO_EMULATOR, "--port", port, "--script", "0:fist:9", "--late-every", "1", "--late-ms", "70"},
                   temp_path("myo_slow_emu.log"));
  ChildProcess driver({MYO_DRIVER, "--port", port, "--stats", stats}, temp_path("myo_slow_driver.log"));
  ChildProcess echo({BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", "30", "--timeout", "8"},
                    temp_path("myo_slow_echo.log"));
  ASSERT_EQ(echo.wait(15), 0) << "30 states at 10 Hz: " << echo.log() << driver.log();
  EXPECT_EQ(driver.stop(), 0);
  emu.stop();
  const std::string s = read_file(stats);
  EXPECT_GE(json_number(json_section(s, "device"), "late"), 25) << s;
  EXPECT_EQ(json_number(json_section(s, "device_faults"), "no_data"), 0) << "never lost: " << s;
}

// The streamer restarted (its process killed, a new one on the same port): the driver reports
// the silent streamer once (DEVICE_LOST, no_data) and, without a restart of its own, publishes
// the new streamer's poses within 3 s of its start (measured: about 1 s) and clears the loss.
TEST(MyoDriver, ARestartedStreamerIsPolledAgainAndItsLossCleared) {
  const std::string port = std::to_string(bilateral::test::test_port(20000, 5));
  const std::string stats = temp_path("myo_restart_stats.json");
  // The streamer first, so that the driver's only loss is the restart's.
  auto emu1 =
      std::make_unique<ChildProcess>(std::vector<std::string>{MYO_EMULATOR, "--port", port, "--script", "0:fist:9"},
                                     temp_path("myo_restart_emu1.log"));
  ChildProcess driver({MYO_DRIVER, "--port", port, "--stats", stats}, temp_path("myo_restart_driver.log"));
  ChildProcess warnings({BILATERAL_TOPIC, "echo", "/uav/warning", "--json", "--count", "10", "--timeout", "30"},
                        temp_path("myo_restart_warn.log"));
  auto states = [&](const std::string& tag, int count) {
    ChildProcess echo(
        {BILATERAL_TOPIC, "echo", "/operator/myo", "--json", "--count", std::to_string(count), "--timeout", "10"},
        temp_path("myo_restart_echo_" + tag + ".log"));
    return echo.wait(15) == 0;
  };
  ASSERT_TRUE(states("1", 5)) << driver.log();
  emu1.reset();  // killed
  ASSERT_TRUE(wait_until([&] { return warnings.log().find("\"active\":true") != std::string::npos; }, 10))
      << "the silent streamer reported: " << warnings.log();
  ChildProcess emu({MYO_EMULATOR, "--port", port, "--script", "0:fingersSpread:9"}, temp_path("myo_restart_emu2.log"));
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(states("2", 3)) << "the new streamer's poses: " << driver.log();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 3.0);
  EXPECT_TRUE(wait_until([&] { return warnings.log().find("\"active\":false") != std::string::npos; }, 5))
      << "the loss cleared: " << warnings.log();
  EXPECT_EQ(driver.stop(), 0);
  const std::string s = read_file(stats);
  EXPECT_EQ(json_number(json_section(s, "device_faults"), "no_data"), 1) << "one loss: " << s;
}

// A recording holds the whole run: for every reliable topic, the samples the components wrote
// (their exit statistics, --stats) equal the samples in recording.mcap, in the door run and in
// a run interrupted with Ctrl-C; the recorder's own summary reports 0 lost, and the final
// TARGET_REACHED warning is in the file and marked in Fig. 12.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bilateral_dds/cdr.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_msgs/reflection.hpp"
#include "child_process.hpp"
#include "json_line.hpp"
#include "text_file.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::read_file;
using bilateral::test::temp_path;
using bilateral::test::wait_until;
namespace fs = std::filesystem;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kScript = LAUNCH_SCRIPTS "/run_scenario.sh";

// Reliable topic -> samples written, summed over every component's exit statistics.
std::map<std::string, uint64_t> written_reliable(const std::string& stats_dir, int* files) {
  std::map<std::string, uint64_t> out;
  *files = 0;
  for (const auto& e : fs::directory_iterator(stats_dir)) {
    if (e.path().filename() == "recorder.json") continue;
    const YAML::Node s = YAML::LoadFile(e.path().string());  // JSON is YAML
    ++*files;
    for (const auto& kv : s["written"]) {
      if (kv.second["reliable"].as<bool>()) out[kv.first.as<std::string>()] += kv.second["samples"].as<uint64_t>();
    }
  }
  return out;
}

std::map<std::string, uint64_t> in_recording(const bilateral::mcap::ReadResult& rec) {
  std::map<uint16_t, std::string> topic;
  for (const auto& c : rec.channels) topic[c.id] = c.topic;
  std::map<std::string, uint64_t> out;
  for (const auto& m : rec.messages) ++out[topic[m.channel_id]];
  return out;
}

// Every reliable topic a component wrote is in the file with exactly as many samples.
void expect_complete(const std::string& out_dir, int expected_stat_files) {
  int files = 0;
  const auto written = written_reliable(out_dir + "/stats", &files);
  EXPECT_GE(files, expected_stat_files) << "every component wrote its exit statistics";
  const auto rec = bilateral::mcap::read_file(out_dir + "/recording.mcap");
  ASSERT_TRUE(rec.complete) << rec.error;
  const auto recorded = in_recording(rec);
  ASSERT_FALSE(written.empty());
  for (const auto& [topic, n] : written) {
    const auto it = recorded.find(topic);
    EXPECT_EQ(it == recorded.end() ? 0u : it->second, n) << topic << ": written by the components vs in the MCAP";
  }
  const YAML::Node summary = YAML::LoadFile(out_dir + "/recording.summary.json");
  EXPECT_EQ(summary["lost_reliable"].as<uint64_t>(), 0u);
  for (const auto& kv : summary["topics"]) {
    EXPECT_EQ(kv.second["received"].as<uint64_t>(), kv.second["in_file"].as<uint64_t>()) << kv.first.as<std::string>();
  }
  EXPECT_EQ(summary["messages"].as<uint64_t>(), rec.messages.size());
}

int reach_warnings(const std::string& mcap_path) {
  const auto rec = bilateral::mcap::read_file(mcap_path);
  uint16_t warn = 0;
  for (const auto& c : rec.channels) {
    if (c.topic == "/uav/warning") warn = c.id;
  }
  int n = 0;
  for (const auto& m : rec.messages) {
    bilateral_msgs::msg::Warning w;
    if (m.channel_id == warn && bilateral::dds::from_cdr(m.data, w) &&
        w.code() == bilateral_msgs::msg::Warning_Constants::TARGET_REACHED && w.active()) {
      ++n;
    }
  }
  return n;
}
}  // namespace

TEST(RecordingComplete, DoorRunHasEveryReliableSampleAndTheFinalTargetReached) {
  const std::string out = temp_path("rec_door");
  ChildProcess p({"/bin/bash", kScript, "--environment", "door", "--out", out}, out + ".log");
  const int rc = p.wait(150);
  ASSERT_EQ(rc, 0) << p.log();
  expect_complete(out, 9);  // 8 components + the monitor
  EXPECT_EQ(reach_warnings(out + "/recording.mcap"), 1) << "the last event of the run is in the file";
  const std::string plots = read_file(out + "/plots.json");
  EXPECT_EQ(json_number(plots, "reach_events"), 1) << plots;
  EXPECT_GT(json_number(plots, "first_reach_s"), 5) << plots;
  EXPECT_NEAR(json_number(plots, "first_reach_s"), json_number(last_json_line(p.log()), "mean_time_to_target_s"), 1.0)
      << "Fig. 12 marks the reach where the monitor measured it";
}

TEST(RecordingComplete, CtrlCInTheTerminalStopsTheRecorderLastAndLosesNothing) {
  const std::string out = temp_path("rec_ctrl_c");
  // Own process group: the SIGINT reaches the script and every component, as a terminal's would.
  ChildProcess p({"/bin/bash", kScript, "--environment", "door", "--out", out}, out + ".log", {}, true);
  // Mid-flight: the target is set (the simulated operator published it) and the UAV is moving.
  ChildProcess echo({kBin + "/bilateral_topic", "echo", "/uav/target", "--count", "1", "--timeout", "30"},
                    temp_path("rec_target.log"));
  ASSERT_EQ(echo.wait(40), 0) << echo.log();
  ASSERT_TRUE(wait_until(
      [&] {
        return fs::exists(out + "/stats") && read_file(out + "/pids.txt").find("operator_sim") != std::string::npos;
      },
      10));
  ChildProcess setpoints({kBin + "/bilateral_topic", "echo", "/uav/setpoint", "--count", "100", "--timeout", "30"},
                         temp_path("rec_setpoints.log"));
  ASSERT_EQ(setpoints.wait(40), 0) << "2 s of setpoints: flying";
  p.interrupt_group();
  const int rc = p.wait(60);
  EXPECT_EQ(rc, 130) << p.log();
  expect_complete(out, 9);
  EXPECT_EQ(reach_warnings(out + "/recording.mcap"), 0) << "interrupted before the door";
}

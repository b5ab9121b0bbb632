// The Monte Carlo runner and the live system are one implementation: the same three-trial plan
// (door room, seed 3) flown live on DDS by run_scenario.sh, each component its own process, and
// in lockstep by monte_carlo --plan (the same node classes, parameter files and referee on an
// in-memory bus) must agree trial for trial on the outcome, on whether the UAV asked for help,
// on the passage, and on the help requests within one (timing differs: the live processes tick
// at their own phases and DDS hops vary).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "json_line.hpp"
#include "text_file.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::read_file;
using bilateral::test::temp_path;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kConfig = CONFIG_DIR;

struct Row {
  std::string outcome;
  int help = 0;
  double time_s = 0;
  double target_y = 0, end_y = 0;
};
std::vector<Row> read_trials(const std::string& csv, bool leading_intensity) {
  std::vector<Row> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    const std::size_t o = leading_intensity ? 1 : 0;  // monte_carlo's rows begin with the intensity
    if (f.size() < o + 19) continue;
    Row r;
    r.target_y = std::stod(f[o + 4]);
    r.end_y = std::stod(f[o + 8]);
    r.outcome = f[o + 9];
    r.time_s = std::stod(f[o + 11]);
    r.help = std::stoi(f[o + 12]);
    rows.push_back(r);
  }
  return rows;
}
// The passage: the trial ended on its target's side of the walls (y = 3).
bool passed(const Row& r) { return (r.end_y > 3.0) == (r.target_y > 3.0); }
}  // namespace

TEST(Differential, LiveOnDdsAndLockstepAgreeTrialForTrial) {
  const std::string out = temp_path("differential_live");
  ChildProcess live({"/bin/bash", LAUNCH_SCRIPTS "/run_scenario.sh", "--environment", "door", "--trials", "3", "--seed",
                     "3", "--disturbance", "1.0", "--no-record", "--out", out},
                    out + ".log");
  const int rc = live.wait(240);
  if (rc == -1) live.stop(10);
  ASSERT_EQ(rc, 0) << last_json_line(live.log()) << "\n" << live.log();
  const std::string csv = temp_path("differential_lockstep.csv");
  ChildProcess lockstep({kBin + "/monte_carlo", "--scenario", kConfig + "/scenarios/door.yaml", "--plan", "--trials",
                         "3", "--seed", "3", "--disturbance", "1.0", "--threads", "1", "--csv", csv},
                        temp_path("differential_lockstep.log"));
  ASSERT_EQ(lockstep.wait(120), 0) << lockstep.log();
  const auto a = read_trials(read_file(out + "/trials.csv"), false);
  const auto b = read_trials(read_file(csv), true);
  ASSERT_EQ(a.size(), 3u) << read_file(out + "/trials.csv");
  ASSERT_EQ(b.size(), 3u) << read_file(csv);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k].outcome, b[k].outcome) << "trial " << k + 1;
    EXPECT_EQ(a[k].help > 0, b[k].help > 0)
        << "trial " << k + 1 << ": help " << a[k].help << " live, " << b[k].help << " lockstep";
    EXPECT_LE(std::abs(a[k].help - b[k].help), 1) << "trial " << k + 1;
    EXPECT_EQ(passed(a[k]), passed(b[k])) << "trial " << k + 1;
    EXPECT_NEAR(a[k].time_s, b[k].time_s, 3.0) << "trial " << k + 1 << ": time to the target";
    EXPECT_DOUBLE_EQ(a[k].target_y, b[k].target_y) << "the same plan";
  }
  const std::string live_json = last_json_line(live.log()), lock_json = last_json_line(lockstep.log());
  EXPECT_EQ(json_number(live_json, "reached"), json_number(lock_json, "reached"));
  EXPECT_EQ(json_number(live_json, "collisions"), 0);
  EXPECT_EQ(json_number(lock_json, "collisions"), 0);
}

namespace {
// One node_replay call on the live recording, with --param overrides: exit code and JSON.
struct Replay {
  int rc;
  std::string json;
};
Replay node_replay(const std::string& recording, const std::vector<std::string>& params, const std::string& tag) {
  std::vector<std::string> argv = {kBin + "/node_replay", recording};
  for (const auto& p : params) {
    argv.push_back("--param");
    argv.push_back(p);
  }
  ChildProcess p(argv, temp_path(tag));
  const int rc = p.wait(120);
  return {rc, last_json_line(p.log())};
}
// The verdict object of one node's topic in node_replay's JSON.
std::string topic_verdict(const std::string& json, const std::string& node, const std::string& topic) {
  const auto at = json.find("{\"node\":\"" + node + "\",\"topic\":\"" + topic + "\"");
  if (at == std::string::npos) return "";
  return json.substr(at, json.find('}', at) - at + 1);
}
bool agrees(const std::string& verdict) { return verdict.find("\"agree\":true") != std::string::npos; }
}  // namespace

// A live door run, recorded from uav_sim's first sample, fed node by node through the lockstep
// runner's node objects (node_replay): every output sample of every simulated component (the
// model's states, the setpoints, the commands, r_s, the warnings, gestures and cues) equals the
// live one (1 um; discrete fields exactly; times within 50 ms / 0.1 s). Then the same recording
// replayed with each of seven wrong models, parameters or operators, each of which the earlier
// trial-level comparison could not tell from the right one: each must make the node it belongs to
// disagree, on the output it changes.
//
// The recording must hold every command from the first: position_controller waits until its
// writer has matched both readers (start_readers), but a best-effort reader takes samples only
// from a writer it has matched itself, which the writer cannot see: now and then (seen twice,
// in a fresh-clone CI run and in a local one) the recorder matched it just after the first
// command. Such a recording is incomplete, not a disagreement (node_replay says which), and the
// live run is made again, up to three times in all; so is a run that the recording does not
// reproduce: on a loaded host a live node can take a sample at another tick than the recorder's
// time says (seen: the live selector publishing 695 setpoints where its recorded states give
// 731; the model's state 12 % exact, off by 1.4 mm at 2.3 s, in a fresh-clone CI run beside a
// concurrent build), and its inputs were then not the recording's. A node that computes wrongly
// fails all three; the seven wrong variants below are judged on the last recording as before.
TEST(Differential, EveryOutputSampleOfALiveRunIsReproducedByTheNodeObjects) {
  std::string recording;
  Replay right{-1, ""};
  for (int attempt = 1; attempt <= 3; ++attempt) {
    const std::string out = temp_path("differential_replay_" + std::to_string(attempt));
    ChildProcess live(
        {"/bin/bash", LAUNCH_SCRIPTS "/run_scenario.sh", "--environment", "door", "--seed", "1", "--param",
         "uav_sim.start_readers=5", "--param", "position_controller.start_readers=2", "--out", out},
        out + ".log");
    const int rc = live.wait(180);
    if (rc == -1) live.stop(10);
    ASSERT_EQ(rc, 0) << last_json_line(live.log()) << "\n" << live.log();
    recording = out + "/recording.mcap";
    right = node_replay(recording, {"uav_sim.start_readers=5"}, "replay_right_" + std::to_string(attempt) + ".log");
    const bool complete = right.json.find("\"complete\":true") != std::string::npos;
    if (complete && right.rc == 0) break;
    std::fprintf(stderr, "test_differential: recording %d %s, recording again: %s\n", attempt,
                 complete ? "not reproduced" : "incomplete", right.json.c_str());
  }
  ASSERT_NE(right.json.find("\"complete\":true"), std::string::npos) << right.json;
  for (const auto& [node, topic] :
       std::vector<std::pair<std::string, std::string>>{{"uav_sim", "/uav/state"},
                                                        {"setpoint_selector", "/uav/setpoint"},
                                                        {"setpoint_selector", "/uav/warning"},
                                                        {"position_controller", "/uav/cmd_vel"},
                                                        {"parameter_handler", "/uav/safety_distance"},
                                                        {"operator_sim", "/operator/gesture"},
                                                        {"operator_sim", "/operator/myo"},
                                                        {"feedback_generator", "/operator/haptic"},
                                                        {"path_generator", "/uav/path"},
                                                        {"task_manager", "/uav/target"}}) {
    const std::string v = topic_verdict(right.json, node, topic);
    ASSERT_FALSE(v.empty()) << node << " " << topic << " replayed: " << right.json;
    EXPECT_TRUE(agrees(v)) << node << " " << topic << ": " << v;
    EXPECT_GT(json_number(v, "compared"), 0) << node << " " << topic << ": " << v;
  }
  EXPECT_EQ(right.rc, 0) << right.json;

  // Each wrong variant, and the output that must show it.
  struct Variant {
    std::string param, node, topic, what;
  };
  const std::vector<Variant> wrong = {
      {"uav_sim.model.disturbance_intensity=0", "uav_sim", "/uav/state", "no disturbance"},
      {"uav_sim.model.disturbance_intensity=1.5", "uav_sim", "/uav/state", "1.5x the disturbance"},
      {"operator_sim.reaction_time.attentive=0", "operator_sim", "/operator/gesture", "zero reaction time"},
      {"uav_sim.model.drag=0.7", "uav_sim", "/uav/state", "double drag"},
      {"uav_sim.model.tau_tilt=0.45", "uav_sim", "/uav/state", "triple attitude lag"},
      {"setpoint_selector.blocked_time=3", "setpoint_selector", "/uav/warning", "another blocked time"},
      {"setpoint_selector.r_max=0.5", "setpoint_selector", "/uav/setpoint", "another R_max"},
  };
  for (const auto& w : wrong) {
    const Replay r = node_replay(recording, {"uav_sim.start_readers=5", w.param}, "replay_" + w.node + ".log");
    EXPECT_EQ(r.rc, 1) << w.what << " (" << w.param << ") must not agree: " << r.json;
    const std::string v = topic_verdict(r.json, w.node, w.topic);
    EXPECT_FALSE(v.empty() || agrees(v)) << w.what << ": " << w.node << " " << w.topic << " must differ: " << v;
  }
}

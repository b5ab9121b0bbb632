// Honest flight through the launch scripts and the processes: a contact is a crash, an
// impassable gap is a wall, every run ends with the verdict the map implies, bad input is
// refused before anything starts, random trials fit narrow rooms, and the Monte Carlo table is
// the same for any number of threads and MPI ranks.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "json_line.hpp"
#include "scenario_variant.hpp"
#include "text_file.hpp"
#include "wait_until.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::read_file;
using bilateral::test::scenario_variant;
using bilateral::test::temp_path;
namespace fs = std::filesystem;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kConfig = CONFIG_DIR;
const std::string kScript = LAUNCH_SCRIPTS "/run_scenario.sh";

std::string json_string(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":\"";
  const auto pos = json.find(k);
  if (pos == std::string::npos) return "";
  return json.substr(pos + k.size(), json.find('"', pos + k.size()) - pos - k.size());
}
struct ScriptRun {
  int rc;
  std::string json, out, log;
  double seconds;
};
ScriptRun run_script(const std::vector<std::string>& extra, double timeout_s) {
  const std::string out = temp_path("honest");
  std::vector<std::string> argv = {"/bin/bash", kScript, "--out", out, "--no-record"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess p(argv, out + ".log");
  int rc = p.wait(timeout_s);
  if (rc == -1) rc = p.stop(15);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {rc, last_json_line(p.log()), out, p.log(), s};
}
std::string scenario_with_start(const std::string& start) {
  return scenario_variant(kConfig + "/scenarios/door.yaml", {{"start", start}}, temp_path("start.yaml"));
}
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}
}  // namespace

TEST(HonestFlight, FlownIntoAWallTheUavStopsThereCrashedAndTheTrialFails) {
  // No controller: a pilot holds full tilt towards the wall y = 3 (cmd_vel linear.y = 1 is
  // map +y at yaw 0) from (1.0, 1.2); the target lies behind the wall.
  const std::string dir = temp_path("crash");
  fs::create_directories(dir);
  const std::string scen =
      scenario_variant(kConfig + "/scenarios/door.yaml",
                       {{"start", "[1.0, 1.2, 1.0]"}, {"targets", "[[1.0, 4.8], [1.5, 1.2]]"}}, dir + "/crash.yaml");
  ChildProcess sim({kBin + "/uav_sim", "--scenario", scen, "--stats", dir + "/uav_sim.json"}, dir + "/uav_sim.log");
  ChildProcess monitor({kBin + "/mission_monitor", "--scenario", scen, "--out", dir}, dir + "/monitor.log");
  ChildProcess target(
      {kBin + "/bilateral_topic", "pub", "/uav/target", "{header: {frame_id: map}, point: {x: 1.0, y: 4.8}}"},
      dir + "/target.log");
  ASSERT_EQ(target.wait(20), 0) << target.log();
  ChildProcess pilot(
      {kBin + "/bilateral_topic", "pub", "/uav/cmd_vel", "{linear: {y: 1.0}}", "--count", "400", "--rate", "50"},
      dir + "/pilot.log");
  const int rc = monitor.wait(60);
  const std::string json = last_json_line(monitor.log());
  ASSERT_FALSE(json.empty()) << monitor.log();
  EXPECT_EQ(rc, 1) << json;
  EXPECT_EQ(json_number(json, "reached"), 0);
  EXPECT_EQ(json_number(json, "collisions"), 1);
  EXPECT_EQ(json_string(json, "outcome"), "collided");
  EXPECT_NEAR(json_number(json, "min_gap_m"), 0.0, 0.002) << "it touched the wall and went no further";
  // The state keeps coming, frozen at the wall with zero velocity, while full tilt is still commanded.
  ChildProcess echo({kBin + "/bilateral_topic", "echo", "/uav/state", "--json", "--count", "1", "--timeout", "10"},
                    dir + "/echo.log");
  ASSERT_EQ(echo.wait(20), 0) << echo.log();
  const YAML::Node state = YAML::Load(last_json_line(echo.log()));
  EXPECT_NEAR(state["pose"]["pose"]["position"]["y"].as<double>(), 3.0 - 0.26, 0.002);
  EXPECT_NEAR(state["pose"]["pose"]["position"]["x"].as<double>(), 1.0, 0.3);
  EXPECT_EQ(state["twist"]["twist"]["linear"]["y"].as<double>(), 0.0);
  EXPECT_TRUE(pilot.running()) << "the pilot was still commanding when the state was read";
  pilot.stop();
  EXPECT_EQ(sim.stop(10), 0);
  const YAML::Node stats = YAML::LoadFile(dir + "/uav_sim.json");
  EXPECT_EQ(stats["written"]["/uav/warning"]["samples"].as<int>(), 1) << "the crash is reported once";
}

TEST(HonestFlight, ANarrowGapIsAWallTheTargetIsRedefinedAndNeverPassed) {
  const auto r = run_script({"--environment", "narrow_gap"}, 120);
  ASSERT_FALSE(r.json.empty()) << r.log;
  EXPECT_EQ(r.rc, 0) << r.json;
  EXPECT_EQ(json_number(r.json, "redefined"), 1);
  EXPECT_EQ(json_number(r.json, "reached"), 0);
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_EQ(json_string(r.json, "outcome"), "redefined");
  EXPECT_EQ(json_string(r.json, "expected"), "redefined");
  EXPECT_GE(json_number(r.json, "min_clearance_m"), 0.5) << "it holds r_o from the walls: no help needed";
  const auto rows = lines_of(read_file(r.out + "/trials.csv"));
  ASSERT_EQ(rows.size(), 2u);
  std::stringstream row(rows[1]);
  std::vector<std::string> f;
  for (std::string c; std::getline(row, c, ',');) f.push_back(c);
  EXPECT_LT(std::stod(f[8]), 3.0 - 0.6) << "end_y: on the start's side of the wall";
}

// The stand-alone planner applies the system's impassable-gap rule: through the 0.50 m gap it
// finds no path (hard clearance r_i = 0.31 m), through the 0.70 m door it does; only with the
// clearance turned off (--hard-clearance 0, the rule before) does it plan through the gap.
TEST(HonestFlight, TheStandAlonePlannerTreatsANarrowGapAsAWallAsTheSystemDoes) {
  auto plan = [](const std::string& scenario, std::vector<std::string> extra) {
    std::vector<std::string> argv = {kBin + "/bilateral_planner",
                                     "--map",
                                     kConfig + "/scenarios/" + scenario,
                                     "--from",
                                     "2.5,1.2",
                                     "--to",
                                     "2.5,4.8",
                                     "--quiet"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    ChildProcess p(argv, temp_path("planner.log"));
    EXPECT_EQ(p.wait(30), 0) << p.log();
    return json_number(last_json_line(p.log()), "matched");
  };
  EXPECT_EQ(plan("narrow_gap.yaml", {}), 0) << "no path through a 0.50 m gap";
  EXPECT_EQ(plan("door.yaml", {}), 1) << "the 0.70 m door is passable";
  EXPECT_EQ(plan("narrow_gap.yaml", {"--hard-clearance", "0"}), 1) << "without the rule it plans through";
}

TEST(HonestFlight, EnvironmentThreePassesWithRedefined) {
  const std::string out = temp_path("env3");
  ChildProcess p({"/bin/bash", LAUNCH_SCRIPTS "/environment3.sh", "--out", out, "--no-record"}, out + ".log");
  ASSERT_EQ(p.wait(120), 0) << p.log();
  const std::string json = last_json_line(p.log());
  EXPECT_EQ(json_string(json, "outcome"), "redefined") << json;
  EXPECT_EQ(json_number(json, "collisions"), 0);
}

TEST(HonestFlight, AStartInsideOrTouchingAWallIsRefusedAtOnceWithOneLine) {
  for (const std::string start : {"[1.0, 3.0, 1.0]", "[1.0, 2.9, 1.0]"}) {
    const std::string scen = scenario_with_start(start);
    const std::string out = temp_path("refused");
    ChildProcess p({"/bin/bash", kScript, "--environment", scen, "--out", out}, out + ".log");
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(p.wait(30), 2) << p.log();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0) << "at once";
    const auto lines = lines_of(p.log());
    ASSERT_EQ(lines.size(), 1u) << p.log();
    EXPECT_NE(lines[0].find(scen + ": start: "), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find("hard clearance"), std::string::npos) << lines[0];
    EXPECT_FALSE(fs::exists(out)) << "nothing started, nothing written";
  }
}

TEST(HonestFlight, BadOptionsAndTargetsInWallsAreRefusedBeforeAnythingStarts) {
  const auto d = run_script({"--disturbance", "abc"}, 30);
  EXPECT_EQ(d.rc, 2);
  const auto dl = lines_of(d.log);
  ASSERT_EQ(dl.size(), 1u) << d.log;
  EXPECT_NE(dl[0].find("--disturbance: 'abc'"), std::string::npos) << dl[0];
  EXPECT_FALSE(fs::exists(d.out));

  const std::string scen =
      scenario_variant(kConfig + "/scenarios/door.yaml", {{"targets", "[[4.0, 3.0], [1.5, 1.2]]"}},  // inside the wall
                       temp_path("target_in_wall.yaml"));
  const auto t = run_script({"--environment", scen}, 30);
  EXPECT_EQ(t.rc, 2);
  EXPECT_LT(t.seconds, 10.0) << "not after a whole trial timeout";
  const auto tl = lines_of(t.log);
  ASSERT_EQ(tl.size(), 1u) << t.log;
  EXPECT_NE(tl[0].find(scen + ": targets[0]: "), std::string::npos) << tl[0];

  const auto o = run_script({"--trial-timeout", "-3"}, 30);
  EXPECT_EQ(o.rc, 2) << o.log;
  EXPECT_EQ(lines_of(o.log).size(), 1u) << o.log;
}

TEST(HonestFlight, RandomTrialsFitAOneMetreCorridor) {
  const auto r = run_script({"--environment", kConfig + "/scenarios/corridor_1m.yaml", "--trials", "3"}, 300);
  ASSERT_FALSE(r.json.empty()) << r.log;
  EXPECT_EQ(r.rc, 0) << r.json;
  EXPECT_EQ(json_number(r.json, "trials"), 3);
  EXPECT_EQ(json_number(r.json, "reached"), 3);
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_GT(json_number(r.json, "min_gap_m"), 0.0);
}

namespace {
struct McRun {
  std::string json, csv;
};
McRun monte_carlo(const std::vector<std::string>& prefix, const std::vector<std::string>& args) {
  const std::string csv = temp_path("mc.csv");
  std::vector<std::string> argv = prefix;
  argv.push_back(kBin + "/monte_carlo");
  for (const auto& a : {std::string("--scenario"), kConfig + "/scenarios/door.yaml", std::string("--config-dir"),
                        kConfig + "/components", std::string("--trials"), std::string("24"), std::string("--seed"),
                        std::string("7"), std::string("--sweep"), std::string("1,6"), std::string("--csv"), csv}) {
    argv.push_back(a);
  }
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, csv + ".log");
  const int rc = p.wait(120);
  EXPECT_TRUE(rc == 0 || rc == 1) << p.log();
  // The table without the timing and the worker counts.
  std::string table;
  for (const auto& l : lines_of(p.log())) {
    if (l[0] != '{') continue;
    table += l.substr(0, l.find(",\"trials_per_s\"")) + "\n";
  }
  return {table, read_file(csv)};
}
}  // namespace

TEST(HonestFlight, MonteCarloTableIsTheSameForAnyNumberOfThreads) {
  const auto one = monte_carlo({}, {"--threads", "1"}), two = monte_carlo({}, {"--threads", "2"});
  ASSERT_EQ(lines_of(one.json).size(), 2u) << one.json;
  EXPECT_EQ(one.json, two.json);
  EXPECT_EQ(one.csv, two.csv);
  EXPECT_EQ(lines_of(one.csv).size(), 1u + 2 * 24);
  EXPECT_NE(one.json.find("\"collision_rate_ci95\":["), std::string::npos);
}

TEST(HonestFlight, MonteCarloTableIsTheSameOnTwoMpiRanks) {
  ASSERT_TRUE(fs::exists("/usr/bin/mpirun")) << "Open MPI (launch_scripts/setup.sh installs openmpi-bin)";
  // Shared memory between the ranks, the launcher's own traffic on loopback only.
  const std::vector<std::string> mpi = {"/usr/bin/mpirun",
                                        "--allow-run-as-root",
                                        "--oversubscribe",
                                        "--mca",
                                        "btl",
                                        "self,vader",
                                        "--mca",
                                        "oob_tcp_if_include",
                                        "lo",
                                        "-n",
                                        "2"};
  const auto single = monte_carlo({}, {"--threads", "1"}), ranks = monte_carlo(mpi, {"--threads", "1"});
  ASSERT_EQ(lines_of(ranks.json).size(), 2u) << "rank 0 alone prints the merged table: " << ranks.json;
  EXPECT_EQ(single.json, ranks.json);
  EXPECT_EQ(single.csv, ranks.csv);
}

// The three planning modes of the thesis (Fig. 7) fly the door experiment, live and in Monte
// Carlo: aware of r_i and r_o (the default), influenced by r_s (the door is a wall at r_o: the
// planner asks for a lower r_s, the operator lowers it, the path goes through), and ignoring r_s
// (the selector asks at the door). Each reaches the target with help and without contact.
// Mutation checked: without path_generator's help request in the influenced mode (the previous
// node) the influenced runs time out in front of the door (live and 0 of 20 in Monte Carlo).
TEST(HonestFlight, AllThreePlanningModesOfFigureSevenFlyTheDoorWithHelpAndNoContact) {
  for (const std::string mode : {"influenced", "ignoring"}) {
    const ScriptRun r = run_script({"--environment", "door", "--param", "path_generator.rs_mode=" + mode}, 120);
    ASSERT_FALSE(r.json.empty()) << mode << ": " << r.log;
    EXPECT_EQ(r.rc, 0) << mode << ": " << r.json;
    EXPECT_EQ(json_number(r.json, "reached"), 1) << mode << ": " << r.json;
    EXPECT_EQ(json_number(r.json, "collisions"), 0) << mode << ": " << r.json;
    EXPECT_GE(json_number(r.json, "help_requests"), 1) << mode << ": " << r.json;
  }
  for (const std::string mode : {"aware", "influenced", "ignoring"}) {
    const std::string csv = temp_path("modes.csv");
    ChildProcess p(
        {kBin + "/monte_carlo", "--scenario", kConfig + "/scenarios/door.yaml", "--config-dir", kConfig + "/components",
         "--trials", "20", "--seed", "3", "--param", "path_generator.rs_mode=" + mode},
        csv + ".log");
    EXPECT_EQ(p.wait(120), 0) << mode << ": " << p.log();
    const std::string json = last_json_line(p.log());
    EXPECT_EQ(json_number(json, "reached"), 20) << mode << ": " << json;
    EXPECT_EQ(json_number(json, "collisions"), 0) << mode << ": " << json;
    EXPECT_GE(json_number(json, "help_requests_per_trial"), 1.0) << mode << ": " << json;
  }
}

// r_i, the smallest r_s the operator may choose, leaves the UAV's body at least min_clearance
// (0.05 m, the position error measured under the default disturbance) to the walls: r_i = 0.265
// with a 0.26 m UAV is refused before anything starts, naming the key; with min_clearance
// lowered to 0 on purpose it is accepted. Mutation checked: without the check (the previous
// validation, r_i > uav_radius only) the 5 mm r_i is accepted.
TEST(HonestFlight, AnRiThatLeavesTheUavLessThanTheMinimumClearanceIsRefused) {
  const std::string tight =
      scenario_variant(kConfig + "/scenarios/door.yaml", {{"safety_distance", "{r_i: 0.265, r_o: 0.62, levels: 12}"}},
                       temp_path("tight_ri.yaml"));
  ChildProcess p({kBin + "/uav_sim", "--scenario", tight, "--check"}, temp_path("tight_ri.log"));
  EXPECT_EQ(p.wait(15), 2) << p.log();
  EXPECT_NE(p.log().find(tight + ": safety_distance.r_i: must be at least uav_radius + min_clearance"),
            std::string::npos)
      << p.log();
  const std::string allowed = scenario_variant(
      kConfig + "/scenarios/door.yaml", {{"safety_distance", "{r_i: 0.265, r_o: 0.62, levels: 12, min_clearance: 0}"}},
      temp_path("tight_ri_allowed.yaml"));
  ChildProcess q({kBin + "/uav_sim", "--scenario", allowed, "--check"}, temp_path("tight_ri_allowed.log"));
  EXPECT_EQ(q.wait(15), 0) << q.log();
}

// Inputs the grids cannot hold are refused when the scenario loads, with the numbers, in seconds
// and before anything starts (exit 2, one line naming the file and key); nothing runs out of
// memory, overflows an index or segfaults later. Mutation checked: without the node limit (the
// previous loader) the 10 km map at 1 cm is accepted by --check and dies later building its grid.
TEST(HonestFlight, MapsTooLargeAndMalformedStartsOrTargetsAreRefusedAtOnceWithTheNumbers) {
  const std::string door = kConfig + "/scenarios/door.yaml";
  struct Case {
    const char* tag;
    std::vector<std::pair<std::string, std::string>> set;
    const char* key;   // named in the error
    const char* text;  // part of the reason
  };
  std::string many = "{bounds: {min: [0, 0], max: [50, 50]}, obstacles: [";
  for (int k = 0; k < 100000; ++k) many += (k ? "," : "") + std::string("[[1, 1], [2, 2]]");
  many += "]}";
  const std::vector<Case> cases = {
      {"km",
       {{"map", "{bounds: {min: [0, 0], max: [10000, 10000]}, resolution: 0.01}"}},
       "map.resolution",
       "grid nodes"},
      {"overflow",
       {{"map", "{bounds: {min: [0, 0], max: [655.36, 655.36]}, resolution: 0.01}"}},
       "map.resolution",
       "the limit is 4000000 nodes"},
      {"obstacles", {{"map", many}}, "map.obstacles", "the limit is 10000"},
      {"z_nan", {{"start", "[2.5, 1.2, .nan]"}}, "start", "finite"},
      {"z_below", {{"start", "[2.5, 1.2, -5]"}}, "start", "z must be in [0, 10]"},
      {"target3", {{"targets", "[[2.5, 4.8, 1.0]]"}}, "targets[0]", "two numbers"},
  };
  for (const auto& c : cases) {
    const std::string file = scenario_variant(door, c.set, temp_path(std::string("bad_") + c.tag + ".yaml"));
    for (const std::string exe : {"uav_sim", "path_generator", "mission_monitor"}) {
      const auto t0 = std::chrono::steady_clock::now();
      ChildProcess p({kBin + "/" + exe, "--scenario", file, "--check"},
                     temp_path(std::string("bad_") + c.tag + ".log"));
      EXPECT_EQ(p.wait(30), 2) << c.tag << " " << exe << ": " << p.log();
      EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << c.tag << exe;
      EXPECT_NE(p.log().find(file + ": " + c.key + ": "), std::string::npos) << c.tag << " " << exe << ": " << p.log();
      EXPECT_NE(p.log().find(c.text), std::string::npos) << c.tag << " " << exe << ": " << p.log();
    }
    ChildProcess mc({kBin + "/monte_carlo", "--scenario", file, "--trials", "1"}, temp_path("bad_mc.log"));
    EXPECT_EQ(mc.wait(30), 2) << c.tag << " monte_carlo: " << mc.log();
  }
}

// The full process set on loopback for the door scenario, through the launch script and with
// components killed and restarted mid-run. Every process is stopped by PID.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "bilateral_app/launch_manifest.hpp"
#include "child_process.hpp"
#include "driver_run.hpp"
#include "json_line.hpp"
#include "wait_until.hpp"
#include "process_set.hpp"
#include "text_file.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::json_section;
using bilateral::test::last_json_line;
using bilateral::test::ProcessSet;
using bilateral::test::read_file;
using bilateral::test::temp_path;
using namespace std::chrono_literals;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kConfig = CONFIG_DIR;
const std::string kScript = LAUNCH_SCRIPTS "/run_scenario.sh";
const std::string kScenario = kConfig + "/scenarios/door.yaml";
const std::string kManifest = kConfig + "/launch/system.yaml";

struct ScriptRun {
  int rc;
  std::string json;
  std::string out_dir;
  std::string log;  // the script's own output
};
ScriptRun run_script(const std::vector<std::string>& extra, double timeout_s,
                     const std::vector<std::string>& env = {}) {
  const std::string out = temp_path("run");
  std::vector<std::string> argv = {"/bin/bash", kScript, "--environment", "door", "--out", out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess p(argv, out + ".log", env);
  const int rc = p.wait(timeout_s);
  if (rc == -1) p.stop(10);  // the script's own trap stops its children
  return {rc, last_json_line(p.log()), out, p.log()};
}

}  // namespace

TEST(DoorSystem, AttentiveOperatorBringsTheUavThroughTheDoorWithoutCollision) {
  const auto r = run_script({}, 120);
  ASSERT_FALSE(r.json.empty()) << "no JSON line";
  EXPECT_EQ(r.rc, 0) << r.json;
  EXPECT_EQ(json_number(r.json, "trials"), 1);
  EXPECT_EQ(json_number(r.json, "reached"), 1);
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_GT(json_number(r.json, "min_clearance_m"), 0.26) << "closest approach stays outside the UAV's radius";
  EXPECT_DOUBLE_EQ(json_number(r.json, "uav_radius_m"), 0.26);
  EXPECT_GE(json_number(r.json, "help_requests"), 1) << "r_o = 0.62 m cannot pass a 0.7 m door: help is needed";
  EXPECT_GE(json_number(r.json, "operator_interventions"), 2) << "lower, then raise again";
  EXPECT_GT(json_number(r.json, "mean_time_to_target_s"), 5);
  EXPECT_LT(json_number(r.json, "mean_time_to_target_s"), 60);
  const std::string csv = read_file(r.out_dir + "/trials.csv");
  EXPECT_NE(csv.find("trial,start_x"), std::string::npos);
  EXPECT_EQ(read_file(r.out_dir + "/summary.json"), r.json + "\n");
  // The main job records the run and draws Fig. 11/12 from the recording.
  const std::string plots = read_file(r.out_dir + "/plots.json");
  ASSERT_FALSE(plots.empty()) << "no plots.json";
  EXPECT_NEAR(json_number(plots, "closest_approach_m"), json_number(r.json, "min_clearance_m"), 0.02)
      << "the figure's red circle is the monitor's closest approach";
  EXPECT_GE(json_number(plots, "haptic_cues"), 1);
  EXPECT_GT(json_number(plots, "states"), 500) << "100 Hz state over the flight";
  const std::string png = read_file(r.out_dir + "/fig11_trajectory.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_GT(read_file(r.out_dir + "/fig12_time.png").size(), 1000u);

  // Replay: the recorded path comes back onto DDS with its original content.
  ChildProcess echo({kBin + "/bilateral_topic", "echo", "/uav/path", "--json", "--count", "1", "--timeout", "20"},
                    temp_path("replay_echo.log"));
  ChildProcess replay(
      {kBin + "/replay", r.out_dir + "/recording.mcap", "--rate", "10", "--topics", "/uav/target,/uav/path"},
      temp_path("replay.log"));
  EXPECT_EQ(echo.wait(30), 0) << echo.log() << replay.log();
  EXPECT_EQ(replay.wait(30), 0) << replay.log();
  EXPECT_NE(echo.log().find("\"frame_id\":\"map\""), std::string::npos) << echo.log();
  EXPECT_NE(replay.log().find("message(s) published"), std::string::npos) << replay.log();
}

TEST(DoorSystem, EmulatedHardwareRunWithEveryDriverInTheLoopReachesTheTargetAndLandsOnRequest) {
  // uav_sim replaced by the AR.Drone + OptiTrack flight-lab emulator: cmd_vel -> ardrone_driver
  // -> AT commands -> emulated drone -> NatNet -> optitrack_driver -> /uav/state; the operator's
  // hand and Myo go MVN stream -> xsens_driver and Myo streamer -> myo_driver.
  const auto r = run_script({"--emulated-hardware", "--no-record"}, 120, {"BILATERAL_LOG_LEVEL=info"});
  ASSERT_FALSE(r.json.empty()) << "no JSON line";
  EXPECT_EQ(r.rc, 0) << r.json;
  EXPECT_EQ(json_number(r.json, "reached"), 1);
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_GT(json_number(r.json, "min_clearance_m"), 0.26);
  EXPECT_GE(json_number(r.json, "help_requests"), 1);
  EXPECT_NE(read_file(r.out_dir + "/logs/ardrone_emulator.log").find("taking off"), std::string::npos)
      << read_file(r.out_dir + "/logs/ardrone_emulator.log");
  // The operator side went through the drivers, not DDS shortcuts (their exit statistics).
  const std::string xsens = read_file(r.out_dir + "/stats/xsens_driver.json");
  const std::string myo = read_file(r.out_dir + "/stats/myo_driver.json");
  EXPECT_GT(json_number(json_section(xsens, "device"), "published"), 500) << "100 Hz over the whole run: " << xsens;
  EXPECT_EQ(json_number(json_section(xsens, "device_faults"), "malformed_data"), 0) << xsens;
  EXPECT_GT(json_number(json_section(myo, "device"), "replies"), 50) << "10 Hz over the whole run: " << myo;
  EXPECT_EQ(json_number(json_section(myo, "device_faults"), "malformed_data"), 0) << myo;
  EXPECT_NE(read_file(r.out_dir + "/logs/task_manager.log").find("from hand + fingers-spread"), std::string::npos)
      << "the target came from the MVN hand and the Myo gesture";
  EXPECT_NE(read_file(r.out_dir + "/logs/operator_sim.log").find("devices: MVN stream"), std::string::npos);
  // Landed on request (confirmed by navdata), not by stopping the driver.
  EXPECT_NE(r.log.find("landed on request (drone_status: landed)"), std::string::npos) << r.log;
  EXPECT_NE(read_file(r.out_dir + "/logs/ardrone_driver.log").find("land requested by run_scenario"),
            std::string::npos);
}

TEST(DoorSystem, RealDroneModeTakesOffOnRequestOnceMocapArrives) {
  // --real-drone against the flight-lab emulator standing in for the drone (192.168.1.1) and
  // Motive on loopback: the launch path a user takes with the real drone.
  ChildProcess lab({kBin + "/ardrone_emulator", "--natnet-command-port", "1510", "--natnet-data-port", "1511",
                    "--start-x", "2.5", "--start-y", "1.2"},
                   temp_path("lab.log"));
  // The script waits (10 s at most) for the mocap state the emulator streams once it is up.
  const auto r = run_script({"--real-drone", "127.0.0.1", "--motive", "127.0.0.1", "--no-record"}, 120,
                            {"BILATERAL_LOG_LEVEL=info"});
  EXPECT_EQ(lab.stop(), 0);
  ASSERT_FALSE(r.json.empty()) << "no JSON line\n" << r.log;
  EXPECT_EQ(r.rc, 0) << r.json;
  EXPECT_EQ(json_number(r.json, "reached"), 1);
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_NE(r.log.find("mocap state arriving; take-off requested"), std::string::npos) << r.log;
  EXPECT_NE(read_file(r.out_dir + "/logs/ardrone_driver.log").find("take-off requested by run_scenario"),
            std::string::npos);
  EXPECT_NE(r.log.find("landed on request (drone_status: landed)"), std::string::npos) << r.log;
  EXPECT_FALSE(std::filesystem::exists(r.out_dir + "/logs/uav_sim.log")) << "no simulated UAV with --real-drone";
}

TEST(DoorSystem, RealOperatorDevicesNeedAHumanOperator) {
  // The real suit and Myo belong to a person: with the simulated supervisor they would fight
  // over the same topics, so the script refuses before starting anything.
  const auto r = run_script({"--xsens", "--no-record"}, 30);
  EXPECT_EQ(r.rc, 2) << r.log;
  EXPECT_NE(r.log.find("add --operator human"), std::string::npos) << r.log;
  const auto m = run_script({"--myo", "192.168.1.20", "--emulated-hardware", "--operator", "human", "--no-record"}, 30);
  EXPECT_EQ(m.rc, 2) << m.log;
  EXPECT_NE(m.log.find("exclude each other"), std::string::npos) << m.log;
}

TEST(DoorSystem, RealDroneModeRefusesToTakeOffWithoutMocap) {
  const auto r = run_script({"--real-drone", "127.0.0.1", "--motive", "127.0.0.1", "--no-record"}, 60);
  EXPECT_EQ(r.rc, 2) << r.log;
  EXPECT_NE(r.log.find("no /uav/state from optitrack_driver within 10 s"), std::string::npos) << r.log;
  EXPECT_EQ(read_file(r.out_dir + "/logs/ardrone_driver.log").find("take-off requested"), std::string::npos);
}

TEST(DoorSystem, AbsentOperatorStopsInFrontOfTheDoorAndKeepsAskingForHelp) {
  const auto r = run_script({"--operator", "absent", "--trial-timeout", "18"}, 120);
  ASSERT_FALSE(r.json.empty()) << "no JSON line";
  EXPECT_EQ(r.rc, 0) << "a safe stop in front of the door is what an absent operator should get: " << r.json;
  EXPECT_EQ(json_number(r.json, "reached"), 0);
  EXPECT_EQ(json_number(r.json, "blocked"), 1) << "stopped and asking for help when the trial ended";
  EXPECT_NE(r.json.find("\"outcome\":\"blocked\",\"expected\":\"blocked\""), std::string::npos) << r.json;
  EXPECT_EQ(json_number(r.json, "collisions"), 0);
  EXPECT_GE(json_number(r.json, "min_clearance_m"), 0.5) << "it stops before the r_s = 0.62 m band of the walls";
  // Blocked after about 7 s, then asked again every 3 s until 18 s.
  EXPECT_GE(json_number(r.json, "help_requests"), 3);
  EXPECT_EQ(json_number(r.json, "operator_interventions"), 0);
}

TEST(DoorSystem, RestartingPathGeneratorAndSetpointSelectorMidRunRecoversFromLatchedTopics) {
  const std::string dir = temp_path("restart");
  std::filesystem::create_directories(dir);
  ProcessSet set(kBin, kConfig, dir);
  set.start_all();
  ChildProcess monitor({kBin + "/mission_monitor", "--scenario", kScenario, "--out", dir}, dir + "/monitor.log");
  // A path to the target: the operator set it and the UAV flies towards the door.
  auto one_sample = [&](const std::string& topic, const std::string& tag) {
    ChildProcess echo({kBin + "/bilateral_topic", "echo", topic, "--json", "--count", "1", "--timeout", "10"},
                      dir + "/" + tag);
    return echo.wait(15) == 0 ? last_json_line(echo.log()) : std::string();
  };
  ASSERT_FALSE(one_sample("/uav/path", "path1.log").empty()) << "a path";
  EXPECT_EQ(set.stop("path_generator"), 0) << "clean exit on SIGTERM";
  set.start("path_generator");  // replans from the latched target and the current state
  // The restarted planner's path (the old one left with its writer).
  ASSERT_FALSE(one_sample("/uav/path", "path2.log").empty()) << "the restarted planner publishes a path";
  EXPECT_EQ(set.stop("setpoint_selector"), 0);
  // The controller hovers meanwhile: all-zero commands once the setpoints stop.
  EXPECT_TRUE(bilateral::test::wait_until(
      [&] {
        const std::string c = one_sample("/uav/cmd_vel", "hover.log");
        return !c.empty() && json_number(c, "x") == 0 && json_number(c, "y") == 0;
      },
      10))
      << "hover while no setpoint arrives";
  set.start("setpoint_selector");  // latched path and r_s, then on as before
  const int rc = monitor.wait(90);
  const std::string json = last_json_line(monitor.log());
  ASSERT_FALSE(json.empty()) << monitor.log();
  EXPECT_EQ(rc, 0) << json;
  EXPECT_EQ(json_number(json, "reached"), 1);
  EXPECT_EQ(json_number(json, "collisions"), 0);
  for (const char* c : {"uav_sim", "path_generator", "setpoint_selector", "operator_sim"})
    EXPECT_TRUE(set.running(c)) << c;
}

TEST(DoorSystem, ControllerTriggeredByStateFliesTheDoorExperimentToo) {
  // trigger: state (cmd_vel on state samples with the latest setpoint) instead of the default,
  // as a --param override of the shipped file.
  const std::string dir = temp_path("trigger_state");
  std::filesystem::create_directories(dir);
  ProcessSet set(kBin, kConfig, dir);
  set.start_all({"position_controller.trigger=state"}, {"BILATERAL_LOG_LEVEL=info"});
  ChildProcess monitor({kBin + "/mission_monitor", "--scenario", kScenario, "--out", dir}, dir + "/monitor.log");
  const int rc = monitor.wait(90);
  const std::string json = last_json_line(monitor.log());
  ASSERT_FALSE(json.empty()) << monitor.log();
  EXPECT_EQ(rc, 0) << json;
  EXPECT_EQ(json_number(json, "reached"), 1);
  EXPECT_EQ(json_number(json, "collisions"), 0);
  EXPECT_GT(json_number(json, "min_clearance_m"), 0.26);
  EXPECT_NE(set.log("position_controller").find("cmd_vel on state samples"), std::string::npos)
      << set.log("position_controller");
}

TEST(DoorSystem, AllComponentsInOneContainerFlyTheDoorExperimentToo) {
  // bilateral_container: the launch manifest's components as threads of one process, each its
  // own participant; the monitor outside it, as always.
  const std::string dir = temp_path("container");
  std::filesystem::create_directories(dir);
  std::vector<std::string> argv = {kBin + "/bilateral_container"};
  for (const auto& e : bilateral::app::launch_plan(kManifest, ProcessSet(kBin, kConfig, "").vars({}))) {
    if (argv.size() > 1) argv.push_back("--");
    argv.push_back(e.name);
    argv.insert(argv.end(), e.args.begin(), e.args.end());
  }
  ChildProcess container(argv, dir + "/container.log");
  ChildProcess monitor({kBin + "/mission_monitor", "--scenario", kScenario, "--out", dir}, dir + "/monitor.log");
  const int rc = monitor.wait(90);
  const std::string json = last_json_line(monitor.log());
  ASSERT_FALSE(json.empty()) << monitor.log() << container.log();
  EXPECT_EQ(rc, 0) << json << "\n" << container.log();
  EXPECT_EQ(json_number(json, "reached"), 1);
  EXPECT_EQ(json_number(json, "collisions"), 0);
  EXPECT_GE(json_number(json, "help_requests"), 1);
  EXPECT_TRUE(container.running()) << container.log();
  EXPECT_EQ(container.stop(), 0) << "every component exits 0 on SIGTERM: " << container.log();
}

TEST(DoorSystem, AComponentThatCannotStartStopsTheWholeContainerWithItsExitCode) {
  // One component refused (an undefined DDS profile) while the others are creating their
  // participants: the container stops them all and exits with that component's code, never a
  // crash, however the start-ups and teardowns interleave (five times).
  for (int run = 0; run < 5; ++run) {
    std::vector<std::string> argv = {kBin + "/bilateral_container"};
    for (const auto& e : bilateral::app::launch_plan(kManifest, ProcessSet(kBin, kConfig, "").vars({}))) {
      if (argv.size() > 1) argv.push_back("--");
      argv.push_back(e.name);
      argv.insert(argv.end(), e.args.begin(), e.args.end());
      if (e.name == "feedback_generator") argv.insert(argv.end(), {"--profile", "nosuch"});
    }
    ChildProcess container(argv, temp_path("container_fails.log"));
    const int rc = container.wait(30);
    EXPECT_EQ(rc, 2) << container.log();
    EXPECT_NE(container.log().find("feedback_generator exited 2"), std::string::npos) << container.log();
  }
}

TEST(DoorSystem, InvalidConfigNamesFileKeyAndReasonAndExitsNonZero) {
  const std::string bad = temp_path("bad_selector.yaml");
  std::ofstream(bad) << "r_max: -1\n";
  ChildProcess p({kBin + "/setpoint_selector", "--scenario", kScenario, "--config", bad}, temp_path("bad.log"));
  EXPECT_EQ(p.wait(15), 2);
  EXPECT_NE(p.log().find(bad + ": r_max: "), std::string::npos) << p.log();
  EXPECT_NE(p.log().find("must be in (0, 10], got -1"), std::string::npos) << p.log();

  const std::string typo = temp_path("typo.yaml");
  std::ofstream(typo) << "alpha: 49\nbetaa: 50\n";
  ChildProcess q({kBin + "/path_generator", "--scenario", kScenario, "--config", typo}, temp_path("typo.log"));
  EXPECT_EQ(q.wait(15), 2);
  EXPECT_NE(q.log().find(typo + ": betaa: unknown key"), std::string::npos) << q.log();

  const std::string trig = temp_path("trigger.yaml");
  std::ofstream(trig) << "trigger: sometimes\n";
  ChildProcess c({kBin + "/position_controller", "--config", trig}, temp_path("trig.log"));
  EXPECT_EQ(c.wait(15), 2);
  EXPECT_NE(c.log().find(trig + ": trigger: 'sometimes' is not one of setpoint, state"), std::string::npos) << c.log();
  // The same checks for a --param override, which names --param.
  ChildProcess o({kBin + "/setpoint_selector", "--scenario", kScenario, "--param", "setpoint_selector.r_max=20"},
                 temp_path("bad_param.log"));
  EXPECT_EQ(o.wait(15), 2);
  EXPECT_NE(o.log().find("--param: r_max: must be in (0, 10], got 20"), std::string::npos) << o.log();

  const std::string scen = temp_path("scen.yaml");
  std::ofstream(scen) << "name: x\nmap: {bounds: {min: [0, 0], max: [5, 6]}, obstacles: [[[0, 1], [1]]]}\n"
                         "start: [1, 1, 1]\ntargets: [[2, 2]]\n";
  ChildProcess s({kBin + "/uav_sim", "--scenario", scen}, temp_path("scen.log"));
  EXPECT_EQ(s.wait(15), 2);
  EXPECT_NE(s.log().find(scen + ": map.obstacles[0]: expected a point [x, y]"), std::string::npos) << s.log();
}

TEST(DoorSystem, EveryExecutableHasHelp) {
  for (const char* c : {"uav_sim",
                        "path_generator",
                        "setpoint_selector",
                        "position_controller",
                        "parameter_handler",
                        "task_manager",
                        "feedback_generator",
                        "operator_sim",
                        "mission_monitor",
                        "monte_carlo",
                        "bilateral_topic",
                        "bilateral_planner",
                        "recorder",
                        "replay",
                        "bilateral_plots",
                        "gui",
                        "haptic_driver",
                        "myo_driver",
                        "myo_emulator",
                        "xsens_driver",
                        "xsens_emulator",
                        "ardrone_driver",
                        "ardrone_emulator",
                        "optitrack_driver",
                        "optitrack_emulator",
                        "bilateral_params"}) {
    ChildProcess p({kBin + "/" + std::string(c), "--help"}, temp_path("help.log"));
    EXPECT_EQ(p.wait(10), 0) << c;
    EXPECT_NE(p.log().find("usage: "), std::string::npos) << c << ": " << p.log();
  }
  // A bad value of an option is a bad argument: exit 2, naming the option, before anything starts.
  const std::vector<std::vector<std::string>> bad = {{"myo_driver", "--port", "0"},
                                                     {"myo_driver", "--rate", "0"},
                                                     {"ardrone_driver", "--cmd-timeout", "0"},
                                                     {"ardrone_driver", "--navdata-timeout", "-1"},
                                                     {"xsens_driver", "--character", "300"},
                                                     {"xsens_driver", "--unit", "inch"},
                                                     {"optitrack_driver", "--up-axis", "x"},
                                                     {"optitrack_driver", "--velocity-filter", "2"},
                                                     {"operator_sim", "--mvn-port", "0"}};
  for (const auto& b : bad) {
    std::vector<std::string> argv = b;
    argv[0] = kBin + "/" + b[0];
    ChildProcess p(argv, temp_path("bad_option.log"));
    EXPECT_EQ(p.wait(10), 2) << b[0] << " " << b[1] << " " << b[2] << ": " << p.log();
    EXPECT_NE(p.log().find(b[1]), std::string::npos) << "names the option: " << p.log();
  }
  // The components' --help lists their parameter table.
  ChildProcess sel({kBin + "/setpoint_selector", "--help"}, temp_path("help_params.log"));
  EXPECT_EQ(sel.wait(10), 0);
  EXPECT_NE(sel.log().find("r_max = 0.6 m  (0, 10]"), std::string::npos) << sel.log();
}

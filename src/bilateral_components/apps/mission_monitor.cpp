// mission_monitor: the DDS shell of MissionMonitorNode (bilateral_nodes/mission_monitor_node.hpp),
// the experiment's referee, the same node the Monte Carlo runner judges with. Prints progress,
// writes trials.csv and summary.json to --out, prints one JSON line, and exits 0 exactly when
// every trial ended as expected and no trial had a contact. A crash ends the run. Its ports are
// its node class's declaration, bound by DdsBinder.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_app/run_summary.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_nodes/mission_monitor_node.hpp"
#include "bilateral_io/config_error.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "mission_monitor";
  std::string scenario_file = app::default_scenario(), out_dir, profile = "attentive";
  int trials = 1, seed = 1;
  double timeout = -1, start_timeout = 20;
  bd::ArgParser p("mission_monitor",
                  "Judges the trials of a run from the topics and the map, and prints one JSON line\n"
                  "(keys in docs/components.md). Exit 0 when every trial ended as expected without contact.");
  p.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  p.option("--trials", "N", "number of trials (default 1)", &trials);
  p.option("--seed", "N", "seed of the trial plan (default 1)", &seed);
  p.option("--operator", "PROFILE",
           "attentive (default), slow, absent or human: absent expects 'blocked' where "
           "a target needs help",
           &profile);
  p.option("--out", "DIR", "write trials.csv and summary.json here", &out_dir);
  p.option("--trial-timeout", "SECONDS", "per-trial limit (default: the scenario's trial_timeout_s)", &timeout);
  p.option("--start-timeout", "SECONDS", "limit for the first target to appear (default 20)", &start_timeout);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("mission_monitor", [&] {
    if (profile != "attentive" && profile != "slow" && profile != "absent" && profile != "human") {
      throw bilateral::io::ConfigError("--operator", "", "'" + profile + "' is not attentive, slow, absent or human");
    }
    if (trials < 1) throw bilateral::io::ConfigError("--trials", "", "must be at least 1");
    if (timeout != -1 && !(timeout > 0)) throw bilateral::io::ConfigError("--trial-timeout", "", "must be positive");
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    bilateral::nodes::MissionMonitorNode::Options mo;
    mo.scenario_targets = trials <= 1;
    mo.absent = profile == "absent";
    mo.trial_timeout = timeout;
    mo.start_timeout = start_timeout;
    bd::Node node(opts);
    mo.uav = node.ros_namespace();
    app::DdsBinder binder(node);
    using Status = bilateral::nodes::MissionMonitorNode::Status;
    auto& n = binder.bind<bilateral::nodes::MissionMonitorNode>([&](bilateral::nodes::MissionMonitorNode::Outputs) {
      return std::make_unique<bilateral::nodes::MissionMonitorNode>(sc, plan, mo, app::mono_now());
    });
    binder.run([&] { return n.status() != Status::Running; });  // the ticks run on this thread
    std::lock_guard<std::mutex> lock(binder.guard().mutex());
    bool interrupted = false;
    if (n.status() == Status::Running) {  // stopped by Ctrl-C or SIGTERM
      interrupted = true;
      const double t = app::mono_now();
      n.interrupt(t);
      n.tick(t);  // the interrupted trial's verdict
    }
    const bool no_start = n.status() == Status::NoStart;
    const app::RunSummary s = app::summarise(n.verdicts());
    const std::string json = app::summary_json(s, sc.uav_radius);
    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      std::ofstream csv(out_dir + "/trials.csv");
      app::write_trials_csv(csv, n.verdicts(), sc.uav_radius);
      std::ofstream(out_dir + "/summary.json") << json << "\n";
    }
    std::printf("%s\n", json.c_str());
    std::fflush(stdout);
    if (no_start || interrupted) return 1;
    return s.success() ? 0 : 1;
  });
}

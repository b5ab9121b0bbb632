// monte_carlo: many trials of a scenario in lockstep simulated time with the same core classes
// and the same parameter files as the DDS components, far faster than real time. Reports the
// launch scripts' JSON line plus passages and help requests per trial; --sweep repeats it over
// disturbance intensities and reports the collision rate and deepest r_s-band incursion of each.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bilateral_app/component.hpp"
#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/params.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;

namespace {
struct Summary {
  int trials = 0, reached = 0, collisions = 0, collided_trials = 0, passages = 0, help = 0, interventions = 0;
  double min_clearance = 1e9, max_incursion = 0, time_sum = 0;
};

Summary run(const app::Scenario& sc, const core::WeightGrid& grid, const app::LockstepConfig& cfg, int trials,
            uint64_t seed, std::ofstream* csv, double intensity) {
  Summary s;
  for (int k = 0; k < trials; ++k) {
    // Each trial: a random start/target pair on opposite sides, alternating direction.
    const app::TrialPlan plan = app::make_trial_plan(sc, 2, seed * 1000003ull + static_cast<uint64_t>(k));
    Eigen::Vector3d start = plan.start;
    core::Vec2 target = plan.targets[0];
    if (k % 2 == 1) {
      start.head<2>() = plan.targets[0];
      target = plan.targets[1];
    }
    const app::TrialResult r = app::run_lockstep_trial(sc, grid, cfg, start, target, seed * 7919ull + k);
    ++s.trials;
    s.reached += r.reached;
    s.collisions += r.collisions;
    s.collided_trials += r.collisions > 0;
    s.passages += r.passed;
    s.help += r.help_requests;
    s.interventions += r.interventions;
    s.min_clearance = std::min(s.min_clearance, r.min_clearance);
    s.max_incursion = std::max(s.max_incursion, r.max_incursion);
    if (r.reached) s.time_sum += r.time_to_target;
    if (csv) {
      *csv << intensity << ',' << k + 1 << ',' << start.x() << ',' << start.y() << ',' << target.x() << ',' << target.y()
           << ',' << r.reached << ',' << r.passed << ',' << r.time_to_target << ',' << r.collisions << ','
           << r.help_requests << ',' << r.interventions << ',' << r.min_clearance << ',' << r.max_incursion << '\n';
    }
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario(), config_dir, profile = "attentive", sweep, csv_path;
  int trials = 1000, seed = 1;
  double intensity = -1, timeout = -1;
  bd::ArgParser p("monte_carlo",
                  "Lockstep Monte Carlo runner (no DDS): N random trials of a scenario with the core classes\n"
                  "and the parameter files of the components. Ends with one JSON line.");
  p.option("--scenario", "FILE", "scenario (default " + scenario_file + ")", &scenario_file);
  p.option("--config-dir", "DIR", "component parameter files (default: the installed config/components)", &config_dir);
  p.option("--trials", "N", "number of trials (default 1000)", &trials);
  p.option("--seed", "N", "seed (default 1)", &seed);
  p.option("--operator", "PROFILE", "attentive (default), slow or absent", &profile);
  p.option("--intensity", "X", "disturbance intensity (default: uav_sim.yaml's)", &intensity);
  p.option("--timeout", "SECONDS", "per-trial limit in simulated time (default: the scenario's)", &timeout);
  p.option("--sweep", "X,Y,...", "run once per disturbance intensity, e.g. 0,0.5,1,2,4", &sweep);
  p.option("--csv", "FILE", "per-trial table", &csv_path);
  bool trace = false;
  p.flag("--trace", "print the events and the state once per simulated second of every trial", &trace);
  p.parse(argc, argv);
  return app::run_component("monte_carlo", [&] {
    if (trials < 1) throw bilateral::io::ConfigError("--trials", "", "must be at least 1");
    const app::Scenario sc = app::load_scenario(scenario_file);
    auto cfg_file = [&](const std::string& c) {
      return config_dir.empty() ? app::default_config(c) : config_dir + "/" + c + ".yaml";
    };
    const app::PlannerConfig planner = app::planner_config(bilateral::io::YamlDoc::load(cfg_file("path_generator")), sc);
    app::LockstepConfig cfg;
    cfg.weights = planner.weights;
    cfg.astar = planner.astar;
    cfg.selector = app::selector_config(bilateral::io::YamlDoc::load(cfg_file("setpoint_selector"))).params;
    cfg.controller = app::controller_config(bilateral::io::YamlDoc::load(cfg_file("position_controller"))).params;
    cfg.model = app::sim_config(bilateral::io::YamlDoc::load(cfg_file("uav_sim")), sc).model;
    cfg.op = app::operator_config(bilateral::io::YamlDoc::load(cfg_file("operator_sim")), sc, profile).params;
    cfg.timeout = timeout > 0 ? timeout : sc.trial_timeout_s;
    if (intensity >= 0) cfg.model.disturbance_intensity = intensity;
    if (trace) cfg.trace = &std::cerr;
    const core::WeightGrid grid(sc.map, cfg.weights, planner.mode, sc.r_o);

    std::vector<double> intensities;
    if (sweep.empty()) {
      intensities.push_back(cfg.model.disturbance_intensity);
    } else {
      std::stringstream ss(sweep);
      std::string item;
      while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (end == item.c_str() || *end != '\0' || v < 0) throw bilateral::io::ConfigError("--sweep", "", "bad intensity '" + item + "'");
        intensities.push_back(v);
      }
    }
    std::ofstream csv;
    if (!csv_path.empty()) {
      csv.open(csv_path);
      csv << "intensity,trial,start_x,start_y,target_x,target_y,reached,passed,time_to_target_s,collisions,"
             "help_requests,operator_interventions,min_clearance_m,max_incursion_m\n";
    }
    int rc = 0;
    for (double x : intensities) {
      cfg.model.disturbance_intensity = x;
      const auto t0 = std::chrono::steady_clock::now();
      const Summary s = run(sc, grid, cfg, trials, static_cast<uint64_t>(seed), csv_path.empty() ? nullptr : &csv, x);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf(
          "{\"trials\":%d,\"reached\":%d,\"collisions\":%d,\"min_clearance_m\":%.3f,\"uav_radius_m\":%.2f,"
          "\"help_requests\":%d,\"operator_interventions\":%d,\"mean_time_to_target_s\":%.2f,"
          "\"intensity\":%.2f,\"collision_free_trials\":%d,\"collision_rate\":%.4f,\"passages\":%d,"
          "\"help_requests_per_trial\":%.2f,\"max_incursion_m\":%.3f,\"trials_per_s\":%.1f,\"operator\":\"%s\"}\n",
          s.trials, s.reached, s.collisions, s.min_clearance, sc.uav_radius, s.help, s.interventions,
          s.reached ? s.time_sum / s.reached : 0.0, x, s.trials - s.collided_trials,
          static_cast<double>(s.collided_trials) / s.trials, s.passages, static_cast<double>(s.help) / s.trials,
          s.max_incursion, s.trials / wall, profile.c_str());
      std::fflush(stdout);
      if (sweep.empty()) {
        const bool ok = profile == "absent" ? (s.collisions == 0) : (s.collisions == 0 && s.reached == s.trials);
        rc = ok ? 0 : 1;
      }
    }
    return rc;
  });
}

// fleet_scenarios: a fleet sharing one room, as files: one scenario per UAV, the room's map with
// that UAV's start and target of one fleet trial (app::fleet_trial_plans, the same plan
// `monte_carlo --uavs N` flies as that trial), for fleet_experiment.sh --shared-room to give each
// UAV's run. Ends with one JSON line naming the files and the plan.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "bilateral_app/component.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_io/config_error.hpp"

namespace app = bilateral::app;

int main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario(), out_dir;
  int uavs = 2, seed = 1, trial = 1;
  bilateral::dds::ArgParser p(
      "fleet_scenarios",
      "One scenario per UAV of a fleet sharing the room: DIR/uav1.yaml ... DIR/uavN.yaml, each\n"
      "the scenario's map with that UAV's start and target of fleet trial --trial (the plan\n"
      "monte_carlo --uavs N --seed S flies as its trial of that number). One JSON line.");
  p.option("--scenario", "FILE", "a scenario with trial_regions (default " + scenario_file + ")", &scenario_file);
  p.option("--uavs", "N", "how many UAVs (2-16, default 2)", &uavs);
  p.option("--seed", "N", "seed (default 1)", &seed);
  p.option("--trial", "K", "which fleet trial, from 1 (default 1; odd trials cross from region 0 to region 1)", &trial);
  p.option("--out", "DIR", "where the files go (required)", &out_dir);
  p.parse(argc, argv);
  return app::run_component("fleet_scenarios", [&] {
    if (uavs < 2 || uavs > 16) throw bilateral::io::ConfigError("--uavs", "", "must be in 2..16");
    if (trial < 1) throw bilateral::io::ConfigError("--trial", "", "must be at least 1");
    if (seed < 0) throw bilateral::io::ConfigError("--seed", "", "must not be negative");
    if (out_dir.empty()) throw bilateral::io::ConfigError("--out", "", "required");
    const app::Scenario sc = app::load_scenario(scenario_file);
    const int k = trial - 1;
    const auto plans = app::fleet_trial_plans(sc, uavs, static_cast<uint64_t>(seed) * 1000003ull + k, k % 2 == 0);
    std::filesystem::create_directories(out_dir);
    std::string json = "{\"uavs\":" + std::to_string(uavs) + ",\"trial\":" + std::to_string(trial) + ",\"plans\":[";
    for (std::size_t u = 0; u < plans.size(); ++u) {
      YAML::Node doc = YAML::LoadFile(scenario_file);
      const auto& plan = plans[u];
      YAML::Node start(YAML::NodeType::Sequence), target(YAML::NodeType::Sequence), targets(YAML::NodeType::Sequence);
      start.SetStyle(YAML::EmitterStyle::Flow);
      target.SetStyle(YAML::EmitterStyle::Flow);
      for (double c : {plan.start.x(), plan.start.y(), plan.start.z()}) start.push_back(c);
      target.push_back(plan.targets.front().x());
      target.push_back(plan.targets.front().y());
      targets.push_back(target);
      doc["name"] = sc.name + "_uav" + std::to_string(u + 1);
      doc["room"] = sc.room.empty() ? sc.name : sc.room;  // one room: the UAVs see each other
      doc["start"] = start;
      doc["targets"] = targets;
      doc.remove("expect");  // the scenario's expectation was for its own targets: now derived from the map
      const std::string file = out_dir + "/uav" + std::to_string(u + 1) + ".yaml";
      std::ofstream f(file);
      YAML::Emitter e;
      e.SetDoublePrecision(6);
      e << doc;
      f << "# UAV " << u + 1 << " of " << uavs << " sharing '" << sc.name << "' (fleet_scenarios --trial " << trial
        << " --seed " << seed << ")\n"
        << e.c_str() << "\n";
      if (!f) throw bilateral::io::ConfigError("--out", "", "cannot write '" + file + "'");
      char item[256];
      std::snprintf(item, sizeof item,
                    "%s{\"uav\":\"/uav%zu\",\"file\":\"%s\",\"start\":[%.3f,%.3f],\"target\":[%.3f,%.3f]}",
                    u ? "," : "", u + 1, file.c_str(), plan.start.x(), plan.start.y(), plan.targets.front().x(),
                    plan.targets.front().y());
      json += item;
    }
    std::printf("%s]}\n", json.c_str());
    return 0;
  });
}

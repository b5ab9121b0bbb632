// bilateral_launch_plan: the launch manifest resolved for one run, one component per line,
// its name and arguments separated by tabs, for the launch scripts to start in order.
#include <cstdio>

#include "bilateral_app/component.hpp"
#include "bilateral_io/config_error.hpp"
#include "bilateral_app/launch_manifest.hpp"
#include "bilateral_app/param_table.hpp"

namespace app = bilateral::app;

int main(int argc, char** argv) {
  app::LaunchVars v;
  std::string manifest = app::default_manifest();
  v.scenario = app::default_scenario();
  bilateral::dds::ArgParser p("bilateral_launch_plan",
                              "The components of a run from the launch manifest, in start order: one line each,\n"
                              "NAME<TAB>ARG<TAB>ARG... (with --hosts: HOST<TAB>NAME<TAB>ARG...)");
  p.option("--manifest", "FILE", "launch manifest (default " + manifest + ")", &manifest);
  p.option("--scenario", "FILE", "scenario (default " + v.scenario + ")", &v.scenario);
  p.option("--config-dir", "DIR", "the components' parameter files (default: the installed ones)", &v.config_dir);
  p.option("--hardware", "MODE", "sim (default), emulated or real", &v.hardware);
  p.option("--operator", "PROFILE", "attentive (default), slow, absent or human", &v.operator_profile);
  p.option("--trials", "N", "(default 1)", &v.trials);
  p.option("--seed", "N", "(default 1)", &v.seed);
  p.option("--disturbance", "X", "(default 1.0)", &v.disturbance);
  p.option("--param", "COMPONENT.KEY=VALUE", "passed to every component with parameters (repeatable)", &v.params);
  std::vector<std::string> sets;
  p.option("--set", "KEY=VALUE", "a further placeholder, e.g. drone_ip=192.168.1.1 (repeatable)", &sets);
  p.option("--device", "NAME", "a real operator device in use: xsens or myo (repeatable)", &v.devices);
  p.option("--stage", "STAGE", "only the devices (started first) or the system stage (default: both)", &v.stage);
  bool hosts = false;
  p.flag("--hosts",
         "begin each line with the machine the component runs on (ground_station, operator_station, drone_link)",
         &hosts);
  p.parse(argc, argv);
  return app::run_component("bilateral_launch_plan", [&] {
    for (const auto& o : v.params) app::check_override(o);
    for (const auto& kv : sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw bilateral::io::ConfigError("--set", "", "needs KEY=VALUE, got '" + kv + "'");
      v.values[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    for (const auto& e : app::launch_plan(manifest, v)) {
      std::string line = hosts ? e.host + "\t" + e.name : e.name;
      for (const auto& a : e.args) {
        if (a.find('\t') != std::string::npos || a.find('\n') != std::string::npos)
          throw std::runtime_error("argument with a tab or newline: '" + a + "'");
        line += "\t" + a;
      }
      std::printf("%s\n", line.c_str());
    }
    return 0;
  });
}

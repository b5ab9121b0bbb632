// node_replay: feeds a live run's recording through the node objects of the lockstep runner,
// node by node, and compares every output sample with what the live process published
// (bilateral_replay/node_replay.hpp). Prints a line per topic and ends with one JSON line;
// exit 0 when every topic agrees, 1 when one disagrees or the recording is incomplete, 2 on bad
// arguments or files.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "bilateral_app/component.hpp"
#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/param_table.hpp"
#include "bilateral_dds/args.hpp"
#include "bilateral_io/config_error.hpp"
#include "bilateral_mcap/mcap.hpp"
#include "bilateral_replay/node_replay.hpp"

namespace app = bilateral::app;

int main(int argc, char** argv) {
  std::string recording, scenario = app::default_scenario(), config_dir, profile = "attentive";
  int seed = 1, trials = 1;
  std::vector<std::string> params;
  std::string dump;
  bilateral::dds::ArgParser p(
      "node_replay",
      "Feeds a live run's recording (recorder's MCAP) through the node objects the Monte Carlo runner\n"
      "uses, node by node, each with the inputs the live process read at the times it read them, and\n"
      "compares every output sample with the live one: the model's states within 1 mm, setpoints and\n"
      "commands to 1 um in 98 % and 95 % of the samples (none beyond 1 cm, 0.1 of a command); r_s, warnings,\n"
      "gestures and cues exactly; times within 50 ms for streams, 0.1 s for events.\n"
      "The live run must record from the model's first state and command: --param uav_sim.start_readers=5\n"
      "--param position_controller.start_readers=2.\n"
      "Exit 0: every topic agrees; 1: one disagrees (or the recording is incomplete); 2: bad input.");
  p.positional("RECORDING", "the run's recording.mcap", &recording);
  p.option("--scenario", "FILE", "the live run's scenario (default " + scenario + ")", &scenario);
  p.option("--config-dir", "DIR", "the live run's component parameter files (default: the installed ones)",
           &config_dir);
  p.option("--operator", "PROFILE", "the live run's operator profile: attentive (default), slow, absent", &profile);
  p.option("--seed", "N", "the live run's --seed (default 1)", &seed);
  p.option("--trials", "N", "the live run's --trials (default 1)", &trials);
  p.option("--param", "COMPONENT.KEY=VALUE",
           "the live run's overrides, or a changed parameter to see which outputs it changes (repeatable)", &params);
  p.option("--dump", "TOPIC", "print every live and replayed sample of this topic (one line each)", &dump);
  p.parse(argc, argv);
  return app::run_component("node_replay", [&] {
    for (const auto& o : params) app::check_override(o);
    if (seed < 0 || trials < 1) throw bilateral::io::ConfigError("--seed/--trials", "", "must be >= 0 and >= 1");
    const app::Scenario sc = app::load_scenario(scenario);
    const bilateral::mcap::ReadResult file = bilateral::mcap::read_file(recording);
    if (file.messages.empty())
      throw bilateral::io::ConfigError(recording, "", file.error.empty() ? "no messages" : file.error);
    bilateral::replay::ReplaySetup setup{sc,
                                         app::load_lockstep_config(sc, config_dir, profile, params),
                                         static_cast<uint64_t>(seed),
                                         trials,
                                         dump,
                                         dump.empty() ? nullptr : &std::cout};
    const auto report = bilateral::replay::replay_recording(file, setup);
    if (!report.complete) std::printf("incomplete recording: %s\n", report.incomplete_why.c_str());
    for (const auto& t : report.topics) {
      std::printf("%-20s %-24s %6zu live %6zu replayed %6zu compared  max error %-10.3g %s%s\n", t.node.c_str(),
                  t.topic.c_str(), t.recorded, t.replayed, t.compared, t.max_error,
                  t.agree ? "agrees" : "DIFFERS: ", t.agree ? "" : t.why.c_str());
    }
    std::printf("%s\n", bilateral::replay::report_json(report).c_str());
    return report.agree() ? 0 : 1;
  });
}

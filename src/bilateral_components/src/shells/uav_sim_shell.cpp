// uav_sim: the DDS shell of UavSimNode (bilateral_nodes/uav_sim_node.hpp): the slave robot in
// simulation, /uav/cmd_vel -> core quadrotor model -> /uav/state at 100 Hz (the model steps at
// 200 Hz in real time); hovers when cmd_vel stops arriving, as the AR.Drone does. A contact is a
// crash: one reliable COLLISION warning, the crashed state published until restart.
// Its ports are its node class's declaration, bound by DdsBinder.
#include <memory>

#include "bilateral_app/component.hpp"
#include "bilateral_app/dds_binder.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace app = bilateral::app;
namespace N = bilateral::nodes;

namespace bilateral::shells {

int uav_sim_main(int argc, char** argv) {
  std::string scenario_file = app::default_scenario();
  int trials = 1, seed = 1;
  std::string disturbance;
  app::ComponentArgs args("uav_sim", "Simulated AR.Drone: /uav/cmd_vel -> /uav/state (100 Hz); collision warnings.");
  args.parser.option("--scenario", "FILE", "scenario: map and start (default " + scenario_file + ")", &scenario_file);
  args.parser.option("--trials", "N", "trial plan the start is taken from (default 1: the scenario's start)", &trials);
  args.parser.option("--seed", "N", "seed of the trial plan and of the disturbances (default 1)", &seed);
  args.parser.option("--disturbance", "X", "disturbance intensity, overrides model.disturbance_intensity (0..100)",
                     &disturbance);
  args.parse(argc, argv);
  return app::run_component(args.name, [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    app::SimConfig cfg = app::sim_config(bilateral::io::YamlDoc::load(args.config), sc, args.overrides);
    if (!disturbance.empty()) cfg.model.disturbance_intensity = app::parse_disturbance(disturbance);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    bilateral::dds::Node node(args.node);
    app::DdsBinder binder(node);
    binder.bind<N::UavSimNode>([&](N::UavSimNode::Outputs o) {
      return std::make_unique<N::UavSimNode>(sc, cfg, static_cast<uint64_t>(seed) * 7919 + 17, plan.start, o,
                                             app::wall_stamp);
    });
    LOG_INFO("UAV at (" << plan.start.x() << ", " << plan.start.y() << ", " << plan.start.z() << ") in '" << sc.name
                        << "', disturbance x" << cfg.model.disturbance_intensity);
    binder.serve_parameters(args.name, args.config, args.overrides);
    // The model's clock starts when its readers are there (start_readers), so that everyone,
    // a recorder too, has every state sample from the first.
    if (cfg.start_readers > 0)
      binder.wait_for_readers(bilateral::dds::topics::kState.name, static_cast<uint64_t>(cfg.start_readers));
    binder.run();
    return 0;
  });
}

}  // namespace bilateral::shells

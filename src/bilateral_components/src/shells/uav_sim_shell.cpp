// uav_sim: the DDS shell of UavSimNode (bilateral_nodes/uav_sim_node.hpp): the slave robot in
// simulation, /uav/cmd_vel -> core quadrotor model -> /uav/state at 100 Hz (the model steps at
// 200 Hz in real time); hovers when cmd_vel stops arriving, as the AR.Drone does. A contact is a
// crash: one reliable COLLISION warning, the crashed state published until restart.
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_app/parameter_service.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/guarded_node.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace bd = bilateral::dds;
namespace app = bilateral::app;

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
    bd::Node node(args.node);
    bd::Publisher<nav_msgs::msg::Odometry> state_pub(node, bd::topics::kState);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, bd::topics::kWarning);
    app::GuardedNode guard;
    bilateral::nodes::UavSimNode n(
        sc, cfg, static_cast<uint64_t>(seed) * 7919 + 17, plan.start,
        {guard.to<nav_msgs::msg::Odometry>([&](const nav_msgs::msg::Odometry& o) { state_pub.publish(o); }),
         guard.to<bilateral_msgs::msg::Warning>([&](const bilateral_msgs::msg::Warning& w) { warn_pub.publish(w); })},
        app::wall_stamp);
    bd::Subscriber<geometry_msgs::msg::Twist> cmd_sub(
        node, bd::topics::kCmdVel,
        [&](const geometry_msgs::msg::Twist& t) { guard.run([&] { n.on_cmd_vel(t, app::mono_now()); }); });
    LOG_INFO("UAV at (" << plan.start.x() << ", " << plan.start.y() << ", " << plan.start.z() << ") in '" << sc.name
                        << "', disturbance x" << cfg.model.disturbance_intensity);
    auto parameters =
        app::serve_parameters(node, args.name, args.config, args.overrides);  // ros2 param: read-only here
    app::run_ticks(guard, n);
    return 0;
  });
}

}  // namespace bilateral::shells

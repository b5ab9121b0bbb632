// uav_sim: the slave robot in simulation. /uav/cmd_vel -> core quadrotor model -> /uav/state
// at 100 Hz (the model steps at 200 Hz in real time). Hovers when cmd_vel stops arriving, as
// the AR.Drone does. A contact (d_obs < UAV radius) is a crash: the model stops at the wall
// with its motors off, uav_sim reports it once as a reliable COLLISION warning (position and
// speed at impact) and keeps publishing the crashed state until it is restarted.
#include <cstdio>
#include <mutex>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/quadrotor_model.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "uav_sim";
  std::string config = app::default_config("uav_sim"), scenario_file = app::default_scenario();
  int trials = 1, seed = 1;
  std::string disturbance;
  bd::ArgParser p("uav_sim", "Simulated AR.Drone: /uav/cmd_vel -> /uav/state (100 Hz); collision warnings.");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario: map and start (default " + scenario_file + ")", &scenario_file);
  p.option("--trials", "N", "trial plan the start is taken from (default 1: the scenario's start)", &trials);
  p.option("--seed", "N", "seed of the trial plan and of the disturbances (default 1)", &seed);
  p.option("--disturbance", "X", "disturbance intensity, overrides model.disturbance_intensity (0..100)", &disturbance);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("uav_sim", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    app::SimConfig cfg = app::sim_config(bilateral::io::YamlDoc::load(config), sc);
    if (!disturbance.empty()) cfg.model.disturbance_intensity = app::parse_disturbance(disturbance);
    const core::QuadrotorParams& qp = cfg.model;
    const double state_rate = cfg.state_rate_hz;
    const double physics_rate = cfg.physics_rate_hz;
    const double cmd_timeout = cfg.cmd_timeout;
    auto model = std::make_unique<core::QuadrotorModel>(qp, static_cast<uint64_t>(seed) * 7919 + 17);
    const app::TrialPlan plan = app::make_trial_plan(sc, trials, static_cast<uint64_t>(seed));
    model->reset(plan.start);

    bd::Node node(opts);
    bd::Publisher<nav_msgs::msg::Odometry> state_pub(node, "/uav/state", bd::QosClass::StateStream);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, "/uav/warning", bd::QosClass::Event);
    std::mutex m;
    core::TwistCommand cmd;
    double cmd_t = -1e9;
    bd::Subscriber<geometry_msgs::msg::Twist> cmd_sub(node, "/uav/cmd_vel", bd::QosClass::CommandStream,
                                                      [&](const geometry_msgs::msg::Twist& t) {
                                                        std::lock_guard<std::mutex> lock(m);
                                                        cmd = app::from_twist(t);
                                                        cmd_t = app::mono_now();
                                                      });
    LOG_INFO("UAV at (" << plan.start.x() << ", " << plan.start.y() << ", " << plan.start.z() << ") in '" << sc.name
                        << "', disturbance x" << qp.disturbance_intensity);
    const int substeps = static_cast<int>(std::lround(physics_rate / state_rate));
    const double dt = 1.0 / (state_rate * substeps);
    bool crash_reported = false;
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 / state_rate)), [&] {
      core::TwistCommand c;
      {
        std::lock_guard<std::mutex> lock(m);
        if (app::mono_now() - cmd_t <= cmd_timeout) c = cmd;  // else: hover
      }
      for (int k = 0; k < substeps; ++k) model->step(c, dt, &sc.map);
      state_pub.publish(app::to_odometry(model->state(), app::stamp_now()));
      if (model->crashed() && !crash_reported) {
        crash_reported = true;
        const core::Vec2 where = model->impact_position();
        char text[160];
        std::snprintf(text, sizeof text, "crash: the UAV touched an obstacle at %.2f m/s; motors off",
                      model->impact_speed());
        LOG_ERROR("COLLISION at (" << where.x() << ", " << where.y() << ") at " << model->impact_speed()
                                   << " m/s: crashed, motors off");
        warn_pub.publish(app::make_warning(WC::COLLISION, WC::SEVERITY_ERROR, true, where, "uav_sim", text));
      }
    });
    return 0;
  });
}

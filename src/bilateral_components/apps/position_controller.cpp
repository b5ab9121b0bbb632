// position_controller (paper IV): /uav/setpoint + /uav/state -> /uav/cmd_vel (AR.Drone
// convention, see core/position_controller.hpp). trigger "setpoint" (default, the thesis's
// order): cmd_vel on each setpoint with the latest state (50 Hz). trigger "state": cmd_vel in
// the state callback (at most rate_hz) with the latest setpoint, one DDS hop fewer from a
// state sample to its cmd_vel, at the price of waking selector and controller at the same
// time (docs/performance.md). The all-zero hover command when setpoint or state is older than
// the timeout.
#include <mutex>
#include <optional>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_core/position_controller.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "position_controller";
  std::string config = app::default_config("position_controller");
  bd::ArgParser p("position_controller", "PD position controller: /uav/setpoint, /uav/state -> /uav/cmd_vel.");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("position_controller", [&] {
    const app::ControllerConfig cfg = app::controller_config(bilateral::io::YamlDoc::load(config));
    const double timeout = cfg.timeout;
    const double watchdog_hz = cfg.watchdog_hz;
    const auto pc = std::make_unique<core::PositionController>(cfg.params);
    if (cfg.on_setpoint) {
      LOG_INFO("cmd_vel on each setpoint (trigger: setpoint)");
    } else {
      LOG_INFO("cmd_vel on state samples, at most " << cfg.rate_hz << " Hz (trigger: state)");
    }

    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::Twist> cmd_pub(node, "/uav/cmd_vel", bd::QosClass::CommandStream);
    std::mutex m;
    std::optional<core::UavState> state;
    std::optional<core::Vec2> x_sp;
    double state_t = -1e9, setpoint_t = -1e9, last_cmd_t = -1e9;
    const double period = 1.0 / cfg.rate_hz;
    bool hovering = true;
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(
        node, "/uav/setpoint", bd::QosClass::CommandStream, [&](const bilateral_msgs::msg::Setpoint& s) {
          std::lock_guard<std::mutex> lock(m);
          const double t = app::mono_now();
          setpoint_t = t;
          x_sp = app::vec2(s.x_sp());  // hover = hold x_sp: the selector gives the hold point
          if (!cfg.on_setpoint || !state || t - state_t > timeout) return;
          const core::TwistCommand cmd = pc->compute(*x_sp, *state);
          hovering = cmd.is_hover();
          cmd_pub.publish(app::to_twist(cmd));
        });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(
        node, "/uav/state", bd::QosClass::StateStream, [&](const nav_msgs::msg::Odometry& o) {
          std::lock_guard<std::mutex> lock(m);
          const double t = app::mono_now();
          state = app::from_odometry(o);
          state_t = t;
          // A 2 ms slack keeps a 100 Hz stream at exactly every second sample despite jitter.
          if (cfg.on_setpoint || !x_sp || t - setpoint_t > timeout || t - last_cmd_t < period - 0.002) return;
          last_cmd_t = t;
          const core::TwistCommand cmd = pc->compute(*x_sp, *state);
          hovering = cmd.is_hover();
          cmd_pub.publish(app::to_twist(cmd));
        });
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(1e6 / watchdog_hz)), [&] {
      std::lock_guard<std::mutex> lock(m);
      const double t = app::mono_now();
      if (t - setpoint_t > timeout || t - state_t > timeout) {
        if (!hovering) LOG_WARN("setpoint or state older than " << timeout << " s: hover");
        hovering = true;
        cmd_pub.publish(app::to_twist(core::TwistCommand{}));
      }
    });
    return 0;
  });
}

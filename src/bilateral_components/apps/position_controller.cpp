// position_controller (paper IV): /uav/setpoint + /uav/state -> /uav/cmd_vel (AR.Drone
// convention, see core/position_controller.hpp). Computed on each setpoint with the latest
// state (50 Hz); the all-zero hover command when setpoint or state is older than the timeout.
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

    bd::Node node(opts);
    bd::Publisher<geometry_msgs::msg::Twist> cmd_pub(node, "/uav/cmd_vel", bd::QosClass::CommandStream);
    std::mutex m;
    std::optional<core::UavState> state;
    double state_t = -1e9, setpoint_t = -1e9;
    bool hovering = true;
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(node, "/uav/state", bd::QosClass::StateStream,
                                                      [&](const nav_msgs::msg::Odometry& o) {
                                                        std::lock_guard<std::mutex> lock(m);
                                                        state = app::from_odometry(o);
                                                        state_t = app::mono_now();
                                                      });
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(
        node, "/uav/setpoint", bd::QosClass::CommandStream, [&](const bilateral_msgs::msg::Setpoint& s) {
          std::lock_guard<std::mutex> lock(m);
          const double t = app::mono_now();
          setpoint_t = t;
          core::TwistCommand cmd;  // zeros: hover
          const bool fresh = state && t - state_t <= timeout;
          // hover = hold x_sp (the selector gives the hold point); only without fresh state
          // does the drone get the all-zero command and hover on its own.
          if (fresh) cmd = pc->compute(app::vec2(s.x_sp()), *state);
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

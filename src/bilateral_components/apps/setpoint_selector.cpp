// setpoint_selector (paper IV-A): /uav/state (100 Hz), /uav/path, /uav/safety_distance ->
// /uav/setpoint at 50 Hz (computed in the state callback, so a setpoint follows its state
// sample within microseconds), at once on a new path or r_s; warnings for help requests,
// safety-distance breaches, state loss and target reached. Commands a hover when the state
// stops arriving.
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "bilateral_app/component.hpp"
#include "bilateral_core/errors.hpp"
#include "bilateral_app/convert.hpp"
#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/setpoint_selector.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bd = bilateral::dds;
namespace core = bilateral::core;
namespace app = bilateral::app;
namespace WC = bilateral_msgs::msg::Warning_Constants;

int main(int argc, char** argv) {
  bd::NodeOptions opts;
  opts.name = "setpoint_selector";
  std::string config = app::default_config("setpoint_selector"), scenario_file = app::default_scenario();
  bd::ArgParser p("setpoint_selector",
                  "Line-of-sight setpoint selection (Algorithm 1, R_max, relocation, help requests):\n"
                  "/uav/state, /uav/path, /uav/safety_distance -> /uav/setpoint, /uav/warning.");
  p.option("--config", "FILE", "parameters (default " + config + ")", &config);
  p.option("--scenario", "FILE", "scenario with the map (default " + scenario_file + ")", &scenario_file);
  p.dds_options(&opts);
  p.parse(argc, argv);
  return app::run_component("setpoint_selector", [&] {
    const app::Scenario sc = app::load_scenario(scenario_file);
    const app::SelectorConfig cfg = app::selector_config(bilateral::io::YamlDoc::load(config));
    const core::SetpointSelectorParams& sp = cfg.params;
    const double rate = cfg.rate_hz;
    const double state_timeout = cfg.state_timeout;
    const bool breach_warnings = cfg.breach_warnings;

    bd::Node node(opts);
    bd::Publisher<bilateral_msgs::msg::Setpoint> sp_pub(node, "/uav/setpoint", bd::QosClass::CommandStream);
    bd::Publisher<bilateral_msgs::msg::Warning> warn_pub(node, "/uav/warning", bd::QosClass::Event);

    std::mutex m;
    // Conservative until /uav/safety_distance arrives; only values within [r_i, r_o] accepted.
    core::SetpointSelector sel(sc.map, sp, sc.r_o, core::RsLimits{sc.r_i, sc.r_o});
    std::optional<core::Vec2> x_c;
    double z = 1.0;
    double last_state_t = -1e9, last_publish_t = -1e9;
    bool state_lost = false;
    const double period = 1.0 / rate;

    auto publish_warning = [&](uint8_t code, uint8_t sev, bool active, const core::Vec2& where,
                               const std::string& text) {
      warn_pub.publish(app::make_warning(code, sev, active, where, "setpoint_selector", text));
    };
    auto select = [&](double t) {  // with m held
      if (!x_c) return;
      const core::SetpointOutput o = sel.update(*x_c, t);
      for (const auto& e : sel.take_events()) {
        switch (e.type) {
          case core::SelectorEventType::HelpRequested:
            LOG_INFO("blocked: help requested" << (e.repeat ? " again" : "") << " at (" << e.position.x() << ", "
                                               << e.position.y() << "), r_s " << sel.r_s());
            publish_warning(WC::HELP_REQUESTED_BLOCKED, WC::SEVERITY_WARNING, true, e.position,
                            "no progress at r_s = " + std::to_string(sel.r_s()) + " m: lower the safety distance");
            break;
          case core::SelectorEventType::HelpCleared:
            publish_warning(WC::HELP_REQUESTED_BLOCKED, WC::SEVERITY_INFO, false, e.position, "moving again");
            break;
          case core::SelectorEventType::BreachStarted:
          case core::SelectorEventType::BreachEnded:
            if (breach_warnings) {
              const bool on = e.type == core::SelectorEventType::BreachStarted;
              publish_warning(WC::SAFETY_DISTANCE_BREACHED, WC::SEVERITY_INFO, on, e.position,
                              on ? "d_obs(x_c) < r_s: relocating x_c" : "back outside the r_s band");
            }
            break;
          case core::SelectorEventType::TargetReached:
            LOG_INFO("target reached at (" << e.position.x() << ", " << e.position.y() << ")");
            publish_warning(WC::TARGET_REACHED, WC::SEVERITY_INFO, true, e.position, "target reached");
            break;
        }
      }
      bilateral_msgs::msg::Setpoint s;
      s.header(app::header());
      s.x_c_measured(app::point(o.x_c_measured, z));
      s.x_c(app::point(o.x_c, z));
      s.x_p(app::point(o.x_p, z));
      s.x_sp(app::point(o.x_sp, z));
      s.r_s(o.r_s);
      s.d_obs(o.d_obs);
      s.path_index(static_cast<uint32_t>(o.path_index));
      s.relocated(o.relocated);
      s.double_relocated(o.double_relocated);
      s.r_max_limited(o.r_max_limited);
      s.target_reached(o.target_reached);
      s.blocked(o.blocked);
      s.hover(o.hover || state_lost);
      sp_pub.publish(s);
      last_publish_t = t;
    };

    bd::Subscriber<nav_msgs::msg::Path> path_sub(node, "/uav/path", bd::QosClass::Latched,
                                                 [&](const nav_msgs::msg::Path& path) {
                                                   std::lock_guard<std::mutex> lock(m);
                                                   const double t = app::mono_now();
                                                   sel.set_path(app::from_path(path), t);
                                                   LOG_INFO("new path with " << path.poses().size() << " points");
                                                   if (!state_lost) select(t);
                                                 });
    std::unique_ptr<bd::Subscriber<bilateral_msgs::msg::SafetyDistance>> rs_sub;
    rs_sub = std::make_unique<bd::Subscriber<bilateral_msgs::msg::SafetyDistance>>(
        node, "/uav/safety_distance", bd::QosClass::Latched, [&](const bilateral_msgs::msg::SafetyDistance& r) {
          std::lock_guard<std::mutex> lock(m);
          const double t = app::mono_now();
          if (!sel.set_r_s(r.r_s(), t)) {
            const std::string who =
                (r.set_by().empty() ? std::string("an unnamed publisher") : "'" + r.set_by() + "'") + " (DDS writer " +
                rs_sub->current_writer() + ")";
            LOG_WARN("refused r_s from " << who << ": " << sel.last_refusal() << "; keeping " << sel.r_s() << " m");
            publish_warning(WC::UNSAFE_VALUE_REFUSED, WC::SEVERITY_WARNING, true, x_c.value_or(core::Vec2(0, 0)),
                            "refused r_s from " + who + ": " + sel.last_refusal());
            return;
          }
          LOG_INFO("r_s = " << r.r_s() << " m (level " << int(r.level()) << " of " << int(r.level_count()) << ")");
          if (!state_lost) select(t);
        });
    bd::Subscriber<nav_msgs::msg::Odometry> state_sub(
        node, "/uav/state", bd::QosClass::StateStream, [&](const nav_msgs::msg::Odometry& o) {
          std::lock_guard<std::mutex> lock(m);
          const double t = app::mono_now();
          x_c = app::vec2(o.pose().pose().position());
          z = o.pose().pose().position().z();
          last_state_t = t;
          if (state_lost) {
            state_lost = false;
            LOG_INFO("state is back");
            publish_warning(WC::STATE_LOST, WC::SEVERITY_INFO, false, *x_c, "state feedback restored");
          }
          if (t - last_publish_t >= period - 0.002) select(t);
        });

    // Watchdog: state loss -> hover setpoints at the nominal rate and one STATE_LOST warning.
    app::run_periodic(std::chrono::microseconds(static_cast<int64_t>(period * 1e6)), [&] {
      std::lock_guard<std::mutex> lock(m);
      const double t = app::mono_now();
      if (!x_c) return;
      if (t - last_state_t > state_timeout) {
        if (!state_lost) {
          state_lost = true;
          LOG_WARN("no state for " << (t - last_state_t) << " s: hover");
          publish_warning(WC::STATE_LOST, WC::SEVERITY_ERROR, true, *x_c, "state feedback lost: hovering");
        }
        // Hold the last known position; the core is not stepped on stale state (it would
        // take the standstill for a blockage).
        bilateral_msgs::msg::Setpoint s;
        s.header(app::header());
        s.x_c_measured(app::point(*x_c, z));
        s.x_c(app::point(*x_c, z));
        s.x_p(app::point(*x_c, z));
        s.x_sp(app::point(*x_c, z));
        s.r_s(sel.r_s());
        s.hover(true);
        sp_pub.publish(s);
      }
    });
    return 0;
  });
}

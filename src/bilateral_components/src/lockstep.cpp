#include "bilateral_app/lockstep.hpp"

#include <cmath>

#include "bilateral_app/component.hpp"
#include "bilateral_app/trial_nodes.hpp"
#include "bilateral_dds/topics.hpp"
#include "bilateral_nodes/feedback_generator_node.hpp"
#include "bilateral_nodes/lockstep_binder.hpp"
#include "bilateral_nodes/lockstep_bus.hpp"
#include "bilateral_nodes/mission_monitor_node.hpp"
#include "bilateral_nodes/operator_sim_node.hpp"
#include "bilateral_nodes/parameter_handler_node.hpp"
#include "bilateral_nodes/path_generator_node.hpp"
#include "bilateral_nodes/position_controller_node.hpp"
#include "bilateral_nodes/setpoint_selector_node.hpp"
#include "bilateral_nodes/task_manager_node.hpp"
#include "bilateral_nodes/uav_sim_node.hpp"

namespace bilateral::app {

LockstepConfig load_lockstep_config(const Scenario& sc, const std::string& config_dir, const std::string& profile,
                                    const Overrides& overrides) {
  auto file = [&](const std::string& c) {
    return io::YamlDoc::load(config_dir.empty() ? default_config(c) : config_dir + "/" + c + ".yaml");
  };
  LockstepConfig cfg;
  cfg.planner = planner_config(file("path_generator"), sc, overrides);
  cfg.selector = selector_config(file("setpoint_selector"), overrides);
  cfg.controller = controller_config(file("position_controller"), sc, overrides);
  cfg.sim = sim_config(file("uav_sim"), sc, overrides);
  cfg.op = operator_config(file("operator_sim"), sc, profile, overrides);
  cfg.parameter_handler = parameter_handler_config(file("parameter_handler"), sc, overrides);
  cfg.feedback = feedback_config(file("feedback_generator"), overrides);
  cfg.task_manager = task_manager_config(file("task_manager"), overrides);
  cfg.operator_absent = profile == "absent";
  cfg.timeout = sc.trial_timeout_s;
  return cfg;
}

namespace {
// mission_monitor's options in lockstep, for one UAV or one of a fleet.
nodes::MissionMonitorNode::Options monitor_options(const LockstepConfig& cfg, bool scenario_targets,
                                                   const std::string& uav) {
  nodes::MissionMonitorNode::Options mo;
  mo.scenario_targets = scenario_targets;
  mo.absent = cfg.operator_absent;
  mo.trial_timeout = cfg.timeout;
  mo.run_to_timeout = cfg.run_to_timeout;
  mo.progress = false;
  mo.uav = uav;
  return mo;
}
}  // namespace

LockstepRunner::LockstepRunner(const Scenario& sc, LockstepConfig cfg) : sc_(sc), cfg_(std::move(cfg)) {}

TrialVerdict LockstepRunner::run_trial(int k, uint64_t seed) {
  const TrialPlan plan = make_trial_plan(sc_, 2, seed * 1000003ull + static_cast<uint64_t>(k));
  Eigen::Vector3d start = plan.start;
  core::Vec2 target = plan.targets[0];
  if (k % 2 == 1) {
    start.head<2>() = plan.targets[0];
    target = plan.targets[1];
  }
  return run(start, target, seed * 7919ull + static_cast<uint64_t>(k));
}

std::vector<TrialVerdict> LockstepRunner::run_plan(int trials, uint64_t seed) {
  // One system for the whole series, as run_scenario.sh runs it: the same nodes fly every
  // trial, so the operator's memory, the r_s level, the model's random stream and the UAV's
  // position carry over from one trial to the next exactly as they do in the live processes.
  return run_series(make_trial_plan(sc_, trials, seed), seed * 7919ull + 17ull, trials <= 1);
}

TrialVerdict LockstepRunner::run(const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed,
                                 bool scenario_targets) {
  TrialPlan plan;
  plan.start = start;
  plan.targets = {target};
  return run_series(plan, seed, scenario_targets).front();
}

std::vector<TrialVerdict> LockstepRunner::run_series(const TrialPlan& plan, uint64_t seed, bool scenario_targets) {
  namespace N = bilateral::nodes;
  namespace T = bilateral::dds::topics;  // for the trace only: the nodes declare their own ports
  const LockstepConfig& cfg = cfg_;
  N::LockstepBus bus(cfg.hop_latency);
  const N::Stamper stamp = N::stamp_from_seconds;

  // Every node bound from its port declaration, in the order the subscriptions were always
  // made (events of one instant are delivered in subscription order), with small distinct tick
  // phases: processes never tick at the same instant.
  N::LockstepBinder binder(bus);
  TrialNodes make{sc_, cfg, plan, seed, -1, 0.0, stamp};
  auto& uav = binder.bind<N::UavSimNode>([&](N::UavSimNode::Outputs o) { return make.uav_sim(o); }, 0.0);
  binder.bind<N::PathGeneratorNode>([&](N::PathGeneratorNode::Outputs o) { return make.path_generator(o); });
  binder.bind<N::SetpointSelectorNode>([&](N::SetpointSelectorNode::Outputs o) { return make.setpoint_selector(o); },
                                       0.0011);
  binder.bind<N::PositionControllerNode>(
      [&](N::PositionControllerNode::Outputs o) { return make.position_controller(o); }, 0.0023);
  binder.bind<N::ParameterHandlerNode>([&](N::ParameterHandlerNode::Outputs o) { return make.parameter_handler(o); });
  binder.bind<N::FeedbackGeneratorNode>([&](N::FeedbackGeneratorNode::Outputs o) { return make.feedback_generator(o); },
                                        0.0031);
  binder.bind<N::TaskManagerNode>([&](N::TaskManagerNode::Outputs o) { return make.task_manager(o); });
  binder.bind<N::OperatorSimNode>([&](N::OperatorSimNode::Outputs o) { return make.operator_sim(o); }, 0.0043);
  const N::MissionMonitorNode::Options mo = monitor_options(cfg, scenario_targets, "/");
  auto& monitor = binder.bind<N::MissionMonitorNode>(
      [&](N::MissionMonitorNode::Outputs) { return std::make_unique<N::MissionMonitorNode>(sc_, plan, mo, 0.0); },
      0.0057);
  if (cfg.trace) {
    std::ostream& tr = *cfg.trace;
    bus.subscribe(T::kWarning, [&tr](const auto& w, double t) {
      tr << "t=" << t << " warning " << int(w.code()) << (w.active() ? " on" : " off") << " (" << w.source() << ")\n";
    });
    bus.subscribe(T::kSafetyDistance, [&tr](const auto& s, double t) {
      tr << "t=" << t << " r_s=" << s.r_s() << " level " << int(s.level()) << "\n";
    });
    bus.subscribe(T::kTarget, [&tr](const auto& p, double t) {
      tr << "t=" << t << " target (" << p.point().x() << ", " << p.point().y() << ")\n";
    });
  }
  // Start-up as the launch script runs it (the latched map and r_s), then every node's ticks.
  binder.start();
  // The target appears after the operator's start delay; the trial's own timeout runs from
  // there. The bound is a guard against a monitor that never ends.
  const double limit = cfg.op.start_delay + 1.0 + static_cast<double>(plan.targets.size()) * (cfg.timeout + 10.0);
  using Status = N::MissionMonitorNode::Status;
  bus.run_until(limit, [&] { return monitor.status() != Status::Running; });
  if (monitor.status() == Status::Running) monitor.abort(bus.now());
  std::vector<TrialVerdict> out = monitor.verdicts();
  for (auto& v : out)
    if (v.collided()) v.impact_speed = uav.model().impact_speed();  // a crash ends the series: one at most
  return out;
}

std::vector<TrialVerdict> LockstepRunner::run_fleet_trial(int k, uint64_t seed, int uavs) {
  const uint64_t trial_seed = seed * 1000003ull + static_cast<uint64_t>(k);
  if (cfg_.trace) *cfg_.trace << "fleet trial " << k << " (" << uavs << " UAVs)\n";
  return run_fleet(fleet_trial_plans(sc_, uavs, trial_seed, k % 2 == 0), seed * 7919ull + static_cast<uint64_t>(k));
}

std::vector<TrialVerdict> LockstepRunner::run_fleet(const std::vector<TrialPlan>& plans, uint64_t seed) {
  namespace N = bilateral::nodes;
  const LockstepConfig& cfg = cfg_;
  N::LockstepBus bus(cfg.hop_latency);
  Scenario room = sc_;  // every UAV in the one room
  if (room.room.empty()) room.room = sc_.name;
  struct Uav {
    std::unique_ptr<N::LockstepBinder> binder;
    N::UavSimNode* sim = nullptr;
    N::MissionMonitorNode* monitor = nullptr;
  };
  std::vector<Uav> fleet(plans.size());
  for (std::size_t u = 0; u < plans.size(); ++u) {
    const std::string ns = "/uav" + std::to_string(u + 1);
    // Each UAV's processes tick at phases of their own, as separate processes do.
    const double shift = 0.00013 * static_cast<double>(u);
    Uav& f = fleet[u];
    f.binder = std::make_unique<N::LockstepBinder>(bus, ns);
    N::LockstepBinder& b = *f.binder;
    TrialNodes make{room, cfg, plans[u], seed * 31ull + u, -1, 0.0, N::stamp_from_seconds, ns};
    f.sim = &b.bind<N::UavSimNode>([&](N::UavSimNode::Outputs o) { return make.uav_sim(o); }, shift);
    b.bind<N::PathGeneratorNode>([&](N::PathGeneratorNode::Outputs o) { return make.path_generator(o); });
    b.bind<N::SetpointSelectorNode>([&](N::SetpointSelectorNode::Outputs o) { return make.setpoint_selector(o); },
                                    0.0011 + shift);
    b.bind<N::PositionControllerNode>([&](N::PositionControllerNode::Outputs o) { return make.position_controller(o); },
                                      0.0023 + shift);
    b.bind<N::ParameterHandlerNode>([&](N::ParameterHandlerNode::Outputs o) { return make.parameter_handler(o); });
    b.bind<N::FeedbackGeneratorNode>([&](N::FeedbackGeneratorNode::Outputs o) { return make.feedback_generator(o); },
                                     0.0031 + shift);
    b.bind<N::TaskManagerNode>([&](N::TaskManagerNode::Outputs o) { return make.task_manager(o); });
    b.bind<N::OperatorSimNode>([&](N::OperatorSimNode::Outputs o) { return make.operator_sim(o); }, 0.0043 + shift);
    const N::MissionMonitorNode::Options mo = monitor_options(cfg, false, ns);
    const TrialPlan& plan = plans[u];
    f.monitor = &b.bind<N::MissionMonitorNode>(
        [&](N::MissionMonitorNode::Outputs) { return std::make_unique<N::MissionMonitorNode>(room, plan, mo, 0.0); },
        0.0057 + shift);
  }
  if (cfg.trace) {  // as for one UAV, each line naming its UAV (the fleet's lines interleave)
    namespace T = bilateral::dds::topics;
    std::ostream& tr = *cfg.trace;
    for (std::size_t u = 0; u < plans.size(); ++u) {
      const std::string ns = "/uav" + std::to_string(u + 1);
      bus.subscribe<bilateral_msgs::msg::Warning>(ns + T::kWarning.name, [&tr, ns](const auto& w, double t) {
        tr << ns << " t=" << t << " warning " << int(w.code()) << (w.active() ? " on" : " off") << " (" << w.source()
           << ": " << w.text() << ")\n";
      });
      bus.subscribe<bilateral_msgs::msg::SafetyDistance>(
          ns + T::kSafetyDistance.name, [&tr, ns](const auto& r, double t) {
            tr << ns << " t=" << t << " r_s=" << r.r_s() << " level " << int(r.level()) << "\n";
          });
      bus.subscribe<geometry_msgs::msg::PointStamped>(ns + T::kTarget.name, [&tr, ns](const auto& p, double t) {
        tr << ns << " t=" << t << " target (" << p.point().x() << ", " << p.point().y() << ")\n";
      });
    }
  }
  for (auto& f : fleet) f.binder->start();
  using Status = N::MissionMonitorNode::Status;
  auto running = [&] {
    for (const auto& f : fleet)
      if (f.monitor->status() == Status::Running) return true;
    return false;
  };
  bus.run_until(cfg.op.start_delay + 1.0 + cfg.timeout + 10.0, [&] { return !running(); });
  std::vector<TrialVerdict> out;
  for (auto& f : fleet) {
    if (f.monitor->status() == Status::Running) f.monitor->abort(bus.now());
    TrialVerdict v = f.monitor->verdicts().front();
    if (v.collided() && !v.uav_contact) v.impact_speed = f.sim->model().impact_speed();
    out.push_back(v);
  }
  return out;
}

bool passed(const Scenario& sc, const TrialVerdict& v) {
  if (v.outcome == Outcome::Reached) return true;
  for (const auto& reg : sc.regions) {
    const bool has_target = v.target.x() >= reg.min.x() && v.target.x() <= reg.max.x() && v.target.y() >= reg.min.y() &&
                            v.target.y() <= reg.max.y();
    if (has_target) {
      return v.end.x() >= reg.min.x() - 0.5 && v.end.x() <= reg.max.x() + 0.5 && v.end.y() >= reg.min.y() - 0.5 &&
             v.end.y() <= reg.max.y() + 0.5;
    }
  }
  return false;
}

}  // namespace bilateral::app

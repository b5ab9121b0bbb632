#include "bilateral_app/lockstep.hpp"

#include <cmath>

#include "bilateral_app/component.hpp"
#include "bilateral_core/operator_logic.hpp"

namespace bilateral::app {

LockstepConfig load_lockstep_config(const Scenario& sc, const std::string& config_dir, const std::string& profile) {
  auto file = [&](const std::string& c) {
    return io::YamlDoc::load(config_dir.empty() ? default_config(c) : config_dir + "/" + c + ".yaml");
  };
  LockstepConfig cfg;
  cfg.planner = planner_config(file("path_generator"), sc);
  cfg.selector = selector_config(file("setpoint_selector")).params;
  cfg.controller = controller_config(file("position_controller")).params;
  cfg.model = sim_config(file("uav_sim"), sc).model;
  cfg.op = operator_config(file("operator_sim"), sc, profile).params;
  cfg.operator_absent = profile == "absent";
  cfg.timeout = sc.trial_timeout_s;
  return cfg;
}

LockstepRunner::LockstepRunner(const Scenario& sc, LockstepConfig cfg)
    : sc_(sc), cfg_(std::move(cfg)), grid_(make_weight_grid(sc, cfg_.planner, sc.r_o)), analyser_(sc) {}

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

TrialVerdict LockstepRunner::run(const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed) {
  const LockstepConfig& cfg = cfg_;
  core::AStarPlanner planner(grid_);
  core::QuadrotorModel model(cfg.model, seed);
  model.reset(start);
  core::ParameterHandlerParams php;
  php.r_i = sc_.r_i;
  php.r_o = sc_.r_o;
  php.levels = sc_.levels;
  core::ParameterHandler ph(php);
  core::SetpointSelector sel(sc_.map, cfg.selector, ph.r_s(), core::RsLimits{sc_.r_i, sc_.r_o});
  core::PositionController pc(cfg.controller);
  core::HapticSchedulerParams hsp;
  hsp.period = cfg.haptic_period;
  core::HapticScheduler haptic(hsp);
  core::SimulatedOperatorParams opp = cfg.op;
  opp.top_level = sc_.levels - 1;
  opp.clear_distance = sc_.r_o + 0.05;
  core::SimulatedOperator op(opp);
  RefereeParams rp = RefereeParams::from(sc_, cfg.timeout);
  rp.run_to_timeout = cfg.run_to_timeout;
  TrialReferee referee(sc_, rp);

  const core::Vec2 start2 = start.head<2>();
  const TargetAnalysis analysis = analyser_.analyse(start2, target);
  referee.begin(0.0, start2, target, analysis, expected_outcome(sc_, false, analysis, cfg.operator_absent, analyser_));
  referee.on_r_s(ph.r_s());
  const auto plan = planner.plan(start2, target, cfg.planner.astar);
  sel.set_path(plan.points, 0.0);
  const int substeps = std::max(1, static_cast<int>(std::lround(cfg.control_dt / cfg.physics_dt)));
  const double dt = cfg.control_dt / substeps;
  core::TwistCommand cmd;
  bool crash_reported = false;
  int interventions_seen = 0;
  double t = 0;
  for (int step = 0; !referee.finished(); ++step) {
    t = step * cfg.control_dt;
    const core::Vec2 x_c = model.state().position.head<2>();
    referee.on_state(t, x_c, model.state().velocity.head<2>().norm());
    referee.tick(t);
    if (referee.finished()) break;
    const core::SetpointOutput o = sel.update(x_c, t);
    for (const auto& e : sel.take_events()) {
      if (cfg.trace)
        *cfg.trace << "t=" << t << " event " << static_cast<int>(e.type) << " at " << e.position.transpose()
                   << " r_s=" << sel.r_s() << "\n";
      if (e.type == core::SelectorEventType::HelpRequested) {
        referee.on_help(t, true);
        haptic.on_warning(1, true, t);
      } else if (e.type == core::SelectorEventType::HelpCleared || e.type == core::SelectorEventType::TargetReached) {
        if (e.type == core::SelectorEventType::HelpCleared) referee.on_help(t, false);
        haptic.on_warning(1, false, t);
      }
    }
    for (const auto& cue : haptic.tick(t)) {
      if (cue.warning_code == 1) op.on_help_cue(t);
    }
    const core::OperatorInputs in = op.update(t, x_c, o.x_p, o.d_obs, ph.level());
    bool changed = false;
    for (core::Pose g : in.gesture_events) changed = ph.on_myo(g, in.roll) || changed;
    changed = ph.on_myo(in.pose, in.roll) || changed;
    if (changed) {
      sel.set_r_s(ph.r_s(), t);
      referee.on_r_s(ph.r_s());
    }
    for (; interventions_seen < op.interventions(); ++interventions_seen) referee.on_intervention();
    if (changed && cfg.trace) *cfg.trace << "t=" << t << " r_s=" << ph.r_s() << " level " << ph.level() << "\n";
    if (cfg.trace && std::fmod(t + 1e-9, 1.0) < cfg.control_dt) {
      *cfg.trace << "t=" << t << " x_c=" << x_c.transpose() << " x_p=" << o.x_p.transpose() << " d_obs=" << o.d_obs
                 << " blocked=" << o.blocked << "\n";
    }
    cmd = pc.compute(o.x_sp, model.state());
    for (int k = 0; k < substeps; ++k) model.step(cmd, dt, &sc_.map);
    if (model.crashed() && !crash_reported) {  // what uav_sim reports on /uav/warning
      crash_reported = true;
      referee.on_collision_report(t + cfg.control_dt, model.impact_position(), model.impact_speed());
    }
  }
  TrialVerdict v = referee.verdict();
  v.impact_speed = model.impact_speed();
  return v;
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

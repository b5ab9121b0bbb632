#include "bilateral_app/lockstep.hpp"

#include <cmath>

#include "bilateral_core/operator_logic.hpp"

namespace bilateral::app {

TrialResult run_lockstep_trial(const Scenario& sc, const core::WeightGrid& grid, const LockstepConfig& cfg,
                               const Eigen::Vector3d& start, const core::Vec2& target, uint64_t seed) {
  TrialResult r;
  core::AStarPlanner planner(grid);
  core::QuadrotorModel model(cfg.model, seed);
  model.reset(start);
  core::ParameterHandlerParams php;
  php.r_i = sc.r_i;
  php.r_o = sc.r_o;
  php.levels = sc.levels;
  core::ParameterHandler ph(php);
  core::SetpointSelector sel(sc.map, cfg.selector, ph.r_s());
  core::PositionController pc(cfg.controller);
  core::HapticSchedulerParams hsp;
  hsp.period = cfg.haptic_period;
  core::HapticScheduler haptic(hsp);
  core::SimulatedOperatorParams opp = cfg.op;
  opp.top_level = sc.levels - 1;
  opp.clear_distance = sc.r_o + 0.05;
  core::SimulatedOperator op(opp);

  const auto plan = planner.plan(core::Vec2(start.head<2>()), target, cfg.astar);
  sel.set_path(plan.points, 0.0);
  const int substeps = std::max(1, static_cast<int>(std::lround(cfg.control_dt / cfg.physics_dt)));
  const double dt = cfg.control_dt / substeps;
  core::TwistCommand cmd;
  for (double t = 0; t < cfg.timeout; t += cfg.control_dt) {
    const core::Vec2 x_c = model.state().position.head<2>();
    const core::SetpointOutput o = sel.update(x_c, t);
    for (const auto& e : sel.take_events()) {
      if (cfg.trace) *cfg.trace << "t=" << t << " event " << static_cast<int>(e.type) << " at " << e.position.transpose() << " r_s=" << sel.r_s() << "\n";
      if (e.type == core::SelectorEventType::HelpRequested) {
        ++r.help_requests;
        haptic.on_warning(1, true, t);
      } else if (e.type == core::SelectorEventType::HelpCleared || e.type == core::SelectorEventType::TargetReached) {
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
    if (changed) sel.set_r_s(ph.r_s(), t);
    if (changed && cfg.trace) *cfg.trace << "t=" << t << " r_s=" << ph.r_s() << " level " << ph.level() << "\n";
    if (cfg.trace && std::fmod(t + 1e-9, 1.0) < cfg.control_dt) {
      *cfg.trace << "t=" << t << " x_c=" << x_c.transpose() << " x_p=" << o.x_p.transpose() << " d_obs=" << o.d_obs
                 << " blocked=" << o.blocked << "\n";
    }
    r.max_incursion = std::max(r.max_incursion, sel.r_s() - o.d_obs);
    cmd = pc.compute(o.x_sp, model.state());
    for (int k = 0; k < substeps; ++k) model.step(cmd, dt, &sc.map);
    const core::Vec2 now = model.state().position.head<2>();
    if ((now - target).norm() < cfg.reach_tolerance) {
      r.reached = true;
      r.time_to_target = t + cfg.control_dt;
      break;
    }
  }
  // A passage: the UAV ended in the trial region of its target (the other side of the walls).
  const core::Vec2 end = model.state().position.head<2>();
  r.passed = r.reached;
  for (const auto& reg : sc.regions) {
    const bool has_target = target.x() >= reg.min.x() && target.x() <= reg.max.x() && target.y() >= reg.min.y() &&
                            target.y() <= reg.max.y();
    if (has_target) {
      r.passed = end.x() >= reg.min.x() - 0.5 && end.x() <= reg.max.x() + 0.5 && end.y() >= reg.min.y() - 0.5 &&
                 end.y() <= reg.max.y() + 0.5;
    }
  }
  r.collisions = model.collision_count();
  r.interventions = op.interventions();
  r.min_clearance = model.min_clearance();
  return r;
}

}  // namespace bilateral::app

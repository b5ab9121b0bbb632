// The referee of one trial, DDS-free with injected time, shared by mission_monitor (live) and
// the lockstep Monte Carlo runner: the verdict is measured from the state against the map,
// never taken from a component's claim.
//   collided  : the UAV's disc touched an obstacle (core::touches: the model's definition,
//               in any state sample, also before the trial began), or it touched another
//               UAV's disc (a fleet: the separation measured from both states), or the
//               simulator reported a crash (its impact speed recorded, also when the state came first);
//   reached   : within reach_tolerance of the original target, without contact;
//   redefined : the map says the target is unreachable, and the UAV came to rest within
//               reach_tolerance of the redefined target;
//   blocked   : at the timeout, no progress towards the goal in the last blocked_time (never
//               closer by progress_distance than it came before), in front of a passage that exists at r_i but not
//               at r_o (the map's analysis): measured from the flight, whether or not a help
//               request is active (help requests and interventions are counted beside it);
//   timed_out : none of these at the timeout.
#pragma once
#include <deque>
#include <limits>
#include <utility>

#include "bilateral_app/scenario.hpp"
#include "bilateral_app/target_analysis.hpp"

namespace bilateral::app {

struct RefereeParams {
  double reach_tolerance = 0.15;   // m (the scenario's)
  double uav_radius = 0.26;        // m (the scenario's)
  double timeout = 60;             // s per trial
  double rest_speed = 0.15;        // m/s: below this at the redefined target it has arrived
  double progress_distance = 0.2;  // m: closer to the goal by this is progress (hover drift is not) ...
  double blocked_time = 2.0;       // s: ... and none for this long at the timeout is blocked
  // Judge until the timeout: an arrival (reached, redefined) is noted, but the trial goes on
  // and a later contact still makes it collided; the UAV must hold its goal (Monte Carlo --hold).
  bool run_to_timeout = false;
  static RefereeParams from(const Scenario& sc, double timeout = -1);
};

struct TrialVerdict {
  Outcome outcome = Outcome::NotRun;
  Outcome expected = Outcome::Reached;
  core::Vec2 start{0, 0}, target{0, 0}, goal{0, 0};  // goal: target or its redefinition
  core::Vec2 end{0, 0};                              // where the UAV was when the trial ended
  double t_start = 0, t_end = 0;
  int help_requests = 0;
  int interventions = 0;
  bool crash_reported = false;                                     // the simulator's own report
  double impact_speed = 0;                                         // m/s, from the simulator's report (0 if none)
  double min_clearance = std::numeric_limits<double>::infinity();  // min d_obs(x_c)
  double max_incursion = 0;  // max (r_s - d_obs(x_c)): the deepest breach of the r_s band
  // A fleet: the least gap between this UAV's disc and another's (infinity: none seen), and
  // whether they touched.
  double min_separation = std::numeric_limits<double>::infinity();
  bool uav_contact = false;
  bool as_expected() const { return outcome == expected; }
  bool collided() const { return outcome == Outcome::Collided; }
  double time_to_goal() const { return t_end - t_start; }
};

class TrialReferee {
 public:
  explicit TrialReferee(const Scenario& sc, RefereeParams p);

  /// A new trial from the UAV's current position. `analysis` and `expected` come from a
  /// TargetAnalyser (the map), not from the components.
  void begin(double t, const core::Vec2& start, const core::Vec2& target, const TargetAnalysis& analysis,
             Outcome expected);
  /// Every state sample, also between trials (contacts then count for the next trial).
  void on_state(double t, const core::Vec2& x_c, double speed);
  void on_collision_report(double t, const core::Vec2& where, double impact_speed);
  /// The gap between this UAV's disc and another UAV's (centre distance minus both radii), from
  /// the two states: below the contact tolerance, they touched (a crash, as a wall's).
  void on_separation(double t, double gap);
  void on_help(double t, bool active);
  void on_intervention() { ++v_.interventions; }
  void on_r_s(double r_s) { r_s_ = r_s; }
  /// Ends the trial at its timeout.
  void tick(double t);
  /// Ends a trial in progress now (the run was interrupted): timed_out, or collided.
  void abort(double t);
  /// The run was stopped from outside (Ctrl-C) during the trial: interrupted, not timed out.
  void interrupt(double t);

  bool active() const { return active_; }
  bool finished() const { return finished_; }
  const TrialVerdict& verdict() const { return v_; }

 private:
  void finish(double t, Outcome o);
  const Scenario& sc_;
  RefereeParams p_;
  TrialVerdict v_;
  bool target_unreachable_ = false;
  Outcome arrived_ = Outcome::NotRun;  // run_to_timeout: the arrival noted so far
  double arrived_t_ = 0;
  bool active_ = false, finished_ = false;
  bool contact_pending_ = false;  // a contact before begin()
  double r_s_;
  core::Vec2 last_{0, 0};
  bool needs_passage_ = false;  // reachable at r_i, not at r_o: the help a blocked UAV waits for
  // Distance to the goal: the closest before the last blocked_time, and the samples within it.
  double closest_before_window_ = 0;
  std::deque<std::pair<double, double>> window_;  // (t, distance to the goal)
};

}  // namespace bilateral::app

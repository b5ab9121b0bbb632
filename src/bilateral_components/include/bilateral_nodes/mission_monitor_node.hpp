// mission_monitor's behaviour: the experiment's referee over the topics. Each trial begins when
// /uav/target names the plan's next target and is judged by the TrialReferee from every state
// sample against the map and from uav_sim's reliable crash reports (impact speed in
// Warning.value), against what it should end as (the scenario's `expect`, or derived from the
// map; an absent operator implies `blocked` where the target needs help). After the last
// arrival the run still waits (at most 3 s) for the executor's own TARGET_REACHED, so a
// recording holds it. A crash ends the run. A fleet: the other UAVs' positions (/fleet/position)
// against this UAV's state, in both orders of arrival: their discs touching is a crash.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bilateral_app/scenario.hpp"
#include "bilateral_app/target_analysis.hpp"
#include "bilateral_app/trial_referee.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class MissionMonitorNode {
 public:
  static constexpr const char* kName = "mission_monitor";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.input(topics::kTarget, &MissionMonitorNode::on_target);
    b.input(topics::kState, &MissionMonitorNode::on_state);
    b.input(topics::kWarning, &MissionMonitorNode::on_warning);
    b.input(topics::kGesture, &MissionMonitorNode::on_gesture);
    b.input(topics::kSafetyDistance, &MissionMonitorNode::on_safety_distance);
    b.input(topics::kFleetPosition, &MissionMonitorNode::on_fleet_position);
    b.tick(&MissionMonitorNode::tick);
  }
  enum class Status { Running, Done, NoStart };
  struct Outputs {};  // it publishes nothing: its verdicts go to stdout and files
  struct Options {
    bool scenario_targets = true;  // the scenario's own targets (its `expect`), not random trials
    bool absent = false;           // the operator profile is "absent"
    double trial_timeout = -1;     // < 0: the scenario's
    double start_timeout = 20;     // for the first target
    bool run_to_timeout = false;
    bool progress = true;   // progress lines on stderr
    std::string uav = "/";  // this UAV's name on /fleet/position (its namespace)
  };
  MissionMonitorNode(const app::Scenario& sc, app::TrialPlan plan, Options o, double start_t);

  void on_target(const geometry_msgs::msg::PointStamped& tp, double t);
  void on_state(const nav_msgs::msg::Odometry& o, double t);
  void on_warning(const bilateral_msgs::msg::Warning& w, double t);
  void on_gesture(const bilateral_msgs::msg::Gesture& g, double t);
  void on_safety_distance(const bilateral_msgs::msg::SafetyDistance& s, double t);
  void on_fleet_position(const bilateral_msgs::msg::FleetPosition& p, double t);
  /// Judges; Done once every trial has its verdict (or a crash ended the run). Once it is not
  /// Running, the status stays.
  Status tick(double t) {
    if (status_ == Status::Running) status_ = judge(t);
    return status_;
  }
  /// mission_monitor's 20 ms loop.
  double tick_period() const { return 0.02; }
  Status status() const { return status_; }
  /// Ends a trial in progress now as timed out (a run bounded from outside).
  void abort(double t);
  /// Ends a trial in progress now as interrupted (Ctrl-C, SIGTERM): the verdict says so.
  void interrupt(double t);

  const std::vector<app::TrialVerdict>& verdicts() const { return verdicts_; }
  const app::TrialReferee& referee() const { return referee_; }

 private:
  Status judge(double t);
  const app::Scenario& sc_;
  const app::TrialPlan plan_;
  const Options o_;
  app::TargetAnalyser analyser_;
  app::TrialReferee referee_;
  std::vector<app::TrialVerdict> verdicts_;
  Status status_ = Status::Running;
  int current_ = -1, judged_ = -1;
  int selector_reached_ = 0, settle_from_ = 0;  // the executor's TARGET_REACHED warnings
  std::optional<core::Vec2> x_c_;
  double x_c_t_ = -1e9;
  struct OtherUav {
    core::Vec2 at;
    double radius, t;
  };
  std::map<std::string, OtherUav> others_;
  void judge_separation(const OtherUav& o, double t);
  double r_s_;
  double t0_, last_progress_ = 0, settle_until_ = -1, report_wait_until_ = -1;
};

}  // namespace bilateral::nodes

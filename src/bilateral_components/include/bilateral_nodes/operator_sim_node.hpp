// operator_sim's behaviour: a simulated supervisor. It sets the trial plan's targets one after
// the other through the topics a real operator produces (hand position + fingers-spread, or a
// click), the next once the executor reports TARGET_REACHED; it answers a help cue after its
// reaction time by lowering r_s one level at a time with Myo gestures (hold a fist, roll the
// arm) and raises r_s again once the UAV is through (core::SimulatedOperator). tick() is one
// hand sample (hand_rate_hz); the Myo state goes out at myo_rate_hz, as the real Myo streamer
// is polled. In device mode the shell serves the emulated devices from hand(), pose() and
// roll() instead, and a fingers-spread is held 0.35 s so a 10 Hz poll sees it. A selection that
// no /uav/target confirms within confirm_timeout is made again, as a person repeats a gesture the
// system did not take up (an event written before its readers were discovered is lost: a slow
// discovery, e.g. a Discovery Server with a fleet, would otherwise starve the run).
#pragma once
#include <memory>
#include <optional>

#include "bilateral_app/params.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_core/simulated_operator.hpp"
#include "bilateral_nodes/attention.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class OperatorSimNode {
 public:
  static constexpr const char* kName = "operator_sim";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kSelectTarget, &Outputs::click);
    b.output(topics::kRightHand, &Outputs::hand);
    b.output(topics::kMyo, &Outputs::myo);
    b.output(topics::kGesture, &Outputs::gesture);
    b.input(topics::kSetpoint, &OperatorSimNode::on_setpoint);
    b.input(topics::kSafetyDistance, &OperatorSimNode::on_safety_distance);
    b.input(topics::kHaptic, &OperatorSimNode::on_haptic);
    b.input(topics::kWarning, &OperatorSimNode::on_warning);
    b.input(topics::kTarget, &OperatorSimNode::on_target);
    b.input(topics::kSupervised, &OperatorSimNode::on_supervised);
    b.tick(&OperatorSimNode::tick);
  }
  struct Outputs {
    Output<geometry_msgs::msg::PointStamped> click;  // /operator/select_target
    Output<geometry_msgs::msg::PointStamped> hand;   // /operator/right_hand (not in device mode)
    Output<bilateral_msgs::msg::MyoState> myo;       // /operator/myo (not in device mode)
    Output<bilateral_msgs::msg::Gesture> gesture;    // /operator/gesture (not in device mode)
  };
  /// start_t: when the start delay begins; kStartAtFirstTick: at its first tick (the live shell:
  /// the process may take a while between its start and its first decision cycle).
  OperatorSimNode(const app::Scenario& sc, const app::OperatorConfig& cfg, app::TrialPlan plan, bool devices,
                  Outputs out, Stamper stamp, double start_t);
  static constexpr double kStartAtFirstTick = -1e300;

  void on_setpoint(const bilateral_msgs::msg::Setpoint& s, double t);
  void on_safety_distance(const bilateral_msgs::msg::SafetyDistance& r, double t);
  void on_haptic(const bilateral_msgs::msg::HapticCue& c, double t);
  void on_warning(const bilateral_msgs::msg::Warning& w, double t);
  /// The task manager's target: the last selection was taken up.
  void on_target(const geometry_msgs::msg::PointStamped& target, double t);
  /// A fleet's operator station says which UAV its devices serve (operator_sim --fleet
  /// --devices: the supervisor acts for a UAV only once the station supervises it).
  void on_supervised(const bilateral_msgs::msg::SupervisedUav& s) { station_uav_ = s.uav(); }
  /// The namespace the station supervises ("" before it said).
  const std::string& station_uav() const { return station_uav_; }
  void tick(double t);
  /// One of a fleet served by one supervisor: this node acts only while `attention` serves
  /// `uav` (operator_sim --fleet); without it, always.
  void share_attention(std::shared_ptr<Attention> attention, int uav, std::string name) {
    attention_ = std::move(attention);
    uav_ = uav;
    who_ = name + ": ";
  }
  double tick_period() const { return 1.0 / cfg_.hand_rate_hz; }

  const core::Vec2& hand() const { return hand_; }
  uint8_t pose() const { return pose_; }
  int roll() const { return roll_; }
  int interventions() const { return sim_->interventions(); }
  std::size_t targets_set() const { return next_target_; }
  /// Selections made again because no /uav/target confirmed them within confirm_timeout.
  int reselections() const { return reselections_; }
  /// Seconds from the first decision cycle to the first /uav/target (-1: none yet): the start
  /// delay, the selection, and how long discovery kept the operator's events from their readers.
  double first_target_after() const { return first_target_t_ < 0 ? -1.0 : first_target_t_ - first_tick_t_; }

 private:
  void set_pose(uint8_t new_pose, double t);
  const app::Scenario& sc_;
  const app::OperatorConfig cfg_;
  const app::TrialPlan plan_;
  const bool devices_;
  Outputs out_;
  Stamper stamp_;
  std::unique_ptr<core::SimulatedOperator> sim_;
  // What the operator sees (GUI) and feels (armband).
  std::optional<core::Vec2> x_c_, x_p_;
  int level_;
  bool reached_ = false;
  uint8_t pose_;
  int roll_ = 9;
  uint32_t gesture_number_ = 0;
  std::size_t next_target_ = 0;
  double next_target_t_;
  double confirm_deadline_ = -1;  // >= 0: a selection waits for its /uav/target until then
  int reselections_ = 0;
  double first_tick_t_ = -1, first_target_t_ = -1;
  std::shared_ptr<Attention> attention_;
  int uav_ = 0;
  std::string who_;  // "uav2: " in the log of a fleet's supervisor
  std::string station_uav_;
  core::Vec2 hand_;
  double select_t_ = -1;   // fingers-spread pending at this time
  double release_t_ = -1;  // back to rest at this time
  double last_myo_t_ = -1e9;
};

}  // namespace bilateral::nodes

// feedback_generator's behaviour (paper VI): warnings whose code is in cue_codes -> periodic
// haptic cues on /operator/haptic from tick() (the haptic scheduler's pattern per code).
#pragma once
#include <cstdint>

#include "bilateral_app/params.hpp"
#include "bilateral_core/operator_logic.hpp"
#include "bilateral_nodes/node_io.hpp"
#include "bilateral_nodes/ports.hpp"

namespace bilateral::nodes {

class FeedbackGeneratorNode {
 public:
  static constexpr const char* kName = "feedback_generator";
  /// Its ports, the only place they are written (bilateral_nodes/ports.hpp).
  template <class B>
  static void declare_ports(B& b) {
    b.output(topics::kHaptic, &Outputs::cue);
    b.input(topics::kWarning, &FeedbackGeneratorNode::on_warning);
    b.tick(&FeedbackGeneratorNode::tick);
  }
  struct Outputs {
    Output<bilateral_msgs::msg::HapticCue> cue;
  };
  FeedbackGeneratorNode(const app::FeedbackConfig& cfg, Outputs out, Stamper stamp);

  void on_warning(const bilateral_msgs::msg::Warning& w, double t);
  void tick(double t);
  double tick_period() const { return 1.0 / cfg_.tick_hz; }
  uint32_t cues() const { return cue_number_; }

 private:
  const app::FeedbackConfig cfg_;
  Outputs out_;
  Stamper stamp_;
  core::HapticScheduler scheduler_;
  uint32_t cue_number_ = 0;
};

}  // namespace bilateral::nodes

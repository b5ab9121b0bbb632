#include "bilateral_nodes/feedback_generator_node.hpp"

#include <algorithm>

#include "bilateral_dds/log.hpp"

namespace bilateral::nodes {

FeedbackGeneratorNode::FeedbackGeneratorNode(const app::FeedbackConfig& cfg, Outputs out, Stamper stamp)
    : cfg_(cfg), out_(std::move(out)), stamp_(std::move(stamp)), scheduler_(cfg.params) {}

void FeedbackGeneratorNode::on_warning(const bilateral_msgs::msg::Warning& w, double t) {
  if (std::find(cfg_.cue_codes.begin(), cfg_.cue_codes.end(), w.code()) == cfg_.cue_codes.end()) return;
  scheduler_.on_warning(w.code(), w.active(), t);
}

void FeedbackGeneratorNode::tick(double t) {
  for (const auto& c : scheduler_.tick(t)) {
    bilateral_msgs::msg::HapticCue cue;
    cue.header().frame_id("map");
    cue.header().stamp(stamp_(t));
    cue.pattern(c.pattern);
    cue.intensity(c.intensity);
    cue.warning_code(c.warning_code);
    cue.cue_number(++cue_number_);
    out_.cue(cue);
    LOG_INFO("haptic cue " << cue_number_ << ": pattern " << int(c.pattern) << " for warning " << int(c.warning_code));
  }
}

}  // namespace bilateral::nodes

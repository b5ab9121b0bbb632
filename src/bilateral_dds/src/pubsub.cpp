#include "bilateral_dds/pubsub.hpp"

namespace bilateral::dds::detail {
namespace fdds = eprosima::fastdds::dds;

void WriterEvents::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) {
  c_.matched = static_cast<uint64_t>(s.current_count);
  LOG_DEBUG("writer '" << topic_ << "' matched " << s.current_count << " reader(s)");
}
void WriterEvents::on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus& s) {
  c_.deadline_missed = static_cast<uint64_t>(s.total_count);
  LOG_DEBUG("writer '" << topic_ << "' missed its offered deadline (" << s.total_count << ")");
}
void WriterEvents::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& s) {
  c_.incompatible_qos = static_cast<uint64_t>(s.total_count);
  c_.last_incompatible_policy = static_cast<int>(s.last_policy_id);
  LOG_WARN("writer '" << topic_ << "': a reader requested incompatible QoS (policy id " << s.last_policy_id << ", "
                      << s.total_count << " so far)");
}
void WriterEvents::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) {
  c_.liveliness_lost = static_cast<uint64_t>(s.total_count);
  LOG_WARN("writer '" << topic_ << "' lost liveliness (" << s.total_count << ")");
}

void ReaderEvents::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) {
  c_.matched = static_cast<uint64_t>(s.current_count);
  LOG_DEBUG("reader '" << topic_ << "' matched " << s.current_count << " writer(s)");
}
void ReaderEvents::on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus& s) {
  c_.deadline_missed = static_cast<uint64_t>(s.total_count);
  LOG_DEBUG("reader '" << topic_ << "' missed its requested deadline (" << s.total_count << ")");
  if (on_deadline_) on_deadline_();
}
void ReaderEvents::on_requested_incompatible_qos(fdds::DataReader*, const fdds::RequestedIncompatibleQosStatus& s) {
  c_.incompatible_qos = static_cast<uint64_t>(s.total_count);
  c_.last_incompatible_policy = static_cast<int>(s.last_policy_id);
  LOG_WARN("reader '" << topic_ << "': a writer offers incompatible QoS (policy id " << s.last_policy_id << ", "
                      << s.total_count << " so far)");
}
void ReaderEvents::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) {
  c_.liveliness_changed += 1;
  c_.alive_writers = static_cast<uint64_t>(s.alive_count);
  if (s.not_alive_count_change > 0) {
    LOG_WARN("reader '" << topic_ << "': a writer stopped asserting liveliness");
  }
}

}  // namespace bilateral::dds::detail

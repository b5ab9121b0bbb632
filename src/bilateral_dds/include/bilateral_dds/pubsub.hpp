// Typed publisher and subscriber on a contract topic, with status events logged and counted.
// Modelled on the Fast DDS examples: one type, one writer or reader, nothing else.
#pragma once
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <memory>
#include <string>

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "bilateral_dds/log.hpp"
#include "bilateral_dds/node.hpp"
#include "bilateral_dds/topics.hpp"
#include "bilateral_dds/validate.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {

namespace detail {
/// Per-writer sequence numbers of received samples: a jump after a writer's first sample counts
/// the skipped numbers as lost (the first sample itself may legitimately be late: volatile
/// writers publish before matching, keep-last 1 transient-local history holds only the last).
class SequenceGaps {
 public:
  void on_sample(const eprosima::fastrtps::rtps::SampleIdentity& id, EndpointCounters& c) {
    const uint64_t seq = id.sequence_number().to64long();
    auto it = last_.find(id.writer_guid());
    if (it == last_.end()) {
      last_.emplace(id.writer_guid(), seq);
      ++c.writers_seen;
      return;
    }
    if (seq > it->second + 1) c.lost += seq - it->second - 1;
    if (seq > it->second) it->second = seq;
  }

 private:
  std::map<eprosima::fastrtps::rtps::GUID_t, uint64_t> last_;
};

class WriterEvents : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterEvents(std::string topic, EndpointCounters& c) : topic_(std::move(topic)), c_(c) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;

 private:
  std::string topic_;
  EndpointCounters& c_;
};

class ReaderEvents : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderEvents(std::string topic, EndpointCounters& c, std::function<void()> on_data)
      : topic_(std::move(topic)), c_(c), on_data_(std::move(on_data)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { on_data_(); }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void set_deadline_callback(std::function<void()> cb) { on_deadline_ = std::move(cb); }

 private:
  std::string topic_;
  EndpointCounters& c_;
  std::function<void()> on_data_;
  std::function<void()> on_deadline_;
};
}  // namespace detail

template <class T>
class Publisher {
 public:
  using PubSubType = typename bilateral_msgs_reflection::Reflect<T>::PubSubType;

  /// A topic of the contract (topics.hpp): the components' only way to publish.
  Publisher(Node& node, const Topic<T>& topic) : Publisher(node, topic.name, topic.qos) {}
  /// By name: for tools that handle topics outside the contract.
  Publisher(Node& node, const std::string& ros_topic, QosClass qos)
      : node_(node),
        ros_topic_(ros_topic),
        name_(node.dds_topic(ros_topic)),
        reliable_(is_reliable(qos)),
        events_(name_, counters_) {
    auto* topic = node.topic(ros_topic, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    writer_ = node.dds_publisher()->create_datawriter(topic, writer_qos(qos, node.options().timing), &events_);
    if (writer_ == nullptr)
      throw DdsSetupError("cannot create writer on '" + name_ + "'" +
                          (node.secured() ? " (DDS Security: this identity's permissions do not allow it)" : ""));
    node.add_entity(writer_->guid(), false);
  }
  /// A reliable writer waits (bounded by NodeOptions::ack_timeout) until its matched readers
  /// have acknowledged every sample, so a clean exit does not lose the last events.
  ~Publisher() {
    if (writer_ == nullptr) return;
    if (reliable_ && counters_.samples > 0 && counters_.matched > 0) {
      const auto ms = node_.options().ack_timeout.count();
      const eprosima::fastrtps::Duration_t timeout(static_cast<int32_t>(ms / 1000),
                                                   static_cast<uint32_t>((ms % 1000) * 1000000));
      if (writer_->wait_for_acknowledgments(timeout) != ReturnCode_t::RETCODE_OK) {
        counters_.unacknowledged = 1;
        LOG_WARN("writer '" << name_ << "': " << counters_.matched.load()
                            << " matched reader(s) did not acknowledge every sample within " << ms
                            << " ms (a reader may have stopped or be unreachable)");
      }
    }
    writer_->set_listener(nullptr);
    node_.remove_entity(writer_->guid());
    node_.dds_publisher()->delete_datawriter(writer_);
    EndpointRecord r;
    r.topic = ros_topic_;
    r.writer = true;
    r.reliable = reliable_;
    r.samples = counters_.samples;
    r.unacknowledged = counters_.unacknowledged;
    node_.record_endpoint(r);
  }
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;

  /// Publishes a sample; returns false (and logs) when DDS refuses it.
  bool publish(const T& sample) {
    T copy = sample;
    if (!writer_->write(&copy)) {
      LOG_WARN("write on '" << name_ << "' failed");
      return false;
    }
    ++counters_.samples;
    return true;
  }
  const EndpointCounters& counters() const { return counters_; }
  const std::string& dds_name() const { return name_; }
  eprosima::fastdds::dds::DataWriter* writer() const { return writer_; }

 private:
  Node& node_;
  std::string ros_topic_;
  std::string name_;
  bool reliable_ = false;
  EndpointCounters counters_;
  detail::WriterEvents events_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <class T>
class Subscriber {
 public:
  using PubSubType = typename bilateral_msgs_reflection::Reflect<T>::PubSubType;
  using Callback = std::function<void(const T&)>;

  /// A topic of the contract (topics.hpp); callback runs on the DDS listener thread: keep it
  /// short and thread-safe.
  Subscriber(Node& node, const Topic<T>& topic, Callback callback)
      : Subscriber(node, topic.name, topic.qos, std::move(callback)) {}
  /// By name: for tools that handle topics outside the contract.
  Subscriber(Node& node, const std::string& ros_topic, QosClass qos, Callback callback)
      : node_(node),
        ros_topic_(ros_topic),
        name_(node.dds_topic(ros_topic)),
        reliable_(is_reliable(qos)),
        callback_(std::move(callback)),
        events_(name_, counters_, [this] { drain(); }) {
    auto* topic = node.topic(ros_topic, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
    reader_ = node.dds_subscriber()->create_datareader(topic, reader_qos(qos, node.options().timing), &events_);
    if (reader_ == nullptr)
      throw DdsSetupError("cannot create reader on '" + name_ + "'" +
                          (node.secured() ? " (DDS Security: this identity's permissions do not allow it)" : ""));
    node.add_entity(reader_->guid(), true);
  }
  ~Subscriber() {
    if (reader_ == nullptr) return;
    reader_->set_listener(nullptr);
    node_.remove_entity(reader_->guid());
    {
      std::lock_guard<std::mutex> lock(drain_mutex_);  // a drain in progress finishes first
      node_.dds_subscriber()->delete_datareader(reader_);
      reader_ = nullptr;
    }
    EndpointRecord r;
    r.topic = ros_topic_;
    r.reliable = reliable_;
    r.samples = counters_.samples;
    r.rejected = counters_.rejected;
    r.lost = counters_.lost;
    r.writers_seen = counters_.writers_seen;
    node_.record_endpoint(r);
  }
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;

  /// The DDS GUID of the writer of the sample being delivered: valid inside the callback only
  /// (to name a publisher, e.g. of a refused value, also a foreign one that names nobody).
  std::string current_writer() const {
    std::ostringstream os;
    os << current_writer_;
    return os.str();
  }
  /// The writer's sequence number of the sample being delivered (1 for its first sample): valid
  /// inside the callback only (the recorder stores it, so a replay knows what it missed).
  uint64_t current_sequence() const { return current_sequence_; }
  /// Called when the requested deadline is missed (e.g. state lost), on the listener thread.
  void on_deadline_missed(std::function<void()> cb) { events_.set_deadline_callback(std::move(cb)); }
  const EndpointCounters& counters() const { return counters_; }
  const std::string& dds_name() const { return name_; }
  eprosima::fastdds::dds::DataReader* reader() const { return reader_; }

 private:
  void drain() {
    std::lock_guard<std::mutex> lock(drain_mutex_);
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_ != nullptr && reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      sequence_.on_sample(info.sample_identity, counters_);
      const std::string bad = find_non_finite(sample);
      if (!bad.empty()) {
        ++counters_.rejected;
        LOG_WARN("rejected sample on '" << name_ << "': field '" << bad << "' is not finite ("
                                        << counters_.rejected.load() << " rejected so far)");
        continue;
      }
      ++counters_.samples;
      current_writer_ = info.sample_identity.writer_guid();
      current_sequence_ = info.sample_identity.sequence_number().to64long();
      callback_(sample);
    }
  }

  Node& node_;
  std::string ros_topic_;
  std::string name_;
  bool reliable_ = false;
  std::mutex drain_mutex_;
  detail::SequenceGaps sequence_;
  eprosima::fastrtps::rtps::GUID_t current_writer_;
  uint64_t current_sequence_ = 0;
  Callback callback_;
  EndpointCounters counters_;
  detail::ReaderEvents events_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace bilateral::dds

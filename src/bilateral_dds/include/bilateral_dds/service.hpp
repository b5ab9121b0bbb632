// ROS 2 services on raw Fast DDS, matched as rmw_fastrtps matches them (Jazzy, rmw_request.cpp
// and rmw_response.cpp): a service /node/srv is a request topic "rq/node/srvRequest" and a reply
// topic "rr/node/srvReply" (types pkg::srv::dds_::Srv_Request_ / _Response_), both reliable and
// volatile. No header travels in the payload: the client writes its request with
// WriteParams::related_sample_identity().writer_guid() = its reply reader's GUID; the server
// answers with WriteParams::related_sample_identity = the request's sample identity, its writer
// GUID replaced by that reply reader's GUID when the client gave one; the client takes the reply
// whose related identity names its reader (or its request writer) and the request's sequence
// number. Replies are volatile: one written before the server's reply writer has matched the
// client's reply reader would be lost (discovery completes at different times on each side), so
// the server waits (at most kReplyMatchWait) until it has, as rmw_fastrtps's server does
// (client_present()). The endpoints are announced on ros_discovery_info with the node's others.
#pragma once
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <string>
#include <utility>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/rtps/common/WriteParams.h>

#include "bilateral_dds/log.hpp"
#include "bilateral_dds/node.hpp"
#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {

/// "/node/srv" -> "rq/node/srvRequest" and "rr/node/srvReply".
inline std::string service_request_topic(const std::string& service) { return "rq" + service + "Request"; }
inline std::string service_reply_topic(const std::string& service) { return "rr" + service + "Reply"; }

namespace detail {
/// The request and reply topics of a service, their types registered once.
template <class Req, class Resp>
std::pair<eprosima::fastdds::dds::Topic*, eprosima::fastdds::dds::Topic*> service_topics(Node& node,
                                                                                         const std::string& service) {
  using ReqType = typename bilateral_msgs_reflection::Reflect<Req>::PubSubType;
  using RespType = typename bilateral_msgs_reflection::Reflect<Resp>::PubSubType;
  return {node.raw_topic(service_request_topic(service), eprosima::fastdds::dds::TypeSupport(new ReqType())),
          node.raw_topic(service_reply_topic(service), eprosima::fastdds::dds::TypeSupport(new RespType()))};
}
/// Announces (on ros_discovery_info) or withdraws the two endpoints of a server or client.
inline void announce_pair(Node& node, eprosima::fastdds::dds::DataWriter* w, eprosima::fastdds::dds::DataReader* r) {
  node.add_entity(w->guid(), false);
  node.add_entity(r->guid(), true);
}
inline void delete_pair(Node& node, eprosima::fastdds::dds::DataWriter* w, eprosima::fastdds::dds::DataReader* r) {
  node.remove_entity(w->guid());
  node.remove_entity(r->guid());
  node.dds_subscriber()->delete_datareader(r);
  node.dds_publisher()->delete_datawriter(w);
}
}  // namespace detail

/// The readers a writer is matched with, by GUID (its listener keeps the set).
class MatchedReaders : public eprosima::fastdds::dds::DataWriterListener {
 public:
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
    eprosima::fastrtps::rtps::GUID_t guid;
    eprosima::fastrtps::rtps::iHandle2GUID(guid, status.last_subscription_handle);
    std::lock_guard<std::mutex> l(m_);
    if (status.current_count_change > 0)
      readers_.insert(guid);
    else if (status.current_count_change < 0)
      readers_.erase(guid);
    cv_.notify_all();
  }
  /// True once `reader` is matched (false after timeout).
  bool wait_for(const eprosima::fastrtps::rtps::GUID_t& reader, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> l(m_);
    return cv_.wait_for(l, timeout, [&] { return readers_.count(reader) > 0; });
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::set<eprosima::fastrtps::rtps::GUID_t> readers_;
};

// As rmw_fastrtps waits (100 ms): the wait runs on the DDS listener thread, which the other
// readers of the participant share.
inline constexpr std::chrono::milliseconds kReplyMatchWait{100};

template <class Req, class Resp>
class ServiceServer : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Handler = std::function<Resp(const Req&)>;
  /// service: the fully qualified service name, "/setpoint_selector/get_parameters".
  ServiceServer(Node& node, std::string service, Handler handler)
      : node_(node), service_(std::move(service)), handler_(std::move(handler)) {
    const auto [req_topic, rep_topic] = detail::service_topics<Req, Resp>(node, service_);
    writer_ = node.dds_publisher()->create_datawriter(rep_topic, writer_qos(QosClass::Event, node.options().timing),
                                                      &matched_);
    reader_ =
        node.dds_subscriber()->create_datareader(req_topic, reader_qos(QosClass::Event, node.options().timing), this);
    if (writer_ == nullptr || reader_ == nullptr) throw DdsSetupError("cannot create the service '" + service_ + "'");
    detail::announce_pair(node, writer_, reader_);
  }
  ~ServiceServer() override {
    reader_->set_listener(nullptr);
    {
      std::lock_guard<std::mutex> l(mutex_);  // a request in progress finishes first
      detail::delete_pair(node_, writer_, reader_);
    }
  }
  ServiceServer(const ServiceServer&) = delete;
  ServiceServer& operator=(const ServiceServer&) = delete;

  uint64_t served() const { return served_; }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    std::lock_guard<std::mutex> l(mutex_);
    Req request;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      eprosima::fastrtps::rtps::SampleIdentity identity = info.sample_identity;
      const auto& reply_reader = info.related_sample_identity.writer_guid();
      if (reply_reader != eprosima::fastrtps::rtps::GUID_t::unknown()) {
        identity.writer_guid(reply_reader);
        if (!matched_.wait_for(reply_reader, kReplyMatchWait))
          LOG_WARN("service '" << service_ << "': the client's reply reader is not matched; replying anyway");
      }
      Resp response = handler_(request);
      eprosima::fastrtps::rtps::WriteParams params;
      params.related_sample_identity(identity);
      if (!writer_->write(&response, params)) LOG_WARN("service '" << service_ << "': the reply could not be written");
      ++served_;
    }
  }

 private:
  Node& node_;
  std::string service_;
  Handler handler_;
  std::mutex mutex_;
  MatchedReaders matched_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  uint64_t served_ = 0;
};

/// The client side, as rmw_fastrtps's: for bilateral_topic and the tests.
template <class Req, class Resp>
class ServiceClient {
 public:
  ServiceClient(Node& node, std::string service) : node_(node), service_(std::move(service)) {
    const auto [req_topic, rep_topic] = detail::service_topics<Req, Resp>(node, service_);
    writer_ = node.dds_publisher()->create_datawriter(req_topic, writer_qos(QosClass::Event, node.options().timing));
    reader_ = node.dds_subscriber()->create_datareader(rep_topic, reader_qos(QosClass::Event, node.options().timing));
    if (writer_ == nullptr || reader_ == nullptr) throw DdsSetupError("cannot create a client of '" + service_ + "'");
    detail::announce_pair(node, writer_, reader_);
  }
  ~ServiceClient() { detail::delete_pair(node_, writer_, reader_); }
  ServiceClient(const ServiceClient&) = delete;
  ServiceClient& operator=(const ServiceClient&) = delete;

  /// True once a server's request reader and reply writer are both matched (deadline: timeout).
  bool wait_for_service(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      eprosima::fastdds::dds::PublicationMatchedStatus pub;
      eprosima::fastdds::dds::SubscriptionMatchedStatus sub;
      writer_->get_publication_matched_status(pub);
      reader_->get_subscription_matched_status(sub);
      if (pub.current_count > 0 && sub.current_count > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  /// Sends the request and waits for its reply; nullopt after timeout.
  std::optional<Resp> call(const Req& request, std::chrono::milliseconds timeout) {
    Req copy = request;
    eprosima::fastrtps::rtps::WriteParams params;
    eprosima::fastrtps::rtps::SampleIdentity mine;
    mine.writer_guid(reader_->guid());  // "reply to my reader", as rmw_fastrtps's client says it
    params.related_sample_identity(mine);
    if (!writer_->write(&copy, params)) return std::nullopt;
    const auto sequence = params.sample_identity().sequence_number();
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      Resp response;
      eprosima::fastdds::dds::SampleInfo info;
      while (reader_->take_next_sample(&response, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        const auto& rel = info.related_sample_identity;
        const bool for_me = rel.writer_guid() == reader_->guid() || rel.writer_guid() == writer_->guid();
        if (for_me && rel.sequence_number() == sequence) return response;
      }
      eprosima::fastrtps::Duration_t wait(0, 20000000);
      reader_->wait_for_unread_message(wait);
    }
    return std::nullopt;
  }

 private:
  Node& node_;
  std::string service_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace bilateral::dds

#include "bilateral_dds/qos.hpp"

#include <sstream>

#include <stdexcept>

namespace bilateral::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {
eprosima::fastrtps::Duration_t to_duration(std::chrono::milliseconds ms) {
  const auto c = ms.count();
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(c / 1000), static_cast<uint32_t>((c % 1000) * 1000000));
}

template <class Qos>
void apply_common(Qos& qos, QosClass q, const QosTiming& t) {
  switch (q) {
    case QosClass::StateStream:
    case QosClass::CommandStream:
      qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
      qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      qos.deadline().period = to_duration(q == QosClass::StateStream ? t.state_deadline : t.command_deadline);
      if (q == QosClass::StateStream) {
        qos.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
        qos.liveliness().lease_duration = to_duration(t.liveliness_lease);
        // Fast DDS rejects a writer whose announcement period is not below its lease.
        qos.liveliness().announcement_period = to_duration(t.liveliness_lease / 2);
      }
      break;
    case QosClass::Latched:
      qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
    case QosClass::Event:
      qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 32;
      break;
    case QosClass::EventKeepAll:
      qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
      qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
      qos.resource_limits().max_samples = 256;
      qos.resource_limits().max_instances = 1;
      qos.resource_limits().max_samples_per_instance = 256;
      break;
  }
}
}  // namespace

const char* to_string(QosClass q) {
  switch (q) {
    case QosClass::StateStream:
      return "state";
    case QosClass::CommandStream:
      return "command";
    case QosClass::Latched:
      return "latched";
    case QosClass::Event:
      return "event";
    case QosClass::EventKeepAll:
      return "event_keep_all";
  }
  return "?";
}

bool is_reliable(QosClass q) { return q == QosClass::Latched || q == QosClass::Event || q == QosClass::EventKeepAll; }

QosClass qos_class_from_string(const std::string& name) {
  for (QosClass q :
       {QosClass::StateStream, QosClass::CommandStream, QosClass::Latched, QosClass::Event, QosClass::EventKeepAll}) {
    if (name == to_string(q)) return q;
  }
  throw std::invalid_argument("unknown QoS class '" + name +
                              "' (expected state, command, latched, event or event_keep_all)");
}

fdds::DataWriterQos writer_qos(QosClass q, const QosTiming& t) {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  apply_common(qos, q, t);
  if (q == QosClass::Latched || q == QosClass::Event || q == QosClass::EventKeepAll) {
    qos.reliable_writer_qos().times.heartbeatPeriod = to_duration(t.heartbeat);
  }
  // A write must not block a control loop when the network is gone. Best-effort writes did not
  // (100 Hz through a 3 s carrier loss: 0.6 ms at most). A reliable writer's did, in the socket:
  // 2.0 s at 100 Hz, until the profiles for real networks sent without blocking
  // (non_blocking_send: 0.1 s, the history's max_blocking_time once its 32 samples are
  // unacknowledged; events at their real rates never fill it). Asynchronous publication was
  // measured no better (1.95 s): its sender thread blocked in the socket with the writer locked.
  return qos;
}

fdds::DataReaderQos reader_qos(QosClass q, const QosTiming& t) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  apply_common(qos, q, t);
  if (!t.reader_deadlines) qos.deadline().period = eprosima::fastrtps::c_TimeInfinite;
  // Requested liveliness stays infinite: compatible with any writer's lease.
  qos.liveliness() = fdds::LivelinessQosPolicy();
  return qos;
}

namespace {
void duration_yaml(std::ostringstream& os, const char* key, const eprosima::fastrtps::Duration_t& d) {
  os << "  " << key << ":\n    sec: " << d.seconds << "\n    nsec: " << d.nanosec << "\n";
}
}  // namespace

std::string offered_qos_yaml(QosClass q, const QosTiming& t) {
  const fdds::DataWriterQos w = writer_qos(q, t);
  std::ostringstream os;
  os << "- history: " << (w.history().kind == fdds::KEEP_ALL_HISTORY_QOS ? "keep_all" : "keep_last") << "\n"
     << "  depth: "
     << (w.history().kind == fdds::KEEP_ALL_HISTORY_QOS ? w.resource_limits().max_samples : w.history().depth) << "\n"
     << "  reliability: " << (w.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best_effort")
     << "\n"
     << "  durability: "
     << (w.durability().kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient_local" : "volatile") << "\n";
  duration_yaml(os, "deadline", w.deadline().period);
  duration_yaml(os, "lifespan", w.lifespan().duration);
  os << "  liveliness: " << (w.liveliness().kind == fdds::AUTOMATIC_LIVELINESS_QOS ? "automatic" : "manual_by_topic")
     << "\n";
  duration_yaml(os, "liveliness_lease_duration", w.liveliness().lease_duration);
  os << "  avoid_ros_namespace_conventions: false\n";
  return os.str();
}

}  // namespace bilateral::dds

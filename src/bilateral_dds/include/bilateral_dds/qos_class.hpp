// The QoS classes of the topic contract by name, without Fast DDS: the topic declarations
// (topics.hpp) name them, and the node classes, which know no DDS, declare their ports with
// those declarations. What each class means in Fast DDS QoS is in qos.hpp.
#pragma once
#include <string>

namespace bilateral::dds {

enum class QosClass {
  StateStream,    // 100 Hz state: best-effort, volatile, keep-last 1, deadline, liveliness
  CommandStream,  // 50 Hz setpoints/cmd_vel: best-effort, volatile, keep-last 1, deadline
  Latched,        // map/target/path/r_s: reliable, transient-local, keep-last 1, fast heartbeat
  Event,          // warnings/haptic cues: reliable, volatile, keep-last 32
  EventKeepAll,   // gestures: reliable, volatile, keep-all bounded to 256 samples
};

const char* to_string(QosClass q);
/// Reliable classes: every sample a matched reader misses is a loss, not an expected drop.
bool is_reliable(QosClass q);
/// Parses "state", "command", "latched", "event", "event_keep_all"; throws std::invalid_argument.
QosClass qos_class_from_string(const std::string& name);

}  // namespace bilateral::dds

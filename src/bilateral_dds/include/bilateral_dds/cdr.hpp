// A message as the CDR bytes that travel on the wire (with the 4-byte encapsulation header):
// what the recorder stores, replay and the plots decode, and tests compare.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "bilateral_msgs/reflection.hpp"

namespace bilateral::dds {

template <class T>
bool to_cdr(const T& msg, std::vector<uint8_t>& out) {
  typename bilateral_msgs_reflection::Reflect<T>::PubSubType pst;
  T copy = msg;  // the generated serialize() takes a non-const pointer
  eprosima::fastrtps::rtps::SerializedPayload_t payload(pst.getSerializedSizeProvider(&copy)());
  if (!pst.serialize(&copy, &payload)) return false;
  out.assign(payload.data, payload.data + payload.length);
  return true;
}

template <class T>
bool from_cdr(const std::vector<uint8_t>& bytes, T& msg) {
  typename bilateral_msgs_reflection::Reflect<T>::PubSubType pst;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<uint32_t>(bytes.size());
  return pst.deserialize(&payload, &msg);
}

}  // namespace bilateral::dds

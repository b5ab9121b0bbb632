#include "bilateral_dds/contract.hpp"

#include <type_traits>

#include "bilateral_dds/topics.hpp"

#include <cctype>
#include <stdexcept>

namespace bilateral::dds {

const std::vector<ContractTopic>& contract_topics() {
  static const std::vector<ContractTopic> topics = [] {
    std::vector<ContractTopic> v;
    topics::for_each([&](const auto& t) {
      using T = typename std::decay_t<decltype(t)>::Type;
      v.push_back({t.name, bilateral_msgs_reflection::Reflect<T>::ros_name, t.qos, t.rate, t.publisher, t.fleet_wide});
    });
    return v;
  }();
  return topics;
}

const ContractTopic* find_contract_topic(const std::string& name) {
  const std::string n = (!name.empty() && name[0] != '/') ? "/" + name : name;
  for (const auto& t : contract_topics()) {
    if (t.name == n) return &t;
  }
  return nullptr;
}

std::string normalize_namespace(const std::string& ns) {
  std::string out = ns;
  while (!out.empty() && out.back() == '/') out.pop_back();
  if (out.empty()) return out;
  if (out[0] != '/') out = "/" + out;
  for (char c : out) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/')) {
      throw std::invalid_argument("namespace '" + ns + "' may contain only letters, digits, '_' and '/'");
    }
  }
  return out;
}

bool fleet_wide_topic(const std::string& ros_name) {
  const ContractTopic* t = find_contract_topic(ros_name);
  return t != nullptr && t->fleet_wide;
}

std::string dds_topic_name(const std::string& ns, const std::string& ros_name) {
  const std::string name = (!ros_name.empty() && ros_name[0] != '/') ? "/" + ros_name : ros_name;
  if (fleet_wide_topic(name)) return "rt" + name;
  return "rt" + normalize_namespace(ns) + name;
}

}  // namespace bilateral::dds

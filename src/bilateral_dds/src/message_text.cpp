#include "bilateral_dds/message_text.hpp"

#include <map>
#include <set>

namespace bilateral::dds {
namespace {
struct MsgInfo {
  std::string text;
  std::vector<std::string> deps;
};
const std::map<std::string, MsgInfo>& registry() {
  static const std::map<std::string, MsgInfo> reg = [] {
    std::map<std::string, MsgInfo> r;
    bilateral_msgs_reflection::for_each_message_type([&](auto tag) {
      using T = typename decltype(tag)::type;
      using R = bilateral_msgs_reflection::Reflect<T>;
      r[R::ros_name] = MsgInfo{R::msg_text, R::dependencies()};
    });
    return r;
  }();
  return reg;
}
// "std_msgs/msg/Header" -> "std_msgs/Header"
std::string short_name(const std::string& ros_name) {
  const auto a = ros_name.find('/');
  const auto b = ros_name.rfind('/');
  return ros_name.substr(0, a) + "/" + ros_name.substr(b + 1);
}
}  // namespace

std::string ros2msg_schema(const std::string& ros_name) {
  const auto& reg = registry();
  auto it = reg.find(ros_name);
  if (it == reg.end()) throw std::invalid_argument("unknown message type '" + ros_name + "'");
  std::string out = it->second.text;
  // Dependencies depth-first, each once, as rosbag2 writes them.
  std::set<std::string> seen{ros_name};
  std::vector<std::string> stack(it->second.deps.rbegin(), it->second.deps.rend());
  while (!stack.empty()) {
    const std::string dep = stack.back();
    stack.pop_back();
    if (!seen.insert(dep).second) continue;
    const auto& info = reg.at(dep);
    out += std::string(80, '=') + "\nMSG: " + short_name(dep) + "\n" + info.text;
    for (auto d = info.deps.rbegin(); d != info.deps.rend(); ++d) stack.push_back(*d);
  }
  return out;
}

}  // namespace bilateral::dds

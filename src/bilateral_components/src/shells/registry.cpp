#include <cstring>

#include "bilateral_shells/shells.hpp"

namespace bilateral::shells {
namespace {
struct Entry {
  const char* name;
  Main main;
};
constexpr Entry kShells[] = {
    {"uav_sim", &uav_sim_main},
    {"path_generator", &path_generator_main},
    {"setpoint_selector", &setpoint_selector_main},
    {"position_controller", &position_controller_main},
    {"parameter_handler", &parameter_handler_main},
    {"task_manager", &task_manager_main},
    {"feedback_generator", &feedback_generator_main},
    {"operator_sim", &operator_sim_main},
};
}  // namespace

Main find(const std::string& component) {
  for (const auto& e : kShells)
    if (component == e.name) return e.main;
  return nullptr;
}

const char* const* names() {
  static const char* list[sizeof kShells / sizeof kShells[0] + 1] = {};
  for (std::size_t k = 0; k < sizeof kShells / sizeof kShells[0]; ++k) list[k] = kShells[k].name;
  return list;
}

}  // namespace bilateral::shells

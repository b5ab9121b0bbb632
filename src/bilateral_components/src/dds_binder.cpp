#include "bilateral_app/dds_binder.hpp"

#include <chrono>

#include "bilateral_app/param_table.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "rcl_interfaces/msg/ParameterType.h"

namespace bilateral::app {

void DdsBinder::serve_parameters(const std::string& component, const std::string& config_file,
                                 const std::vector<std::string>& overrides) {
  // The table says which keys change at run time, the declaration how: both must name the same.
  const ParamTable& table = param_table(component);
  for (const auto& spec : table.params) {
    if (spec.dynamic && !setters_.count(spec.key))
      throw std::logic_error(component + "." + spec.key + " is dynamic in the table but its node declares no setter");
    if (!spec.dynamic && setters_.count(spec.key))
      throw std::logic_error(component + "." + spec.key + " has a setter but is not dynamic in the table");
  }
  ApplyParameter apply;
  if (!setters_.empty()) {
    apply = [this](const std::string& key, const rcl_interfaces::msg::ParameterValue& v) {
      namespace PT = rcl_interfaces::msg::ParameterType_Constants;
      const double x = v.type() == PT::PARAMETER_INTEGER ? static_cast<double>(v.integer_value()) : v.double_value();
      guard_.run([&] { setters_.at(key)(x); });
    };
  }
  parameters_ = app::serve_parameters(participant_, component, config_file, overrides, apply);
}

void DdsBinder::run(const std::function<bool()>& until) {
  if (!tick_) {
    while (!dds::wait_for_shutdown(std::chrono::milliseconds(200))) {
      if (until && until()) return;
    }
    return;
  }
  run_periodic(
      std::chrono::microseconds(static_cast<int64_t>(period_ * 1e6)), [&] { guard_.run([&] { tick_(mono_now()); }); },
      until);
}

}  // namespace bilateral::app

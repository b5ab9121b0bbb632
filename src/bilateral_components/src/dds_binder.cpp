#include "bilateral_app/dds_binder.hpp"

#include <chrono>

#include "bilateral_app/param_table.hpp"
#include "bilateral_dds/log.hpp"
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

uint64_t DdsBinder::wait_for_readers(const std::string& topic, uint64_t readers, std::chrono::seconds deadline) const {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (matched_readers(topic) < readers && std::chrono::steady_clock::now() < until &&
         !dds::wait_for_shutdown(std::chrono::milliseconds(5))) {
  }
  const uint64_t matched = matched_readers(topic);
  if (matched < readers)
    LOG_WARN("starting with " << matched << " of " << readers << " " << prefix_ << topic << " readers after "
                              << deadline.count() << " s");
  else
    LOG_INFO("starting: " << matched << " " << prefix_ << topic << " readers");
  return matched;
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

#include "bilateral_app/component.hpp"

#include "bilateral_app/param_table.hpp"

#include <sstream>
#include <thread>

#include "bilateral_core/errors.hpp"
#include "bilateral_dds/contract.hpp"
#include "bilateral_io/config_error.hpp"

#ifndef BILATERAL_CONFIG_DIR
#define BILATERAL_CONFIG_DIR "config"
#endif

namespace bilateral::app {

std::vector<std::string> fleet_namespaces(const std::string& option, const std::string& list) {
  std::vector<std::string> fleet;
  std::stringstream in(list);
  for (std::string ns; std::getline(in, ns, ',');) {
    std::string normal;
    try {
      normal = dds::normalize_namespace(ns);
    } catch (const std::exception& e) {
      throw io::ConfigError(option, "", "'" + ns + "': " + e.what());
    }
    if (normal.empty()) throw io::ConfigError(option, "", "an empty namespace");
    fleet.push_back(normal);
  }
  return fleet;
}

ComponentArgs::ComponentArgs(const std::string& component, const std::string& description)
    : name(component), parser(component, description), config(default_config(component)) {
  node.name = component;
  parser.option("--config", "FILE", "parameters (default " + config + ")", &config);
}

void ComponentArgs::parse(int argc, char** argv) {
  const ParamTable& table = param_table(name);
  parser.option("--param", "COMPONENT.KEY=VALUE",
                "override a parameter of the file (repeatable, as ROS 2's -p), e.g. " + name + "." +
                    table.params.front().key + "=" + table.params.front().default_value,
                &overrides);
  parser.epilog(params_help(table));
  parser.dds_options(&node);
  parser.parse(argc, argv);
}

std::string default_config(const std::string& component) {
  return std::string(BILATERAL_CONFIG_DIR) + "/components/" + component + ".yaml";
}
std::string default_scenario() { return std::string(BILATERAL_CONFIG_DIR) + "/scenarios/door.yaml"; }

int run_component(const std::string& name, const std::function<int()>& body) {
  dds::set_log_identity(name);
  dds::install_shutdown_handlers();
  dds::install_crash_report();
  try {
    return body();
  } catch (const dds::CheckOnlyDone&) {
    return 0;  // --check: everything the component reads is valid
  } catch (const io::ConfigError& e) {
    LOG_ERROR("configuration error: " << e.what());
    return 2;
  } catch (const core::ParameterError& e) {
    LOG_ERROR("invalid parameter: " << e.what());
    return 2;
  } catch (const dds::DdsSetupError& e) {
    LOG_ERROR(e.what());
    return 2;
  } catch (const std::exception& e) {
    LOG_ERROR("fatal: " << e.what());
    return 1;
  }
}

void run_periodic(std::chrono::microseconds period, const std::function<void()>& tick,
                  const std::function<bool()>& until) {
  auto next = std::chrono::steady_clock::now();
  while (!dds::shutdown_requested()) {
    tick();
    if (until && until()) return;
    next += period;
    const auto now = std::chrono::steady_clock::now();
    if (next < now - 10 * period) next = now;  // fell far behind (suspended): do not burst
    std::this_thread::sleep_until(next);
  }
}

}  // namespace bilateral::app

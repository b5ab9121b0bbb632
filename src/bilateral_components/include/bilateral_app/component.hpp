// What every component executable shares: --help, the DDS options, --config/--scenario, the
// exit codes (0 ok, 1 runtime failure, 2 bad arguments/config/DDS setup) and the loop helper.
#pragma once
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "bilateral_dds/args.hpp"
#include "bilateral_dds/log.hpp"
#include "bilateral_dds/node.hpp"
#include "bilateral_dds/shutdown.hpp"

namespace bilateral::app {

/// Default path of a component's config file (config/components/NAME.yaml, installed).
std::string default_config(const std::string& component);
/// Default scenario (config/scenarios/door.yaml, installed).
std::string default_scenario();
/// A fleet's namespaces given as "NS,NS,..." (--fleet of operator_sim and the gui), each
/// normalised by the components' own rule; throws io::ConfigError naming the option for an
/// invalid or empty one.
std::vector<std::string> fleet_namespaces(const std::string& option, const std::string& list);

/// The command line every component shares, in the order --help shows it: --config (default:
/// the component's installed file), the component's own options (added to `parser` by its
/// shell), then, added by parse(), `--param COMPONENT.KEY=VALUE` (repeatable, collected in
/// `overrides`) and the DDS options, with the component's parameter table at the end of --help.
/// Overrides naming another component are ignored (the launch scripts pass one list to all); a
/// malformed one is refused when the config is loaded. `name` is also the participant's name.
struct ComponentArgs {
  ComponentArgs(const std::string& component, const std::string& description);
  ComponentArgs(const ComponentArgs&) = delete;  // the parser holds pointers to the members
  ComponentArgs& operator=(const ComponentArgs&) = delete;
  /// Exits 0 on --help, 2 on a bad argument (ArgParser::parse).
  void parse(int argc, char** argv);

  std::string name;
  dds::ArgParser parser;
  dds::NodeOptions node;
  std::string config;
  std::vector<std::string> overrides;
};

/// Runs body() with the error handling every component needs: configuration and DDS setup
/// errors print one clear line and return 2; anything else returns 1.
int run_component(const std::string& name, const std::function<int()>& body);

/// Calls tick() every period until shutdown is requested, or until() holds after a tick
/// (drift-free schedule).
void run_periodic(std::chrono::microseconds period, const std::function<void()>& tick,
                  const std::function<bool()>& until = {});

}  // namespace bilateral::app

// The launch manifest (config/launch/system.yaml): which components a run starts, in order,
// with which arguments and parameter file, for a hardware mode and an operator profile. One
// loader for the launch scripts (through bilateral_launch_plan), the system tests and
// bench_latency, so the wiring is written once.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace bilateral::app {

struct LaunchVars {
  std::string scenario;    // file
  std::string config_dir;  // the components' parameter files ("" = the installed ones)
  std::string hardware = "sim";
  std::string operator_profile = "attentive";
  int trials = 1, seed = 1;
  std::string disturbance = "1.0";
  std::vector<std::string> params;            // --param overrides, for the components that have parameters
  std::map<std::string, std::string> values;  // further placeholders: drone_ip, motive_host, xsens_port, ...
  std::vector<std::string> devices;           // the operator's real devices in use: xsens, myo
  std::string stage;                          // "devices", "system" or "" (both)
};

/// The machines of a deployment (docs/deployment.md), as the manifest names them.
const std::vector<std::string>& launch_hosts();  // ground_station, operator_station, drone_link

struct LaunchEntry {
  std::string name;                     // the executable
  std::string host = "ground_station";  // the machine it runs on (one of launch_hosts())
  std::vector<std::string> args;        // its arguments (without the DDS options the caller adds)
};

/// The installed manifest.
std::string default_manifest();
/// The entries that start for these variables, in order; ConfigError naming the file, the
/// key and the reason for anything malformed (unknown keys, placeholders, modes).
std::vector<LaunchEntry> launch_plan(const std::string& manifest_file, const LaunchVars& v);
/// One entry of the plan by name; ConfigError if the plan does not start it.
LaunchEntry launch_entry(const std::string& manifest_file, const LaunchVars& v, const std::string& name);

}  // namespace bilateral::app

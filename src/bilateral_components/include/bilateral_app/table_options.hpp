// A node's parameter table as its command-line options, for the nodes configured on the command
// line rather than by a parameter file (the drivers: --rate HZ, --timeout SECONDS, ...). Each
// entry becomes --key-with-dashes (a flag for a boolean); --help shows its default, range, unit
// and meaning from the table; a value is checked against its entry as it is parsed, and a bad one
// exits 2 naming the option and the reason. The resolved values are the table's Params, and the
// same values go to the node's parameter services (read-only there), so `ros2 param get` shows
// what the driver runs with.
#pragma once
#include <deque>
#include <string>
#include <vector>

#include "bilateral_app/param_table.hpp"
#include "bilateral_dds/args.hpp"

namespace bilateral::app {

class TableOptions {
 public:
  /// Registers one option per entry of table on parser; parse afterwards.
  TableOptions(dds::ArgParser& parser, const ParamTable& table);
  /// The values: each option given, else the table's default.
  Params values() const;
  /// The given options as "component.key=value" (for DdsBinder::serve_parameters).
  std::vector<std::string> overrides() const;

  /// "--velocity-filter" for the key "velocity_filter".
  static std::string option_name(const std::string& key);

 private:
  const ParamTable& table_;
  std::vector<std::string> given_;  // "key=value", in order
  std::deque<bool> flags_;          // storage of the flags' values, one per Boolean entry
  std::vector<std::string> flag_keys_;
};

}  // namespace bilateral::app

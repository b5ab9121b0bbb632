// The drivers' parameter tables, built from the declarations in their node headers (myo_decl,
// xsens_decl, natnet_decl, ardrone_decl, armband_decl) and registered with the components'
// tables, so that --param, the parameter services and the docs know them. A driver takes them as
// command-line options (bilateral_app/table_options.hpp) and serves them read-only.
#pragma once
#include <string>
#include <vector>

#include "bilateral_app/param_table.hpp"

namespace bilateral::drivers {

/// The table of a driver ("myo_driver", "xsens_driver", "optitrack_driver", "ardrone_driver",
/// "haptic_driver"), registered on first use; std::out_of_range for another name.
const app::ParamTable& driver_param_table(const std::string& driver);
/// The drivers with a table, in the order of docs/hardware.md.
const std::vector<std::string>& driver_names();
/// Every driver's table in markdown: the section docs/hardware.md carries (bilateral_ports
/// --driver-parameters), each key written as the option the driver takes.
std::string driver_params_markdown();

}  // namespace bilateral::drivers

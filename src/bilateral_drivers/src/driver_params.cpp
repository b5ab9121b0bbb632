#include "bilateral_drivers/driver_params.hpp"

#include <sstream>
#include <stdexcept>

#include "bilateral_app/table_options.hpp"

#include "bilateral_drivers/ardrone_link_node.hpp"
#include "bilateral_drivers/armband_link_node.hpp"
#include "bilateral_drivers/myo_poller_node.hpp"
#include "bilateral_drivers/natnet_client_node.hpp"
#include "bilateral_drivers/xsens_stream_node.hpp"

namespace bilateral::drivers {
namespace {
using app::spec_from;

std::vector<app::ParamTable> make_tables() {
  std::vector<app::ParamTable> t;
  t.push_back({"myo_driver",
               {spec_from(myo_decl::host), spec_from(myo_decl::port), spec_from(myo_decl::rate),
                spec_from(myo_decl::timeout)}});
  namespace x = xsens_decl;
  t.push_back(
      {"xsens_driver",
       {spec_from(x::bind), spec_from(x::port), spec_from(x::character), spec_from(x::segment), spec_from(x::unit),
        spec_from(x::yaw), spec_from(x::offset_x), spec_from(x::offset_y), spec_from(x::timeout)}});
  namespace n = natnet_decl;
  t.push_back({"optitrack_driver",
               {spec_from(n::server), spec_from(n::command_port), spec_from(n::data_port), spec_from(n::bind),
                spec_from(n::rigid_body), spec_from(n::up_axis), spec_from(n::timeout), spec_from(n::multicast),
                spec_from(n::velocity_filter)}});
  namespace a = ardrone_decl;
  t.push_back({"ardrone_driver",
               {spec_from(a::host), spec_from(a::at_port), spec_from(a::navdata_port), spec_from(a::cmd_timeout),
                spec_from(a::navdata_timeout), spec_from(a::takeoff)}});
  t.push_back({"haptic_driver", {spec_from(armband_decl::port)}});
  return t;
}
const std::vector<app::ParamTable>& tables() {
  static const std::vector<app::ParamTable> t = [] {
    auto v = make_tables();
    for (const auto& table : v) app::register_param_table(table);
    return v;
  }();
  return t;
}
}  // namespace

const app::ParamTable& driver_param_table(const std::string& driver) {
  tables();
  for (const auto& name : driver_names())
    if (name == driver) return app::param_table(driver);
  throw std::out_of_range("no driver '" + driver + "'");
}

const std::vector<std::string>& driver_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& t : tables()) v.push_back(t.component);
    return v;
  }();
  return names;
}

std::string driver_params_markdown() {
  std::ostringstream md;
  for (const auto& name : driver_names()) {
    md << "#### " << name << "\n\n| option | default | range | unit | meaning |\n|---|---|---|---|---|\n";
    for (const auto& s : driver_param_table(name).params) {
      md << "| `" << app::TableOptions::option_name(s.key) << "` | "
         << (s.kind == app::ParamKind::Boolean ? "off"
             : s.default_value == "''"         ? "none"
                                               : s.default_value)
         << " | " << app::allowed_text(s) << " | " << s.unit << " | " << s.description << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace bilateral::drivers

#include "bilateral_app/launch_manifest.hpp"

#include <algorithm>

#include "bilateral_app/component.hpp"
#include "bilateral_app/param_table.hpp"
#include "bilateral_io/config_error.hpp"
#include "bilateral_io/yaml_access.hpp"

namespace bilateral::app {
namespace {
const std::vector<std::string> kModes = {"sim", "emulated", "real"};
const std::vector<std::string> kProfiles = {"attentive", "slow", "absent", "human"};

std::string expand(const std::string& text, const LaunchVars& v, const std::string& file, const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '{') {
      out += text[i++];
      continue;
    }
    const auto end = text.find('}', i);
    if (end == std::string::npos) throw io::ConfigError(file, key, "unterminated placeholder in '" + text + "'");
    const std::string name = text.substr(i + 1, end - i - 1);
    if (name == "scenario")
      out += v.scenario;
    else if (name == "trials")
      out += std::to_string(v.trials);
    else if (name == "seed")
      out += std::to_string(v.seed);
    else if (name == "operator")
      out += v.operator_profile;
    else if (name == "disturbance")
      out += v.disturbance;
    else if (v.values.count(name))
      out += v.values.at(name);
    else
      throw io::ConfigError(file, key,
                            "placeholder {" + name +
                                "} has no value (known: scenario, trials, seed, operator, "
                                "disturbance, and what the caller sets)");
    i = end + 1;
  }
  return out;
}

std::vector<std::string> words(const YAML::Node& n, const std::string& file, const std::string& key) {
  std::vector<std::string> out;
  if (!n) return out;
  if (!n.IsSequence()) throw io::ConfigError(file, key, "must be a list");
  for (const auto& e : n) {
    if (!e.IsScalar()) throw io::ConfigError(file, key, "must be a list of words");
    out.push_back(e.Scalar());
  }
  return out;
}

void require_known(const std::vector<std::string>& values, const std::vector<std::string>& known,
                   const std::string& file, const std::string& key) {
  for (const auto& x : values)
    if (std::find(known.begin(), known.end(), x) == known.end())
      throw io::ConfigError(file, key, "'" + x + "' is not one of the known values");
}
}  // namespace

const std::vector<std::string>& launch_hosts() {
  static const std::vector<std::string> hosts = {"ground_station", "operator_station", "drone_link"};
  return hosts;
}

std::string default_manifest() {
  const std::string cfg = default_config("x");  // .../components/x.yaml
  return cfg.substr(0, cfg.rfind("/components/")) + "/launch/system.yaml";
}

std::vector<LaunchEntry> launch_plan(const std::string& manifest_file, const LaunchVars& v) {
  const io::YamlDoc doc = io::YamlDoc::load(manifest_file);
  doc.reject_unknown("", {"components"});
  const YAML::Node list = doc.at("components");
  if (!list || !list.IsSequence()) doc.fail("components", "must be a list of components");
  require_known({v.hardware}, kModes, "--hardware", "");
  require_known({v.operator_profile}, kProfiles, "--operator", "");
  const std::string config_dir =
      v.config_dir.empty() ? default_config("x").substr(0, default_config("x").rfind("/x.yaml")) : v.config_dir;
  std::vector<LaunchEntry> plan;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node c = list[k];
    const std::string at = "components[" + std::to_string(k) + "]";
    if (!c.IsMap()) doc.fail(at, "must be a map with a name");
    for (const auto& kv : c) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "hardware" && key != "operator" && key != "config" && key != "args" &&
          key != "args_in" && key != "stage" && key != "needs" && key != "host")
        doc.fail(at + "." + key,
                 "unknown key (known: name, host, stage, hardware, operator, needs, config, args, args_in)");
    }
    if (!c["name"] || !c["name"].IsScalar()) doc.fail(at + ".name", "missing");
    LaunchEntry e;
    e.name = c["name"].Scalar();
    if (const YAML::Node h = c["host"]) {
      if (!h.IsScalar()) doc.fail(at + ".host", "must be a host name");
      e.host = h.Scalar();
      require_known({e.host}, launch_hosts(), doc.file(), at + ".host");
    }
    const auto modes = words(c["hardware"], doc.file(), at + ".hardware");
    const auto profiles = words(c["operator"], doc.file(), at + ".operator");
    require_known(modes, kModes, doc.file(), at + ".hardware");
    require_known(profiles, kProfiles, doc.file(), at + ".operator");
    const std::string stage = c["stage"] ? c["stage"].as<std::string>() : "system";
    if (stage != "devices" && stage != "system") doc.fail(at + ".stage", "must be devices or system");
    if (!v.stage.empty() && stage != v.stage) continue;
    bool needs_met = true;
    for (const auto& d : words(c["needs"], doc.file(), at + ".needs")) {
      require_known({d}, {"xsens", "myo"}, doc.file(), at + ".needs");
      needs_met = needs_met && std::find(v.devices.begin(), v.devices.end(), d) != v.devices.end();
    }
    if (!needs_met) continue;
    if (!modes.empty() && std::find(modes.begin(), modes.end(), v.hardware) == modes.end()) continue;
    if (!profiles.empty() && std::find(profiles.begin(), profiles.end(), v.operator_profile) == profiles.end())
      continue;
    for (const auto& a : words(c["args"], doc.file(), at + ".args")) e.args.push_back(expand(a, v, doc.file(), at));
    if (const YAML::Node extra = c["args_in"]) {
      if (!extra.IsMap()) doc.fail(at + ".args_in", "must map a hardware mode to a list");
      for (const auto& kv : extra) {
        const std::string mode = kv.first.as<std::string>();
        require_known({mode}, kModes, doc.file(), at + ".args_in");
        if (mode != v.hardware) continue;
        for (const auto& a : words(kv.second, doc.file(), at + ".args_in." + mode))
          e.args.push_back(expand(a, v, doc.file(), at));
      }
    }
    if (!c["config"] || c["config"].as<bool>()) {
      e.args.push_back("--config");
      e.args.push_back(config_dir + "/" + e.name + ".yaml");
    }
    const auto& with_params = param_components();
    if (std::find(with_params.begin(), with_params.end(), e.name) != with_params.end()) {
      for (const auto& p : v.params) {
        e.args.push_back("--param");
        e.args.push_back(p);
      }
    }
    plan.push_back(e);
  }
  return plan;
}

LaunchEntry launch_entry(const std::string& manifest_file, const LaunchVars& v, const std::string& name) {
  for (auto& e : launch_plan(manifest_file, v))
    if (e.name == name) return e;
  throw io::ConfigError(manifest_file, name,
                        "not started for hardware '" + v.hardware + "', operator '" + v.operator_profile + "'");
}

}  // namespace bilateral::app

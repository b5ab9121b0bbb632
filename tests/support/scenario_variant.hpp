// A test's variant of a shipped scenario: top-level keys replaced through yaml-cpp and written
// to a new file, so no test edits a YAML file as text (and a key that moved fails loudly
// instead of a text search silently matching nothing).
#pragma once
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bilateral::test {

/// Writes `base` with each (key, YAML value) of `set` replaced to `out`; returns `out`.
/// e.g. scenario_variant(door, {{"start", "[1.0, 1.2, 1.0]"}}, dir + "/s.yaml")
inline std::string scenario_variant(const std::string& base,
                                    const std::vector<std::pair<std::string, std::string>>& set,
                                    const std::string& out) {
  YAML::Node doc = YAML::LoadFile(base);
  for (const auto& [key, value] : set) {
    if (!doc[key]) throw std::runtime_error("scenario '" + base + "' has no key '" + key + "'");
    doc[key] = YAML::Load(value);
  }
  YAML::Emitter e;
  e << doc;
  std::ofstream(out) << e.c_str() << "\n";
  return out;
}

}  // namespace bilateral::test

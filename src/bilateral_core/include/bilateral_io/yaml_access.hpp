// Typed access to YAML keys that reports file, key path and reason on any problem.
#pragma once
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bilateral_core/geometry.hpp"
#include "bilateral_io/config_error.hpp"

namespace bilateral::io {

class YamlDoc {
 public:
  /// Loads a file; ConfigError if missing or not YAML.
  static YamlDoc load(const std::string& path);
  YamlDoc(std::string file, YAML::Node root) : file_(std::move(file)), root_(root) {}

  const std::string& file() const { return file_; }
  const YAML::Node& root() const { return root_; }
  /// The node at a dotted key ("setpoint_selector.r_max"); undefined node if absent.
  YAML::Node at(const std::string& key) const;
  bool has(const std::string& key) const { return static_cast<bool>(at(key)); }

  double get_double(const std::string& key, double fallback) const;
  double require_double(const std::string& key) const;
  int get_int(const std::string& key, int fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  core::Vec2 require_vec2(const std::string& key) const;
  core::Vec2 vec2(const YAML::Node& n, const std::string& key) const;
  /// Throws ConfigError for every key under `section` that is not in `known` (typos).
  void reject_unknown(const std::string& section, const std::vector<std::string>& known) const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  std::string file_;
  YAML::Node root_;
};

}  // namespace bilateral::io

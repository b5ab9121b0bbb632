// Errors of configuration files: always the file, the key and the reason.
#pragma once
#include <stdexcept>
#include <string>

namespace bilateral::io {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& key, const std::string& reason)
      : std::runtime_error(file + ": " + (key.empty() ? "" : key + ": ") + reason), file_(file), key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
};

}  // namespace bilateral::io

// Reads numbers out of the one-line JSON summaries the runners print (flat objects only).
#pragma once
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace bilateral::test {

inline double json_number(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const auto pos = json.find(k);
  if (pos == std::string::npos) throw std::runtime_error("key '" + key + "' not in: " + json);
  return std::strtod(json.c_str() + pos + k.size(), nullptr);
}

/// The last line of text that starts with '{'.
inline std::string last_json_line(const std::string& text) {
  std::string last;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (!line.empty() && line[0] == '{') last = line;
    start = end + 1;
  }
  return last;
}

}  // namespace bilateral::test

// Helpers of the driver tests: a free UDP port pair per test process, the exit statistics of a
// driver (--stats) and one sub-object of them.
#pragma once
#include <unistd.h>

#include <string>

#include "json_line.hpp"
#include "text_file.hpp"

namespace bilateral::test {

/// The part of a one-line JSON object from "key": on (json_number then reads inside it first).
inline std::string json_section(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  return at == std::string::npos ? std::string() : json.substr(at);
}

/// A port base distinct per test process and per `slot` (so tests of one binary never share).
inline int test_port(int base, int slot) { return base + (getpid() % 2000) * 8 + slot; }

}  // namespace bilateral::test

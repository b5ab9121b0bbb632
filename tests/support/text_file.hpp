// A whole text file as a string ("" when it cannot be read), for tests that inspect run outputs.
#pragma once
#include <fstream>
#include <sstream>
#include <string>

namespace bilateral::test {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace bilateral::test

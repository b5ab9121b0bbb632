// A small command-line parser shared by every executable: --help on everything, clear errors,
// and the DDS options every participant accepts (--profile, --profiles-file, --domain, --ns).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bilateral_dds/node.hpp"

namespace bilateral::dds {

class ArgParser {
 public:
  ArgParser(std::string program, std::string description);

  void option(const std::string& name, const std::string& metavar, const std::string& help, std::string* target);
  void option(const std::string& name, const std::string& metavar, const std::string& help, double* target);
  void option(const std::string& name, const std::string& metavar, const std::string& help, int* target);
  /// A repeatable option: every occurrence appends its value.
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::vector<std::string>* target);
  /// An option checked by its own rule: check returns "" when it took the value, else why not
  /// (the parse then exits 2 naming the option, the value and the reason).
  void option(const std::string& name, const std::string& metavar, const std::string& help,
              std::function<std::string(const std::string&)> check);
  void flag(const std::string& name, const std::string& help, bool* target);
  /// Text printed after the options by --help (e.g. the component's parameter table).
  void epilog(const std::string& text);
  /// Positional arguments, in order; optional ones may be missing.
  void positional(const std::string& metavar, const std::string& help, std::string* target, bool required = true);
  /// Adds --profile, --profiles-file, --domain, --ns and --name bound to opts.
  void dds_options(NodeOptions* opts);

  /// Parses argv. Prints usage and exits 0 on --help; prints the error + usage hint and
  /// exits 2 on a bad argument. Returns normally otherwise.
  void parse(int argc, char** argv);
  std::string usage() const;

 private:
  struct Opt {
    std::string name, metavar, help;
    std::function<std::string(const std::string&)> set;  // "" = taken, else why not
    bool is_flag = false;
  };
  struct Pos {
    std::string metavar, help;
    std::string* target;
    bool required;
  };
  std::string program_, description_, epilog_;
  std::vector<Opt> opts_;
  std::vector<Pos> pos_;
};

}  // namespace bilateral::dds

// The component set of a simulated run started one by one, as the launch manifest starts them
// (bilateral_app/launch_manifest.hpp), so single components can be killed and restarted, or a
// few started alone. Every process is stopped by PID when the set goes.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bilateral_app/launch_manifest.hpp"
#include "child_process.hpp"

namespace bilateral::test {

class ProcessSet {
 public:
  /// bin: the installed executables; config: the installed configuration (scenarios/,
  /// components/, launch/); dir: where the logs go.
  ProcessSet(std::string bin, std::string config, std::string dir)
      : bin_(std::move(bin)), config_(std::move(config)), dir_(std::move(dir)) {}
  /// Every component of a simulated run (with --param overrides for those they name).
  void start_all(const std::vector<std::string>& params = {}, std::vector<std::string> env = {}) {
    for (const auto& e : bilateral::app::launch_plan(manifest(), vars(params))) start(e.name, params, env);
  }
  /// One component as the launch manifest starts it.
  void start(const std::string& name, std::vector<std::string> params = {}, std::vector<std::string> env = {}) {
    const auto entry = bilateral::app::launch_entry(manifest(), vars(params), name);
    std::vector<std::string> argv = {bin_ + "/" + name};
    argv.insert(argv.end(), entry.args.begin(), entry.args.end());
    procs_[name] =
        std::make_unique<ChildProcess>(argv, dir_ + "/" + name + "." + std::to_string(++starts_) + ".log", env);
  }
  int stop(const std::string& name) { return procs_.at(name)->stop(); }
  bool running(const std::string& name) { return procs_.at(name)->running(); }
  std::string log(const std::string& name) { return procs_.at(name)->log(); }
  std::string scenario() const { return config_ + "/scenarios/door.yaml"; }
  /// The launch manifest's variables of this set (for tests that start the manifest otherwise).
  bilateral::app::LaunchVars vars(const std::vector<std::string>& params) const {
    bilateral::app::LaunchVars v;
    v.scenario = scenario();
    v.config_dir = config_ + "/components";
    v.params = params;
    return v;
  }
  ~ProcessSet() {
    for (auto& [name, p] : procs_) p->stop();
  }

 private:
  std::string manifest() const { return config_ + "/launch/system.yaml"; }
  std::string bin_, config_, dir_;
  int starts_ = 0;
  std::map<std::string, std::unique_ptr<ChildProcess>> procs_;
};

}  // namespace bilateral::test

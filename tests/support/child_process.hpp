// A child process started by a test and always stopped by its PID (SIGTERM, then SIGKILL),
// also when the test fails. Never by name.
#pragma once
#include <string>
#include <vector>

namespace bilateral::test {

class ChildProcess {
 public:
  /// Starts argv[0] with the given arguments; stdout/stderr go to log_path ("" = inherit).
  /// own_group: the child leads a process group of its own (as a terminal's foreground job), so
  /// interrupt_group() reaches it and every process it starts, as Ctrl-C would.
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path = "",
               const std::vector<std::string>& extra_env = {}, bool own_group = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int pid() const { return pid_; }
  bool running();
  /// Waits up to timeout_s for exit; returns the exit code, 128+signal, or -1 on timeout.
  int wait(double timeout_s);
  /// SIGTERM, wait up to grace_s, then SIGKILL. Returns the exit status as wait() does.
  int stop(double grace_s = 3.0);
  std::string log() const;
  /// SIGINT to the child's process group (needs own_group): what Ctrl-C in a terminal does.
  void interrupt_group();

 private:
  bool own_group_ = false;
  int pid_ = -1;
  int status_ = -1;
  bool reaped_ = false;
  std::string log_path_;
};

/// A temporary file path unique to this process.
std::string temp_path(const std::string& stem);

}  // namespace bilateral::test

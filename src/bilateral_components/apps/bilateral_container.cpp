// bilateral_container: several components in one process, each in its own thread with its own
// participant (as separate executables would be), so Fast DDS delivers between them
// intra-process. The same shells the executables run (bilateral_shells/shells.hpp).
//   bilateral_container setpoint_selector --scenario S -- position_controller -- uav_sim ...
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "bilateral_dds/log.hpp"
#include "bilateral_dds/node.hpp"
#include "bilateral_dds/shutdown.hpp"
#include "bilateral_shells/shells.hpp"

int main(int argc, char** argv) {
  auto usage = [] {
    std::printf(
        "usage: bilateral_container COMPONENT [ARGS...] [-- COMPONENT [ARGS...]]...\n\n"
        "Runs the components in one process, each in its own thread with its own DDS participant\n"
        "(intra-process delivery between them). Each takes its usual options (COMPONENT --help).\n"
        "SIGINT/SIGTERM stops all; the exit code is the largest of theirs.\n"
        "  --intraprocess  as the first argument: Fast DDS intra-process delivery between them\n"
        "                  (off by default: Fast DDS 2.9 can deadlock participants of one process on\n"
        "                  their liveliness announcements; off, they talk over loopback)\n\ncomponents:");
    for (const char* const* n = bilateral::shells::names(); *n; ++n) std::printf(" %s", *n);
    std::printf("\n");
  };
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  int first = 1;
  const bool intraprocess = std::strcmp(argv[1], "--intraprocess") == 0;
  if (intraprocess) ++first;
  std::vector<std::vector<std::string>> groups(1);
  for (int i = first; i < argc; ++i) {
    if (std::strcmp(argv[i], "--") == 0) {
      groups.emplace_back();
    } else {
      groups.back().push_back(argv[i]);
    }
  }
  for (const auto& g : groups) {
    if (g.empty() || !bilateral::shells::find(g.front())) {
      std::fprintf(stderr, "bilateral_container: error: '%s' is not a component (see --help)\n",
                   g.empty() ? "" : g.front().c_str());
      return 2;
    }
  }
  bilateral::dds::install_shutdown_handlers();
  bilateral::dds::install_crash_report();  // a crash names the component's thread
  bilateral::dds::set_intraprocess_delivery(intraprocess);
  bilateral::dds::set_log_identity("bilateral_container");
  bilateral::dds::lock_log_identity();  // the components' own names would overwrite each other
  std::vector<int> rc(groups.size(), 0);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    threads.emplace_back([&, k] {
      bilateral::dds::name_this_thread(groups[k].front());  // inherited by its Fast DDS threads
      std::vector<char*> args;
      for (auto& a : groups[k]) args.push_back(a.data());
      args.push_back(nullptr);
      rc[k] = bilateral::shells::find(groups[k].front())(static_cast<int>(args.size() - 1), args.data());
      if (rc[k] != 0) bilateral::dds::request_shutdown();  // one failed: the set is incomplete
    });
  }
  for (auto& t : threads) t.join();
  int worst = 0;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    if (rc[k] != 0) std::fprintf(stderr, "bilateral_container: %s exited %d\n", groups[k].front().c_str(), rc[k]);
    worst = std::max(worst, rc[k]);
  }
  return worst;
}

// bench_latency: end-to-end latency through the real processes on loopback.
//  1. state -> cmd_vel: this process publishes /uav/state at 100 Hz; setpoint_selector and
//     position_controller (child processes) turn it into /uav/cmd_vel; for every state sample
//     that makes a setpoint due, the time until its cmd_vel arrives here.
//  2. target -> path: /uav/target published here -> path_generator (child) -> /uav/path here.
//  3. the floor: a bare round trip (2 hops, the same Odometry sample, the same QoS and rate)
//     to a copy of this program in --echo mode, which republishes what it receives. On a
//     quiet host it is about 50 us (docs/platform_notes.md); state -> cmd_vel (3 hops) is about 1.5 of it.
//   bench_latency [--samples N] [--bin DIR] [--profile NAME]   (children stopped by PID)
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "bilateral_app/convert.hpp"
#include "bilateral_core/safety_limits.hpp"
#include "bilateral_app/launch_manifest.hpp"
#include "bilateral_shells/shells.hpp"
#include "bilateral_dds/pubsub.hpp"
#include "bilateral_dds/shutdown.hpp"

extern char** environ;
namespace bd = bilateral::dds;
namespace app = bilateral::app;
using Clock = std::chrono::steady_clock;

namespace {
pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> a;
  for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  pid_t pid = -1;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (posix_spawn(&pid, a[0], &fa, nullptr, a.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}
void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  for (int k = 0; k < 50; ++k) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}
double pct(std::vector<double> v, double p) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}
}  // namespace

// --echo: /bench/ping -> /bench/pong, unchanged, until SIGTERM.
int run_echo(const std::string& profile, const bd::SecurityOptions& security) {
  bd::NodeOptions o;
  o.name = "bench_latency_echo";
  o.profile = profile;
  o.security = security;
  bd::Node node(o);
  bd::Publisher<nav_msgs::msg::Odometry> pong(node, "/bench/pong", bd::QosClass::StateStream);
  bd::Subscriber<nav_msgs::msg::Odometry> ping(node, "/bench/ping", bd::QosClass::StateStream,
                                               [&](const nav_msgs::msg::Odometry& m) { pong.publish(m); });
  while (!bd::shutdown_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return 0;
}

// --hop-floor: one intra-process hop (two participants of this process, Fast DDS delivering in
// the writer's thread), the same Odometry sample and QoS, measured back to back (the core
// stays busy and warm) and at 100 Hz (the core idles 10 ms between samples, as in the system).
// Their ratio is what the host's idle costs a hop, with no socket and no thread hand-off.
// Returns the figures as JSON members ("" when nothing was delivered).
std::string hop_floor_json(const std::string& profile, int samples) {
  bd::set_intraprocess_delivery(true);
  bd::NodeOptions oa, ob;
  oa.name = "bench_hop_writer";
  ob.name = "bench_hop_reader";
  oa.profile = ob.profile = profile;
  bd::Node a(oa), b(ob);
  std::atomic<uint64_t> got{0};
  std::atomic<bool> other_thread{false};
  Clock::time_point got_t{};
  const auto writer_thread = std::this_thread::get_id();
  bd::Subscriber<nav_msgs::msg::Odometry> sub(b, "/bench/hop", bd::QosClass::StateStream,
                                              [&](const nav_msgs::msg::Odometry&) {
                                                got_t = Clock::now();
                                                if (std::this_thread::get_id() != writer_thread) other_thread = true;
                                                ++got;
                                              });
  bd::Publisher<nav_msgs::msg::Odometry> pub(a, "/bench/hop", bd::QosClass::StateStream);
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while ((pub.counters().matched < 1 || sub.counters().matched < 1) && Clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  bilateral::core::UavState s;
  s.position = {1.0, 1.0, 1.0};
  auto measure = [&](bool idle_between) {
    std::vector<double> us;
    auto next = Clock::now();
    for (int k = 0; k < samples && !bd::shutdown_requested(); ++k) {
      const uint64_t before = got;
      const auto msg = app::to_odometry(s, app::stamp_now());
      const auto t0 = Clock::now();
      pub.publish(msg);
      const auto wait_end = t0 + std::chrono::milliseconds(5);
      while (got == before && Clock::now() < wait_end) {
      }
      if (got > before) us.push_back(std::chrono::duration<double, std::micro>(got_t - t0).count());
      if (idle_between) {
        next += std::chrono::milliseconds(10);
        std::this_thread::sleep_until(next);
      }
    }
    return us;
  };
  const auto warm = measure(false), idle = measure(true);
  if (warm.empty() || idle.empty()) return "";
  char out[256];
  std::snprintf(out, sizeof out,
                "\"hop_back_to_back_p50_us\":%.1f,\"hop_back_to_back_p99_us\":%.1f,\"hop_at_100hz_p50_us\":%.1f,"
                "\"hop_at_100hz_p99_us\":%.1f,\"delivered_in_writer_thread\":%s",
                pct(warm, 0.5), pct(warm, 0.99), pct(idle, 0.5), pct(idle, 0.99), other_thread ? "false" : "true");
  return out;
}

int main(int argc, char** argv) {
  int samples = 2000;
  bool echo = false, hop_floor = false;
  std::string bin = BILATERAL_BIN_DIR, config = BILATERAL_CONFIG_DIR, profile = "localhost";
  std::vector<std::string> params;
  bool composed = false, intraprocess = false;
  bd::SecurityOptions security;  // --secure KEYSTORE [--secure-encrypt]; --identity for --echo
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--samples" && i + 1 < argc)
      samples = std::stoi(argv[++i]);
    else if (a == "--bin" && i + 1 < argc)
      bin = argv[++i];
    else if (a == "--profile" && i + 1 < argc)
      profile = argv[++i];
    else if (a == "--echo")
      echo = true;
    else if (a == "--config-dir" && i + 1 < argc)
      config = argv[++i];
    else if (a == "--param" && i + 1 < argc)
      params.push_back(argv[++i]);
    else if (a == "--composed")
      composed = true;
    else if (a == "--intraprocess")
      intraprocess = true;
    else if (a == "--hop-floor")
      hop_floor = true;
    else if (a == "--secure" && i + 1 < argc)
      security.keystore = argv[++i];
    else if (a == "--secure-encrypt")
      security.encrypt = true;
    else if (a == "--identity" && i + 1 < argc)
      security.enclave = argv[++i];
    else {
      std::printf(
          "usage: bench_latency [--samples N] [--bin DIR] [--config-dir DIR] [--profile NAME] [--param C.KEY=VALUE]\n"
          "                     [--composed [--intraprocess]] [--hop-floor] [--secure KEYSTORE [--secure-encrypt]]\n\n"
          "End-to-end latency "
          "state -> cmd_vel and target -> path through the component processes, and\nthe bare 2-hop round trip of this "
          "host as its floor (--echo is the helper it spawns).\n--composed: the components and the echo run as threads "
          "of this "
          "process (the shells of\nbilateral_container, each its own participant); --intraprocess: with Fast DDS "
          "intra-process delivery\n(see bilateral_container --help for its risk).\n--hop-floor: only one "
          "intra-process hop between two participants of this process, back to back\nand at 100 Hz (what the "
          "idle host costs a hop).\n--secure: every participant with DDS Security (launch_scripts/keystore.sh init "
          "KEYSTORE --bench\n"
          "adds the bench's two identities, bench_latency and bench_latency_echo); --secure-encrypt: payloads "
          "encrypted.\n");
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  bd::install_shutdown_handlers();
  if (echo) return run_echo(profile, security);
  std::vector<std::string> secure_args;
  if (!security.keystore.empty()) {
    secure_args = {"--secure", security.keystore};
    if (security.encrypt) secure_args.push_back("--secure-encrypt");
  }
  if (hop_floor) {
    const std::string hop = hop_floor_json(profile, samples);
    std::printf("{\"hop_samples\":%d%s%s}\n", samples, hop.empty() ? "" : ",", hop.c_str());
    return hop.empty() ? 1 : 0;
  }
  // The three components of the hop chain as the launch manifest starts them.
  bilateral::app::LaunchVars lv;
  lv.scenario = config + "/scenarios/door.yaml";
  lv.config_dir = config + "/components";
  lv.params = params;  // e.g. position_controller.trigger=state
  const std::string manifest = config + "/launch/system.yaml";
  std::vector<pid_t> kids;
  std::vector<std::thread> composed_threads;
  std::vector<std::vector<std::string>> composed_args;
  for (const char* name : {"path_generator", "setpoint_selector", "position_controller"}) {
    const auto e = bilateral::app::launch_entry(manifest, lv, name);
    std::vector<std::string> argv = {bin + "/" + name, "--profile", profile};
    argv.insert(argv.end(), secure_args.begin(), secure_args.end());
    argv.insert(argv.end(), e.args.begin(), e.args.end());
    if (composed) {
      argv[0] = name;
      composed_args.push_back(argv);
    } else {
      kids.push_back(spawn(argv));
    }
  }
  if (composed) {
    bd::set_intraprocess_delivery(intraprocess);
    bd::set_log_identity("bench_latency");
    bd::lock_log_identity();
    for (auto& argv : composed_args) {
      composed_threads.emplace_back([&argv] {
        std::vector<char*> a;
        for (auto& x : argv) a.push_back(x.data());
        a.push_back(nullptr);
        bilateral::shells::find(argv[0])(static_cast<int>(a.size() - 1), a.data());
      });
    }
    composed_threads.emplace_back([&profile, &security] { run_echo(profile, security); });
  } else {
    std::vector<std::string> e = {"/proc/self/exe", "--echo", "--profile", profile};
    e.insert(e.end(), secure_args.begin(), secure_args.end());
    kids.push_back(spawn(e));
  }
  int rc = 0;
  {
    bd::NodeOptions o;
    o.name = "bench_latency";
    o.profile = profile;
    o.security = security;
    o.security.enclave.clear();  // its own identity, /bench_latency
    const auto created = Clock::now();
    bd::Node node(o);
    bd::Publisher<nav_msgs::msg::Odometry> state_pub(node, bd::topics::kState);
    bd::Publisher<geometry_msgs::msg::PointStamped> target_pub(node, bd::topics::kTarget);
    bd::Publisher<bilateral_msgs::msg::SafetyDistance> rs_pub(node, bd::topics::kSafetyDistance);
    std::mutex m;
    std::condition_variable cv;
    Clock::time_point last_cmd{}, last_path{}, last_setpoint{};
    uint64_t cmds = 0, paths = 0;
    bd::Subscriber<geometry_msgs::msg::Twist> cmd_sub(node, bd::topics::kCmdVel, [&](const geometry_msgs::msg::Twist&) {
      std::lock_guard<std::mutex> l(m);
      last_cmd = Clock::now();
      ++cmds;
      cv.notify_all();
    });
    bd::Subscriber<bilateral_msgs::msg::Setpoint> sp_sub(node, bd::topics::kSetpoint,
                                                         [&](const bilateral_msgs::msg::Setpoint&) {
                                                           std::lock_guard<std::mutex> l(m);
                                                           last_setpoint = Clock::now();
                                                         });
    bd::Subscriber<nav_msgs::msg::Path> path_sub(node, bd::topics::kPath, [&](const nav_msgs::msg::Path&) {
      std::lock_guard<std::mutex> l(m);
      last_path = Clock::now();
      ++paths;
      cv.notify_all();
    });
    bilateral::core::UavState s;
    s.position = {1.0, 1.0, 1.0};
    auto send_state = [&] { state_pub.publish(app::to_odometry(s, app::stamp_now())); };
    bilateral_msgs::msg::SafetyDistance rs;
    namespace ed = bilateral::core::experiment_decl;  // the experiment's r_s at its top level
    rs.r_s(ed::r_o.default_value);
    rs.r_i(ed::r_i.default_value);
    rs.r_o(ed::r_o.default_value);
    rs.level(static_cast<int>(ed::levels.default_value) - 1);
    rs.level_count(static_cast<int>(ed::levels.default_value));
    rs_pub.publish(rs);
    // Wait for every endpoint to match (bounded), feeding state so path_generator knows x_c.
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while ((state_pub.counters().matched < 3 || cmd_sub.counters().matched < 1 || path_sub.counters().matched < 1) &&
           Clock::now() < deadline) {
      send_state();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    // Time to discovery: from this participant's creation (the components were spawned just
    // before) until every endpoint of the chain matched it, authentication included when secured.
    const double discovery_ms = std::chrono::duration<double, std::milli>(Clock::now() - created).count();
    // 2. target -> path
    std::vector<double> plan_ms;
    for (int k = 0; k < 40 && !bd::shutdown_requested(); ++k) {
      geometry_msgs::msg::PointStamped t;
      t.point(app::point(k % 2 ? bilateral::core::Vec2(4.0, 5.0) : bilateral::core::Vec2(1.5, 4.8)));
      uint64_t before;
      {
        std::lock_guard<std::mutex> l(m);
        before = paths;
      }
      const auto t0 = Clock::now();
      target_pub.publish(t);
      std::unique_lock<std::mutex> l(m);
      if (cv.wait_for(l, std::chrono::seconds(2), [&] { return paths > before; })) {
        plan_ms.push_back(std::chrono::duration<double, std::milli>(last_path - t0).count());
      }
      l.unlock();
      send_state();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    // 1. state -> cmd_vel, at 100 Hz. path_generator is no longer needed (the latched path stays
    // with the selector): stopping it leaves the two processes under test a core each.
    if (!composed) {  // (composed: it stays, idle, in its thread)
      stop(kids[0]);
      kids[0] = -1;
    }
    std::vector<double> lat_us, sp_us;
    auto next = Clock::now();
    for (int k = 0; k < samples && !bd::shutdown_requested(); ++k) {
      s.position.x() = 1.0 + 0.0001 * (k % 100);
      uint64_t before;
      {
        std::lock_guard<std::mutex> l(m);
        before = cmds;
      }
      const auto t0 = Clock::now();
      send_state();
      std::unique_lock<std::mutex> l(m);
      if (cv.wait_for(l, std::chrono::milliseconds(8), [&] { return cmds > before; })) {
        lat_us.push_back(std::chrono::duration<double, std::micro>(last_cmd - t0).count());
        if (last_setpoint > t0) sp_us.push_back(std::chrono::duration<double, std::micro>(last_setpoint - t0).count());
      }
      l.unlock();
      next += std::chrono::milliseconds(10);
      std::this_thread::sleep_until(next);
    }
    // 3. The floor: bare round trips at the same rate.
    bd::Publisher<nav_msgs::msg::Odometry> ping_pub(node, "/bench/ping", bd::QosClass::StateStream);
    uint64_t pongs = 0;
    Clock::time_point last_pong{};
    bd::Subscriber<nav_msgs::msg::Odometry> pong_sub(node, "/bench/pong", bd::QosClass::StateStream,
                                                     [&](const nav_msgs::msg::Odometry&) {
                                                       std::lock_guard<std::mutex> l(m);
                                                       last_pong = Clock::now();
                                                       ++pongs;
                                                       cv.notify_all();
                                                     });
    const auto ping_deadline = Clock::now() + std::chrono::seconds(10);
    while ((ping_pub.counters().matched < 1 || pong_sub.counters().matched < 1) && Clock::now() < ping_deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::vector<double> rtt_us;
    next = Clock::now();
    for (int k = 0; k < samples && !bd::shutdown_requested(); ++k) {
      uint64_t before;
      {
        std::lock_guard<std::mutex> l(m);
        before = pongs;
      }
      const auto t0 = Clock::now();
      ping_pub.publish(app::to_odometry(s, app::stamp_now()));
      std::unique_lock<std::mutex> l(m);
      if (cv.wait_for(l, std::chrono::milliseconds(8), [&] { return pongs > before; }))
        rtt_us.push_back(std::chrono::duration<double, std::micro>(last_pong - t0).count());
      l.unlock();
      next += std::chrono::milliseconds(10);
      std::this_thread::sleep_until(next);
    }
    // Composed with intra-process delivery: the one-hop floor too, in the same run.
    const std::string hop = composed && intraprocess ? hop_floor_json(profile, samples) : "";
    std::printf(
        "{\"state_samples\":%d,\"cmd_vel_responses\":%zu,\"state_to_cmd_vel_p50_us\":%.1f,"
        "\"state_to_cmd_vel_p99_us\":%.1f,\"state_to_cmd_vel_max_us\":%.1f,\"target_to_path_p50_ms\":%.3f,"
        "\"target_to_path_p99_ms\":%.3f,\"plans\":%zu,\"state_to_setpoint_p50_us\":%.1f,"
        "\"state_to_setpoint_p99_us\":%.1f,\"round_trip_p50_us\":%.1f,\"round_trip_p99_us\":%.1f,"
        "\"discovery_ms\":%.1f,\"secured\":%s,\"encrypted\":%s,"
        "\"profile\":\"%s\",\"composed\":%s,\"intraprocess\":%s%s%s}\n",
        samples, lat_us.size(), pct(lat_us, 0.5), pct(lat_us, 0.99), pct(lat_us, 1.0), pct(plan_ms, 0.5),
        pct(plan_ms, 0.99), plan_ms.size(), pct(sp_us, 0.5), pct(sp_us, 0.99), pct(rtt_us, 0.5), pct(rtt_us, 0.99),
        discovery_ms, security.keystore.empty() ? "false" : "true", security.encrypt ? "true" : "false",
        profile.c_str(), composed ? "true" : "false", composed && intraprocess ? "true" : "false",
        hop.empty() ? "" : ",", hop.c_str());
    if (lat_us.empty() || plan_ms.empty()) rc = 1;
  }
  for (pid_t p : kids) stop(p);
  bd::request_shutdown();  // the composed components' loops end
  for (auto& t : composed_threads) t.join();
  return rc;
}

#include "bilateral_replay/node_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "bilateral_app/trial_nodes.hpp"
#include "bilateral_dds/message_text.hpp"
#include "bilateral_dds/topics.hpp"
#include "bilateral_replay/replay_binder.hpp"

namespace bilateral::replay {
namespace {
namespace T = dds::topics;
namespace N = nodes;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A recorded sample: its arrival at the recorder (the time every reader on the host had it,
// within a loopback hop), its header stamp (when its writer published it) and its writer's
// sequence number. Times in seconds from the recording's first message.
struct Rec {
  double t = 0, stamp = 0;
  uint64_t seq = 0;
  std::size_t order = 0;  // in the file
  const std::vector<uint8_t>* cdr = nullptr;
};
using Recorded = std::map<std::string, std::vector<Rec>>;

// --- value differences, per message type: 0 equal, kInf for a discrete field that differs ---
double d3(const geometry_msgs::msg::Point& a, const geometry_msgs::msg::Point& b) {
  return std::max({std::fabs(a.x() - b.x()), std::fabs(a.y() - b.y()), std::fabs(a.z() - b.z())});
}
double d3(const geometry_msgs::msg::Vector3& a, const geometry_msgs::msg::Vector3& b) {
  return std::max({std::fabs(a.x() - b.x()), std::fabs(a.y() - b.y()), std::fabs(a.z() - b.z())});
}
double diff(const nav_msgs::msg::Odometry& a, const nav_msgs::msg::Odometry& b) {
  return std::max(d3(a.pose().pose().position(), b.pose().pose().position()),
                  d3(a.twist().twist().linear(), b.twist().twist().linear()));
}
double diff(const bilateral_msgs::msg::Setpoint& a, const bilateral_msgs::msg::Setpoint& b) {
  const double e =
      std::max({d3(a.x_sp(), b.x_sp()), d3(a.x_c(), b.x_c()), d3(a.x_p(), b.x_p()), std::fabs(a.r_s() - b.r_s())});
  // A flag decided on a time threshold (blocked after blocked_time) may flip one sample apart
  // when the sample's arrival is that close to it: not exact, but within the bound; the help
  // requests themselves are judged as warnings.
  const bool flags = a.blocked() == b.blocked() && a.target_reached() == b.target_reached() && a.hover() == b.hover() &&
                     a.relocated() == b.relocated() && a.r_max_limited() == b.r_max_limited() &&
                     a.path_index() == b.path_index();
  return flags ? e : std::max(e, 1e-5);
}
double diff(const geometry_msgs::msg::Twist& a, const geometry_msgs::msg::Twist& b) {
  return std::max(d3(a.linear(), b.linear()), d3(a.angular(), b.angular()));
}
double diff(const nav_msgs::msg::Path& a, const nav_msgs::msg::Path& b) {
  if (a.poses().size() != b.poses().size()) return kInf;
  double e = 0;
  for (std::size_t k = 0; k < a.poses().size(); ++k)
    e = std::max(e, d3(a.poses()[k].pose().position(), b.poses()[k].pose().position()));
  return e;
}
double diff(const nav_msgs::msg::OccupancyGrid& a, const nav_msgs::msg::OccupancyGrid& b) {
  return a.data() == b.data() && a.info().width() == b.info().width() ? 0.0 : kInf;
}
double diff(const bilateral_msgs::msg::SafetyDistance& a, const bilateral_msgs::msg::SafetyDistance& b) {
  return a.level() == b.level() ? std::fabs(a.r_s() - b.r_s()) : kInf;
}
double diff(const bilateral_msgs::msg::Warning& a, const bilateral_msgs::msg::Warning& b) {
  return a.code() == b.code() && a.active() == b.active() ? 0.0 : kInf;
}
double diff(const bilateral_msgs::msg::Gesture& a, const bilateral_msgs::msg::Gesture& b) {
  return a.gesture() == b.gesture() && a.previous() == b.previous() ? 0.0 : kInf;
}
double diff(const bilateral_msgs::msg::MyoState& a, const bilateral_msgs::msg::MyoState& b) {
  return a.pose() == b.pose() && a.roll() == b.roll() ? 0.0 : kInf;
}
double diff(const bilateral_msgs::msg::HapticCue& a, const bilateral_msgs::msg::HapticCue& b) {
  return a.pattern() == b.pattern() && a.warning_code() == b.warning_code() && a.intensity() == b.intensity() ? 0.0
                                                                                                              : kInf;
}
double diff(const geometry_msgs::msg::PointStamped& a, const geometry_msgs::msg::PointStamped& b) {
  return d3(a.point(), b.point());
}
double diff(const bilateral_msgs::msg::FleetPosition& a, const bilateral_msgs::msg::FleetPosition& b) {
  // It repeats a state sample the planner received (position, velocity) with the UAV's disc and
  // whether it holds for another UAV: replayed from the same states it is the same.
  if (a.uav() != b.uav() || a.room() != b.room() || a.holding() != b.holding()) return kInf;
  return std::max({d3(a.position(), b.position()), d3(a.velocity(), b.velocity()), std::fabs(a.radius() - b.radius())});
}
template <class M>
double diff(const M&, const M&) {
  return std::numeric_limits<double>::quiet_NaN();  // no comparison defined: the topic is not judged
}

// How a topic's samples are compared: their value difference, the largest allowed, and the
// largest time difference (streams are published when their input arrives; events may wait for
// a tick).
using Diff = std::function<double(const std::vector<uint8_t>&, const std::vector<uint8_t>&)>;
struct Judge {
  Diff diff;
  std::function<std::string(const std::vector<uint8_t>&)> source;  // a warning's source, else ""
  std::function<std::string(const std::vector<uint8_t>&)> text;    // the sample as JSON
  // A pair within tolerance is exact. A live asynchronous system is not a function of the
  // recorded order alone: an input that reached the live node a moment after (before) another,
  // while the recorder saw them the other way round, gives one sample computed from its
  // neighbour's input (measured: a command 0.04 apart, a state 2.5 um apart). So a topic agrees
  // when at least min_exact of its pairs are exact and none is further apart than bound.
  double tolerance = 0, bound = 0, min_exact = 1.0, time_tolerance = 0;
  // For a stream judged by its changes: each facet's changes separately.
  std::vector<Diff> facets;
  bool latched = false;  // transient-local: the recorder may get it long after its publication
};
std::map<std::string, Judge> judges() {
  std::map<std::string, Judge> j;
  T::for_each([&](const auto& topic) {
    using M = typename std::decay_t<decltype(topic)>::Type;
    Judge g;
    g.text = [](const std::vector<uint8_t>& a) {
      M x;
      return dds::from_cdr(a, x) ? dds::to_json(x) : std::string("(undecodable)");
    };
    g.diff = [](const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
      M x, y;
      if (!dds::from_cdr(a, x) || !dds::from_cdr(b, y)) return kInf;
      return diff(x, y);
    };
    if constexpr (std::is_same_v<M, bilateral_msgs::msg::Warning>) {
      g.source = [](const std::vector<uint8_t>& a) {
        M w;
        return dds::from_cdr(a, w) ? w.source() : std::string();
      };
    }
    const bool stream = topic.qos == dds::QosClass::StateStream || topic.qos == dds::QosClass::CommandStream;
    g.tolerance = 1e-6;  // metres (and m/s): the replay repeats the live arithmetic
    g.bound = 1e-6;
    g.time_tolerance = stream ? 0.05 : 0.1;
    g.facets = {g.diff};
    g.latched = topic.qos == dds::QosClass::Latched;
    j[topic.name] = g;
  });
  // The streams computed from several inputs (see Judge). The model integrates: a command
  // applied one tick apart leaves every later state a few um off (measured 2.5 um), so its states
  // are bounded, not counted.
  j[T::kState.name].bound = 0.001;  // m, m/s
  j[T::kState.name].min_exact = 0;
  j[T::kSetpoint.name].bound = 0.01;  // m
  j[T::kSetpoint.name].min_exact = 0.98;
  // The controller computes each command from the latest state when a setpoint arrives, so a
  // state and a setpoint reordered on the way make a command inexact: 1.1 % of them on an idle
  // host, 2.3 % in a CI run on a loaded one; 95 % exact is required, no command beyond the bound.
  j[T::kCmdVel.name].bound = 0.1;  // of the full-scale command
  j[T::kCmdVel.name].min_exact = 0.95;
  // The Myo: its pose changes. Its roll is not judged sample by sample: the simulated operator
  // stops rolling at the tick where it sees the path's furthest visible point move on, and a
  // setpoint that reached it just after a tick live but just before it in the recording makes
  // one roll step more or less (measured: once in four runs); the r_s levels that follow from
  // the recorded roll are judged exactly at parameter_handler.
  j[T::kMyo.name].facets = {[](const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    bilateral_msgs::msg::MyoState x, y;
    return dds::from_cdr(a, x) && dds::from_cdr(b, y) && x.pose() == y.pose() ? 0.0 : kInf;
  }};
  return j;
}

// One node, fed its recorded inputs at their arrival times, ticked at ticks (or every
// tick_period() from its first input when ticks is empty), started at start_t.
template <class Node, class Make>
std::map<std::string, std::vector<CapturedSample>> run_node(Make make, const Recorded& rec, std::vector<double> ticks,
                                                            double start_t, double end_t) {
  ReplayBinder b;
  b.bind<Node>(make);
  // The node's recorded inputs, each with its topic, in the order the recorder received them.
  struct Input {
    const Rec* rec;
    const std::string* topic;
  };
  std::vector<Input> inputs;
  for (const auto& [topic, samples] : rec) {
    if (!b.takes(topic)) continue;
    for (const auto& r : samples) inputs.push_back({&r, &topic});
  }
  std::sort(inputs.begin(), inputs.end(), [](const Input& x, const Input& y) { return x.rec->order < y.rec->order; });
  if (b.has_tick() && ticks.empty()) {
    // The live process ticked from its start: before its first input when its first output
    // was a tick's (position_controller's hover before any setpoint), so the ticks begin at the
    // earlier of its first input and its first own output (warnings excepted: shared).
    double first = inputs.empty() ? end_t : inputs.front().rec->t;
    for (const auto& topic : b.output_topics()) {
      const auto it = rec.find(topic);
      if (topic != T::kWarning.name && it != rec.end() && !it->second.empty())
        first = std::min(first, it->second.front().t);
    }
    for (double t = first; t <= end_t; t += b.tick_period()) ticks.push_back(t);
  }
  b.start(start_t);
  std::size_t i = 0, k = 0;
  while (i < inputs.size() || k < ticks.size()) {
    // An input that arrived before (or at) a tick is delivered first.
    if (k >= ticks.size() || (i < inputs.size() && inputs[i].rec->t <= ticks[k])) {
      b.deliver(*inputs[i].topic, *inputs[i].rec->cdr, inputs[i].rec->t);
      ++i;
    } else {
      if (b.has_tick()) b.tick(ticks[k]);
      ++k;
    }
  }
  return b.outputs();
}

// How the live and the replayed samples of a topic are paired.
enum class Pairing {
  Sequence,  // the k-th sample of the writer (its sequence number) with the k-th replayed: a
             // node that publishes on every tick of a schedule the replay repeats (uav_sim)
  Time,      // in time order, each live sample with the replayed one within 0.6 periods: a
             // stream published on its inputs (setpoints, commands)
  Changes,   // only where the value changes, in order, each within the time tolerance: a stream
             // whose changes are decided on the node's own ticks (the simulated operator's hand
             // and Myo: a change may fall one tick, or one Myo sample, earlier or later)
  Order,     // events, in order, each within the time tolerance
};
Pairing pairing_of(const std::string& topic, const Judge& j) {
  if (topic == T::kState.name) return Pairing::Sequence;
  if (topic == T::kRightHand.name || topic == T::kMyo.name) return Pairing::Changes;
  return j.time_tolerance <= 0.05 ? Pairing::Time : Pairing::Order;
}

void judge_outputs(const std::string& node, const std::map<std::string, std::vector<CapturedSample>>& out,
                   const Recorded& rec, double end_t, const std::map<std::string, Judge>& judge,
                   std::vector<TopicVerdict>& verdicts, const ReplaySetup& setup) {
  for (const auto& [topic, replayed_all] : out) {
    const Judge& j = judge.at(topic);
    const Pairing pairing = pairing_of(topic, j);
    TopicVerdict v;
    v.node = node;
    v.topic = topic;
    v.tolerance = j.tolerance;
    v.bound = j.bound;
    v.time_tolerance = pairing == Pairing::Changes ? 0.25 : j.time_tolerance;
    v.replayed = replayed_all.size();
    std::vector<const Rec*> live;
    if (const auto it = rec.find(topic); it != rec.end())
      for (const auto& r : it->second)
        if (!j.source || j.source(*r.cdr) == node) live.push_back(&r);
    v.recorded = live.size();
    // A latched sample reaches a reader when it matches, so its publication time is its stamp.
    const bool latched = j.latched;
    auto live_t = [latched](const Rec* r) { return latched ? r->stamp : r->t; };
    if (setup.dump && topic == setup.dump_topic) {
      for (const Rec* r : live) *setup.dump << node << " live " << r->t << " " << j.text(*r->cdr) << "\n";
      for (const auto& p : replayed_all) *setup.dump << node << " replayed " << p.t << " " << j.text(p.cdr) << "\n";
    }
    auto disagree = [&](double t, const std::string& why) {
      if (!v.agree) return;
      v.agree = false;
      v.first_disagreement_t = t;
      v.why = why;
    };
    // The replayed samples the live ones are judged against: from the one the first recorded
    // sample is (by its writer sequence number) when the recording began after the writer did.
    std::vector<const CapturedSample*> replayed;
    const std::size_t skip = !live.empty() && live.front()->seq > 1 ? live.front()->seq - 1 : 0;
    for (std::size_t k = skip; k < replayed_all.size(); ++k) replayed.push_back(&replayed_all[k]);
    std::vector<std::pair<const Rec*, const CapturedSample*>> pairs;
    std::vector<const Rec*> live_only;
    std::vector<const CapturedSample*> replay_only;
    if (pairing == Pairing::Sequence) {
      for (std::size_t n = 0; n < live.size(); ++n) {
        const std::size_t index = live[n]->seq > 0 ? live[n]->seq - 1 - skip : n;
        if (index < replayed.size())
          pairs.push_back({live[n], replayed[index]});
        else
          live_only.push_back(live[n]);
      }
      for (std::size_t k = live.empty() ? 0 : live.back()->seq - skip; k < replayed.size(); ++k)
        replay_only.push_back(replayed[k]);
    } else if (pairing == Pairing::Time) {
      std::vector<double> gaps;
      for (std::size_t n = 1; n < live.size(); ++n) gaps.push_back(live[n]->t - live[n - 1]->t);
      std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
      const double window = gaps.empty() ? 0.01 : 0.6 * gaps[gaps.size() / 2];
      auto near = [&](std::size_t n, std::size_t k) {
        return n < live.size() && k < replayed.size() && std::fabs(live[n]->t - replayed[k]->t) <= window;
      };
      auto fits = [&](std::size_t n, std::size_t k) {
        return near(n, k) && j.diff(*live[n]->cdr, replayed[k]->cdr) <= j.bound;
      };
      std::size_t n = 0, k = 0;
      while (n < live.size() || k < replayed.size()) {
        if (k >= replayed.size() || (n < live.size() && live[n]->t < replayed[k]->t - window)) {
          live_only.push_back(live[n++]);
        } else if (n >= live.size() || replayed[k]->t < live[n]->t - window) {
          replay_only.push_back(replayed[k++]);
        } else if (!fits(n, k) && fits(n + 1, k)) {
          live_only.push_back(live[n++]);  // one sample more live (an input order the recorder saw reversed)
        } else if (!fits(n, k) && fits(n, k + 1)) {
          replay_only.push_back(replayed[k++]);  // one more replayed
        } else {
          pairs.push_back({live[n++], replayed[k++]});
        }
      }
    } else if (pairing == Pairing::Order) {
      for (std::size_t n = 0; n < std::max(live.size(), replayed.size()); ++n) {
        if (n < live.size() && n < replayed.size())
          pairs.push_back({live[n], replayed[n]});
        else if (n < live.size())
          live_only.push_back(live[n]);
        else
          replay_only.push_back(replayed[n]);
      }
    }
    char why[240];
    if (pairing == Pairing::Changes) {
      // Per facet: the first sample and each that differs from its predecessor, in order; the
      // facet's values equal, each change within the time tolerance.
      for (const Diff& facet : j.facets) {
        std::vector<const Rec*> l;
        std::vector<const CapturedSample*> p;
        for (std::size_t n = 0; n < live.size(); ++n)
          if (n == 0 || facet(*live[n]->cdr, *live[n - 1]->cdr) > j.tolerance) l.push_back(live[n]);
        for (std::size_t k = 0; k < replayed.size(); ++k)
          if (k == 0 || facet(replayed[k]->cdr, replayed[k - 1]->cdr) > j.tolerance) p.push_back(replayed[k]);
        if (l.size() != p.size()) {
          std::snprintf(why, sizeof why, "%zu changes live, %zu replayed", l.size(), p.size());
          disagree(l.empty() ? 0.0 : l.back()->t, why);
        }
        for (std::size_t n = 0; n < std::min(l.size(), p.size()); ++n) {
          ++v.compared;
          const double e = facet(*l[n]->cdr, p[n]->cdr);
          v.max_error = std::max(v.max_error, e);
          v.max_time_error = std::max(v.max_time_error, std::fabs(l[n]->t - p[n]->t));
          if (e > j.tolerance || std::fabs(l[n]->t - p[n]->t) > v.time_tolerance) {
            std::snprintf(why, sizeof why, "change %zu: live at t = %.3f s, replayed at %.3f s, differing by %.3g",
                          n + 1, l[n]->t, p[n]->t, e);
            disagree(l[n]->t, why);
          }
        }
      }
    }
    std::size_t exact = 0;
    for (const auto& [r, p] : pairs) {
      const double e = j.diff(*r->cdr, p->cdr);
      if (std::isnan(e)) {
        v.why = "not compared (no comparison for its type)";
        break;
      }
      ++v.compared;
      if (e <= j.tolerance) ++exact;
      v.max_error = std::max(v.max_error, e);
      v.max_time_error = std::max(v.max_time_error, std::fabs(live_t(r) - p->t));
      if (e > j.bound) {
        std::snprintf(why, sizeof why, "the sample at t = %.3f s differs by %.3g (bound %.3g)", r->t, e, j.bound);
        disagree(r->t, why);
      } else if (std::fabs(live_t(r) - p->t) > v.time_tolerance) {
        std::snprintf(why, sizeof why, "live at t = %.3f s, replayed at %.3f s (tolerance %.2f s)", live_t(r), p->t,
                      v.time_tolerance);
        disagree(r->t, why);
      }
    }
    // A stream paired by time may have a sample more on one side (see Judge): it counts against
    // the exact fraction, as an inexact pair does.
    std::size_t unpaired = 0;
    if (pairing == Pairing::Time) {
      unpaired = live_only.size();
      for (const CapturedSample* p : replay_only)
        if (p->t <= end_t - 0.5) ++unpaired;
      live_only.clear();
      replay_only.clear();
    }
    if (pairing != Pairing::Changes) {
      const std::size_t judged = v.compared + unpaired;
      v.exact_fraction = judged ? static_cast<double>(exact) / static_cast<double>(judged) : 1.0;
      if (v.exact_fraction < j.min_exact) {
        std::snprintf(why, sizeof why, "%.1f %% of the samples exact (at least %.0f %% required)",
                      100 * v.exact_fraction, 100 * j.min_exact);
        disagree(-1, why);
      }
    }
    for (const Rec* r : live_only) {
      std::snprintf(why, sizeof why, "the live sample at t = %.3f s has no replayed counterpart", r->t);
      disagree(r->t, why);
    }
    // Samples the live node never published (the last half second excepted: the live processes
    // were stopped while the replay ran on to the recording's end).
    for (const CapturedSample* p : replay_only) {
      if (p->t > end_t - 0.5) continue;
      std::snprintf(why, sizeof why, "the replayed sample at t = %.3f s was never published live", p->t);
      disagree(p->t, why);
    }
    verdicts.push_back(v);
  }
}

// The recording must hold every command and state of the model from the first (the exact
// replay of the model needs them all): their writers' sequence numbers 1, 2, 3, ...
std::string missing(const Recorded& rec, const std::string& topic) {
  const auto it = rec.find(topic);
  if (it == rec.end() || it->second.empty()) return topic + ": not in the recording";
  uint64_t expect = 1;
  for (const auto& r : it->second) {
    if (r.seq != expect) {
      return topic + ": sample " + std::to_string(expect) + " is missing (the next recorded is " +
             std::to_string(r.seq) + ")" +
             (expect == 1 ? "; start uav_sim and position_controller with start_readers so that they wait for the "
                            "recorder"
                          : "");
    }
    ++expect;
  }
  return "";
}
}  // namespace

ReplayReport replay_recording(const mcap::ReadResult& file, const ReplaySetup& s) {
  ReplayReport report;
  // The recorded samples per topic, in file order, times from the first message.
  std::map<uint16_t, std::string> topic_of;
  for (const auto& c : file.channels) topic_of[c.id] = c.topic;
  uint64_t t0 = std::numeric_limits<uint64_t>::max(), t1 = 0;
  for (const auto& m : file.messages) {
    t0 = std::min(t0, m.log_time);
    t1 = std::max(t1, m.log_time);
  }
  Recorded rec;
  std::size_t order = 0;
  for (const auto& m : file.messages) {
    Rec r;
    r.t = 1e-9 * static_cast<double>(m.log_time - t0);
    r.stamp = 1e-9 * (static_cast<double>(m.publish_time) - static_cast<double>(t0));
    r.seq = m.sequence;
    r.order = order++;
    r.cdr = &m.data;
    rec[topic_of[m.channel_id]].push_back(r);
  }
  for (auto& [topic, v] : rec)
    std::stable_sort(v.begin(), v.end(), [](const Rec& a, const Rec& b) { return a.t < b.t; });
  for (const char* topic : {T::kState.name, T::kCmdVel.name, T::kSetpoint.name}) {
    const std::string why = missing(rec, topic);
    if (!why.empty()) {
      report.incomplete_why = why;
      return report;
    }
  }
  report.complete = true;
  const double end_t = 1e-9 * static_cast<double>(t1 - t0);
  const auto judge = judges();

  // Ticks where the live process ticked: uav_sim publishes a state on every tick, operator_sim
  // its hand position (the k-th sample of the writer is the k-th tick; the ones before the
  // recorder matched are extrapolated back at the period).
  auto ticks_of = [&](const std::string& topic, double period) {
    std::vector<double> ticks;
    const auto it = rec.find(topic);
    if (it == rec.end() || it->second.empty()) return ticks;
    const Rec& first = it->second.front();
    for (uint64_t k = 1; k < first.seq; ++k) ticks.push_back(first.stamp - static_cast<double>(first.seq - k) * period);
    for (const auto& r : it->second) ticks.push_back(r.stamp);
    return ticks;
  };
  auto first_stamp = [&](const std::string& topic) {
    const auto it = rec.find(topic);
    return it == rec.end() || it->second.empty() ? 0.0 : it->second.front().stamp;
  };

  const app::TrialPlan plan = app::make_trial_plan(s.sc, s.trials, s.seed);
  const double hand_period = 1.0 / s.cfg.op.hand_rate_hz;
  const std::vector<double> operator_ticks = ticks_of(T::kRightHand.name, hand_period);
  // The operator's start delay runs from its first tick, as the live shell starts it.
  app::TrialNodes make{
      s.sc, s.cfg, plan, s.seed * 7919ull + 17ull, -1, N::OperatorSimNode::kStartAtFirstTick, N::stamp_from_seconds};
  auto& v = report.topics;
  judge_outputs(N::UavSimNode::kName,
                run_node<N::UavSimNode>([&](N::UavSimNode::Outputs o) { return make.uav_sim(o); }, rec,
                                        ticks_of(T::kState.name, 1.0 / s.cfg.sim.state_rate_hz), 0.0, end_t),
                rec, end_t, judge, v, s);
  judge_outputs(N::PathGeneratorNode::kName,
                run_node<N::PathGeneratorNode>([&](N::PathGeneratorNode::Outputs o) { return make.path_generator(o); },
                                               rec, {}, first_stamp(T::kMap.name), end_t),
                rec, end_t, judge, v, s);
  judge_outputs(N::SetpointSelectorNode::kName,
                run_node<N::SetpointSelectorNode>(
                    [&](N::SetpointSelectorNode::Outputs o) { return make.setpoint_selector(o); }, rec, {}, 0.0, end_t),
                rec, end_t, judge, v, s);
  judge_outputs(
      N::PositionControllerNode::kName,
      run_node<N::PositionControllerNode>(
          [&](N::PositionControllerNode::Outputs o) { return make.position_controller(o); }, rec, {}, 0.0, end_t),
      rec, end_t, judge, v, s);
  judge_outputs(
      N::ParameterHandlerNode::kName,
      run_node<N::ParameterHandlerNode>([&](N::ParameterHandlerNode::Outputs o) { return make.parameter_handler(o); },
                                        rec, {}, first_stamp(T::kSafetyDistance.name), end_t),
      rec, end_t, judge, v, s);
  judge_outputs(
      N::FeedbackGeneratorNode::kName,
      run_node<N::FeedbackGeneratorNode>(
          [&](N::FeedbackGeneratorNode::Outputs o) { return make.feedback_generator(o); }, rec, {}, 0.0, end_t),
      rec, end_t, judge, v, s);
  judge_outputs(N::TaskManagerNode::kName,
                run_node<N::TaskManagerNode>([&](N::TaskManagerNode::Outputs o) { return make.task_manager(o); }, rec,
                                             {}, 0.0, end_t),
                rec, end_t, judge, v, s);
  judge_outputs(N::OperatorSimNode::kName,
                run_node<N::OperatorSimNode>([&](N::OperatorSimNode::Outputs o) { return make.operator_sim(o); }, rec,
                                             operator_ticks, make.operator_start, end_t),
                rec, end_t, judge, v, s);
  return report;
}

std::string report_json(const ReplayReport& r) {
  std::ostringstream os;
  os.precision(6);
  os << "{\"agree\":" << (r.agree() ? "true" : "false") << ",\"complete\":" << (r.complete ? "true" : "false");
  if (!r.complete) {
    std::string why = r.incomplete_why;
    std::replace(why.begin(), why.end(), '"', '\'');
    os << ",\"incomplete\":\"" << why << "\"";
  }
  os << ",\"topics\":[";
  for (std::size_t k = 0; k < r.topics.size(); ++k) {
    const auto& t = r.topics[k];
    std::string why = t.why;
    std::replace(why.begin(), why.end(), '"', '\'');
    os << (k ? "," : "") << "{\"node\":\"" << t.node << "\",\"topic\":\"" << t.topic << "\",\"recorded\":" << t.recorded
       << ",\"replayed\":" << t.replayed << ",\"compared\":" << t.compared << ",\"exact_fraction\":" << t.exact_fraction
       << ",\"max_error\":" << (std::isfinite(t.max_error) ? t.max_error : -1) << ",\"tolerance\":" << t.tolerance
       << ",\"bound\":" << t.bound << ",\"max_time_error\":" << t.max_time_error
       << ",\"time_tolerance\":" << t.time_tolerance << ",\"agree\":" << (t.agree ? "true" : "false")
       << ",\"first_disagreement_t\":" << t.first_disagreement_t << ",\"why\":\"" << why << "\"}";
  }
  os << "]}";
  return os.str();
}

}  // namespace bilateral::replay

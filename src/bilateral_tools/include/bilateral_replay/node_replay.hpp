// Node replay: a live run's recording (MCAP, recorder) fed, node by node, through the node
// objects the lockstep runner makes (app::TrialNodes), each output sample compared with what the
// live process published. Every input a node read live is in the recording with its arrival
// time; each node is given exactly those inputs at those times (and its ticks where the live
// process ticked), so the node objects must reproduce the live outputs sample by sample: the
// model's states within 1 mm (the same seed, the same commands, the same integration: exact
// unless a command reached the live model one tick apart from where the recorder saw it), the
// setpoints and the commands to 1 um in at least 98 % and 95 % of the samples and none further apart than
// 1 cm (0.1 of full scale for a command: an input that reached the live node in the other order
// than the recorder saw it), r_s levels, warnings, gestures and cues exactly, each within the
// stated time tolerance. A wrong model, parameter or operator anywhere shows as the first sample that
// differs. DDS-free; no wall clock.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "bilateral_app/lockstep.hpp"
#include "bilateral_app/scenario.hpp"
#include "bilateral_mcap/mcap.hpp"

namespace bilateral::replay {

/// One output topic of one node, live against replayed.
struct TopicVerdict {
  std::string node, topic;
  std::size_t recorded = 0;   // live samples of this node in the recording
  std::size_t replayed = 0;   // samples the replayed node published
  std::size_t compared = 0;   // pairs compared (aligned by the writer's sequence number)
  double exact_fraction = 1;  // of the compared pairs, those within tolerance
  double max_error = 0;       // largest value difference (m, m/s, or 0/inf for discrete fields)
  double tolerance = 0;       // a pair this close is exact
  double bound = 0;           // no pair may be further apart
  double max_time_error = 0;  // largest |t_live - t_replay| of a compared pair, s
  double time_tolerance = 0;
  bool agree = true;
  double first_disagreement_t = -1;  // seconds from the recording's start; -1: none
  std::string why;                   // the first disagreement, in words
};

struct ReplayReport {
  /// The recording holds every sample the exact replay needs (the model's commands and states
  /// from the first); else why not, and nothing is compared.
  bool complete = false;
  std::string incomplete_why;
  std::vector<TopicVerdict> topics;
  bool agree() const {
    if (!complete) return false;
    for (const auto& t : topics)
      if (!t.agree) return false;
    return true;
  }
};

struct ReplaySetup {
  const app::Scenario& sc;
  app::LockstepConfig cfg;  // as monte_carlo loads it (the same files, --param overrides)
  uint64_t seed = 1;        // the live run's --seed (uav_sim's disturbances: seed * 7919 + 17)
  int trials = 1;           // the live run's --trials (the operator's plan)
  /// When set: every live and replayed sample of this topic written to dump as a line
  /// ("live T JSON" / "replayed T JSON"), to see where they part.
  std::string dump_topic;
  std::ostream* dump = nullptr;
};

/// Replays every simulated component of the recording (uav_sim, path_generator,
/// setpoint_selector, position_controller, parameter_handler, feedback_generator, task_manager,
/// operator_sim) and compares their outputs.
ReplayReport replay_recording(const mcap::ReadResult& recording, const ReplaySetup& setup);

/// The report as one JSON line: {"agree":..,"complete":..,"topics":[{...}, ...]}.
std::string report_json(const ReplayReport& r);

}  // namespace bilateral::replay

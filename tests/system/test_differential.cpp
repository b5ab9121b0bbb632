// The Monte Carlo runner and the live system are one implementation: the same three-trial plan
// (door room, seed 3) flown live on DDS by run_scenario.sh, each component its own process, and
// in lockstep by monte_carlo --plan (the same node classes, parameter files and referee on an
// in-memory bus) must agree trial for trial on the outcome, on whether the UAV asked for help,
// on the passage, and on the help requests within one (timing differs: the live processes tick
// at their own phases and DDS hops vary).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "json_line.hpp"
#include "text_file.hpp"

using bilateral::test::ChildProcess;
using bilateral::test::json_number;
using bilateral::test::last_json_line;
using bilateral::test::read_file;
using bilateral::test::temp_path;

namespace {
const std::string kBin = INSTALL_BIN;
const std::string kConfig = CONFIG_DIR;

struct Row {
  std::string outcome;
  int help = 0;
  double time_s = 0;
  double target_y = 0, end_y = 0;
};
std::vector<Row> read_trials(const std::string& csv, bool leading_intensity) {
  std::vector<Row> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) f.push_back(cell);
    const std::size_t o = leading_intensity ? 1 : 0;  // monte_carlo's rows begin with the intensity
    if (f.size() < o + 19) continue;
    Row r;
    r.target_y = std::stod(f[o + 4]);
    r.end_y = std::stod(f[o + 8]);
    r.outcome = f[o + 9];
    r.time_s = std::stod(f[o + 11]);
    r.help = std::stoi(f[o + 12]);
    rows.push_back(r);
  }
  return rows;
}
// The passage: the trial ended on its target's side of the walls (y = 3).
bool passed(const Row& r) { return (r.end_y > 3.0) == (r.target_y > 3.0); }
}  // namespace

TEST(Differential, LiveOnDdsAndLockstepAgreeTrialForTrial) {
  const std::string out = temp_path("differential_live");
  ChildProcess live({"/bin/bash", LAUNCH_SCRIPTS "/run_scenario.sh", "--environment", "door", "--trials", "3", "--seed",
                     "3", "--disturbance", "1.0", "--no-record", "--out", out},
                    out + ".log");
  const int rc = live.wait(240);
  if (rc == -1) live.stop(10);
  ASSERT_EQ(rc, 0) << last_json_line(live.log()) << "\n" << live.log();
  const std::string csv = temp_path("differential_lockstep.csv");
  ChildProcess lockstep({kBin + "/monte_carlo", "--scenario", kConfig + "/scenarios/door.yaml", "--plan", "--trials",
                         "3", "--seed", "3", "--disturbance", "1.0", "--threads", "1", "--csv", csv},
                        temp_path("differential_lockstep.log"));
  ASSERT_EQ(lockstep.wait(120), 0) << lockstep.log();
  const auto a = read_trials(read_file(out + "/trials.csv"), false);
  const auto b = read_trials(read_file(csv), true);
  ASSERT_EQ(a.size(), 3u) << read_file(out + "/trials.csv");
  ASSERT_EQ(b.size(), 3u) << read_file(csv);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a[k].outcome, b[k].outcome) << "trial " << k + 1;
    EXPECT_EQ(a[k].help > 0, b[k].help > 0)
        << "trial " << k + 1 << ": help " << a[k].help << " live, " << b[k].help << " lockstep";
    EXPECT_LE(std::abs(a[k].help - b[k].help), 1) << "trial " << k + 1;
    EXPECT_EQ(passed(a[k]), passed(b[k])) << "trial " << k + 1;
    EXPECT_NEAR(a[k].time_s, b[k].time_s, 3.0) << "trial " << k + 1 << ": time to the target";
    EXPECT_DOUBLE_EQ(a[k].target_y, b[k].target_y) << "the same plan";
  }
  const std::string live_json = last_json_line(live.log()), lock_json = last_json_line(lockstep.log());
  EXPECT_EQ(json_number(live_json, "reached"), json_number(lock_json, "reached"));
  EXPECT_EQ(json_number(live_json, "collisions"), 0);
  EXPECT_EQ(json_number(lock_json, "collisions"), 0);
}

#include "bilateral_app/scenario.hpp"

#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>

#include "bilateral_core/astar.hpp"
#include "bilateral_io/map_io.hpp"

namespace bilateral::app {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::Reached:
      return "reached";
    case Outcome::Redefined:
      return "redefined";
    case Outcome::Blocked:
      return "blocked";
    case Outcome::Collided:
      return "collided";
    case Outcome::TimedOut:
      return "timed_out";
    case Outcome::Interrupted:
      return "interrupted";
    case Outcome::NotRun:
      return "not_run";
  }
  return "?";
}

Outcome expectable_outcome_from_string(const std::string& s) {
  if (s == "reached") return Outcome::Reached;
  if (s == "redefined") return Outcome::Redefined;
  if (s == "blocked") return Outcome::Blocked;
  throw std::invalid_argument("'" + s + "' is not one of reached, redefined, blocked");
}

Scenario load_scenario(const std::string& path) {
  const io::YamlDoc doc = io::YamlDoc::load(path);
  doc.reject_unknown("", {"name", "map", "start", "targets", "safety_distance", "uav_radius", "trial_timeout_s",
                          "trial_regions", "reach_tolerance", "expect", "room"});
  Scenario s;
  s.file = path;
  s.name = doc.get_string("name", "unnamed");
  s.room = doc.get_string("room", "");
  if (!doc.has("map")) doc.fail("map", "missing (required)");
  s.map = io::map_from_yaml(doc, "map");
  const YAML::Node start = doc.at("start");
  if (!start || !start.IsSequence() || start.size() != 3) doc.fail("start", "expected [x, y, z]");
  try {
    s.start = Eigen::Vector3d(start[0].as<double>(), start[1].as<double>(), start[2].as<double>());
  } catch (const YAML::Exception&) {
    doc.fail("start", "expected numbers [x, y, z]");
  }
  if (!s.start.allFinite()) doc.fail("start", "coordinates must be finite");
  if (!(s.start.z() >= 0 && s.start.z() <= 10))
    doc.fail("start", "z must be in [0, 10] m (the height the UAV starts at)");
  const YAML::Node targets = doc.at("targets");
  if (!targets || !targets.IsSequence() || targets.size() == 0)
    doc.fail("targets", "expected a non-empty list of [x, y]");
  for (std::size_t k = 0; k < targets.size(); ++k)
    s.targets.push_back(doc.vec2(targets[k], "targets[" + std::to_string(k) + "]"));
  doc.reject_unknown("safety_distance", {"r_i", "r_o", "levels", "hard_clearance", "hold_clearance", "min_clearance"});
  // Each key read with its declared default and checked against its declared range.
  auto declared = [&doc](const std::string& section, const core::ParamDecl& d) {
    const std::string key = section + d.key;
    const double v =
        d.integer ? doc.get_int(key, static_cast<int>(d.default_value)) : doc.get_double(key, d.default_value);
    const std::string why = d.violation(v);
    if (!why.empty()) doc.fail(key, why);
    return v;
  };
  namespace ed = core::experiment_decl;
  s.r_i = declared("safety_distance.", ed::r_i);
  s.r_o = declared("safety_distance.", ed::r_o);
  s.levels = static_cast<int>(declared("safety_distance.", ed::levels));
  if (!(s.r_o > s.r_i)) doc.fail("safety_distance.r_o", "must be greater than r_i");
  s.uav_radius = declared("", ed::uav_radius);
  if (!(s.uav_radius < s.r_i)) doc.fail("uav_radius", "must be below r_i");
  // r_i, the smallest r_s the operator may choose, must leave the UAV's body a gap to the walls
  // at least as large as its position error under the modelled disturbance (min_clearance):
  // r_i = 0.265 with a 0.26 m UAV (5 mm) is refused.
  s.min_clearance = declared("safety_distance.", ed::min_clearance);
  if (s.r_i + 1e-9 < s.uav_radius + s.min_clearance) {
    doc.fail("safety_distance.r_i", "must be at least uav_radius + min_clearance = " + std::to_string(s.uav_radius) +
                                        " + " + std::to_string(s.min_clearance) + " m, got " + std::to_string(s.r_i));
  }
  s.hard_clearance = doc.get_double("safety_distance.hard_clearance", s.r_i);
  if (!(s.hard_clearance >= s.uav_radius && s.hard_clearance <= s.r_i)) {
    doc.fail("safety_distance.hard_clearance",
             "must be in [uav_radius, r_i] = [" + std::to_string(s.uav_radius) + ", " + std::to_string(s.r_i) + "] m");
  }
  s.hold_clearance = doc.get_double("safety_distance.hold_clearance", s.r_o);
  {
    const std::string why = core::astar_decl::redefined_clearance.violation(s.hold_clearance);
    if (!why.empty()) doc.fail("safety_distance.hold_clearance", why);
  }
  if (!(s.hold_clearance >= s.hard_clearance))
    doc.fail("safety_distance.hold_clearance", "must be at least hard_clearance");
  s.reach_tolerance = declared("", scenario_decl::reach_tolerance);
  s.trial_timeout_s = declared("", scenario_decl::trial_timeout_s);
  if (doc.has("expect")) {
    try {
      s.expect = expectable_outcome_from_string(doc.get_string("expect", "reached"));
      s.expect_given = true;
    } catch (const std::invalid_argument& e) {
      doc.fail("expect", e.what());
    }
  }
  // Start and targets: inside the map and at least the hard clearance from every obstacle
  // (closer, the planner has no node there; touching, the UAV has crashed before it starts).
  auto check_point = [&](const core::Vec2& p, const std::string& key) {
    if (!s.map.bounds().contains(p)) doc.fail(key, "outside the map bounds");
    const double d = s.map.d_obs(p);
    if (d < s.hard_clearance) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "(%.2f, %.2f) is %.3f m from an obstacle, closer than the hard clearance %.2f m%s",
                    p.x(), p.y(), d, s.hard_clearance, d < s.uav_radius ? " (the UAV would touch it)" : "");
      doc.fail(key, buf);
    }
  };
  check_point(s.start.head<2>(), "start");
  for (std::size_t k = 0; k < s.targets.size(); ++k) check_point(s.targets[k], "targets[" + std::to_string(k) + "]");
  const YAML::Node regions = doc.at("trial_regions");
  if (regions) {
    if (!regions.IsSequence() || regions.size() != 2) doc.fail("trial_regions", "expected two regions {min, max}");
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string key = "trial_regions[" + std::to_string(k) + "]";
      TrialRegion r{doc.vec2(regions[k]["min"], key + ".min"), doc.vec2(regions[k]["max"], key + ".max")};
      if (!(r.max.x() >= r.min.x() && r.max.y() >= r.min.y())) doc.fail(key, "max must not be below min");
      s.regions.push_back(r);
    }
  }
  return s;
}

TrialPlan make_trial_plan(const Scenario& s, int trials, uint64_t seed) {
  TrialPlan plan;
  if (trials <= 1) {
    plan.start = s.start;
    plan.targets = {s.targets.front()};
    return plan;
  }
  if (s.regions.size() != 2) throw io::ConfigError(s.file, "trial_regions", "needed for --trials > 1");
  std::mt19937_64 rng(seed);
  auto draw = [&](const TrialRegion& r) {
    std::uniform_real_distribution<double> ux(r.min.x(), r.max.x()), uy(r.min.y(), r.max.y());
    const double clearance = s.trial_point_clearance();
    for (int attempt = 0; attempt < 10000; ++attempt) {
      const core::Vec2 p(ux(rng), uy(rng));
      if (s.map.d_obs(p) >= clearance) return p;
    }
    throw io::ConfigError(
        s.file, "trial_regions",
        "no point with clearance hard_clearance + reach_tolerance = " + std::to_string(clearance) + " m in a region");
  };
  const core::Vec2 start = draw(s.regions[0]);
  plan.start = Eigen::Vector3d(start.x(), start.y(), s.start.z());
  for (int k = 0; k < trials; ++k) plan.targets.push_back(draw(s.regions[(k + 1) % 2]));
  return plan;
}

std::vector<TrialPlan> fleet_trial_plans(const Scenario& s, int uavs, uint64_t seed, bool upward) {
  if (s.regions.size() != 2) throw io::ConfigError(s.file, "trial_regions", "needed for a fleet's trials");
  std::mt19937_64 rng(seed);
  const double clearance = s.trial_point_clearance(), spacing = fleet_spacing(s);
  auto draw = [&](const TrialRegion& r, const std::vector<core::Vec2>& taken) -> std::optional<core::Vec2> {
    std::uniform_real_distribution<double> ux(r.min.x(), r.max.x()), uy(r.min.y(), r.max.y());
    for (int attempt = 0; attempt < 10000; ++attempt) {
      const core::Vec2 p(ux(rng), uy(rng));
      if (s.map.d_obs(p) < clearance) continue;
      bool apart = true;
      for (const auto& q : taken) apart = apart && (p - q).norm() >= spacing;
      if (apart) return p;
    }
    return std::nullopt;
  };
  const TrialRegion& from = s.regions[upward ? 0 : 1];
  const TrialRegion& to = s.regions[upward ? 1 : 0];
  // Points are placed one after the other; the first ones may leave no room for the last (four
  // UAVs in the door room's regions: about one trial in 500). Then the whole set is drawn again,
  // from where the generator is: a set placed at the first round is the same as ever.
  for (int round = 0; round < 100; ++round) {
    std::vector<core::Vec2> starts, targets;
    std::vector<TrialPlan> plans(static_cast<std::size_t>(uavs));
    bool placed = true;
    for (auto& plan : plans) {
      const auto a = draw(from, starts);
      const auto b = a ? draw(to, targets) : std::nullopt;
      if (!a || !b) {
        placed = false;
        break;
      }
      starts.push_back(*a);
      targets.push_back(*b);
      plan.start = Eigen::Vector3d(a->x(), a->y(), s.start.z());
      plan.targets = {*b};
    }
    if (placed) return plans;
  }
  throw io::ConfigError(s.file, "trial_regions",
                        "cannot hold " + std::to_string(uavs) + " UAVs " + std::to_string(spacing) +
                            " m apart (2 uav_radius + hard_clearance) with clearance " + std::to_string(clearance) +
                            " m (100 placements tried)");
}

}  // namespace bilateral::app

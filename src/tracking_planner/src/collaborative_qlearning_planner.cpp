#include "tracking_planner/collaborative_qlearning_planner.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include "search_planner/payout.h"
#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/angles.h"
#include "vehicle_sims/param_source.h"

namespace tracking_planner {
namespace {

using vehicle_sims::kPi;
constexpr double kDeg = kPi / 180.0;

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("qlearning planner: " + what); }

void require(bool ok, const std::string& what) {
  if (!ok) bad(what);
}

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void validateEstimate(const TrackerState& e, const std::string& name) {
  require(finite(e.position), name + ".position is not finite");
  require(std::isfinite(e.speed_mps) && e.speed_mps >= 0.0, name + ".speed_mps must be finite and >= 0");
  require(std::isfinite(e.heading_rad), name + ".heading_rad is not finite");
}

double wrappedAbsDiff(double a, double b) { return std::abs(vehicle_sims::angleDiff(a, b)); }

int timeLimitLevels(const ReplanConfig& c, int num_levels) {
  return c.time_limit_levels > 0 ? c.time_limit_levels : std::max(1, num_levels - 2);
}

/** Predicted target position [m] at time @p tau_s after the plan (0 = the plan's estimate). */
Eigen::Vector2d targetAt(const TeamPlan& plan, double tau_s) {
  const auto& lv = plan.levels;
  if (lv.empty() || !(plan.ts_s > 0.0)) return plan.estimate.position;
  const double u = std::max(0.0, tau_s) / plan.ts_s;
  const std::size_t n = lv.size();
  if (u >= static_cast<double>(n)) return lv.back().position_m;
  const std::size_t k = static_cast<std::size_t>(std::floor(u));  // between level k and k + 1
  const Eigen::Vector2d a = k == 0 ? plan.estimate.position : lv[k - 1].position_m;
  const Eigen::Vector2d b = lv[k].position_m;
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * a + f * b;
}

// A request the planner can use: channel, filter, UUVs and time present and finite.
void checkRequest(const TeamPlanRequest& r) {
  if (r.channel == nullptr) bad("request.channel is null");
  if (r.filter == nullptr) bad("request.filter is null");
  if (r.uuv_positions.empty()) bad("request.uuv_positions is empty (no UUV to plan for)");
  if (!std::isfinite(r.t_s)) bad("request.t_s is not finite");
  for (std::size_t j = 0; j < r.uuv_positions.size(); ++j) {
    if (!finite(r.uuv_positions[j])) bad("request.uuv_positions[" + std::to_string(j) + "] is not finite");
  }
}

// Eq. 5.3: active SNR [dB] of a UUV at `uuv` for the target at `tgt` with heading `h` through
// `channel`; the aspect is the UUV's bearing seen from the target relative to its heading.
SnrFunction channelSnr(const AcousticChannel& channel) {
  return [&channel](const Eigen::Vector2d& uuv, const Eigen::Vector2d& tgt, double h) {
    return channel.acoustics().activeSnrDb((uuv - tgt).norm(), aspectAngleRad(tgt.x(), tgt.y(), h, uuv.x(), uuv.y()));
  };
}

// Eq. 4.24 (n = 1) / Eq. 4.30: single-pass information payout [bits].
PayoutFunction informationPayout(double detection_dof) {
  return [opt = std::make_shared<search_planner::OperatingPointOptimizer>(detection_dof)](
             double snr_linear, double prior) { return opt->optimise(snr_linear, prior, 1).info_bits; };
}

}  // namespace

void ReplanConfig::validate() const {
  require(std::isfinite(speed_change_fraction) && speed_change_fraction > 0.0,
          "replan.speed_change_fraction must be > 0");
  require(std::isfinite(heading_change_fraction) && heading_change_fraction > 0.0,
          "replan.heading_change_fraction must be > 0");
  require(std::isfinite(heading_full_scale_rad) && heading_full_scale_rad > 0.0,
          "replan.heading_full_scale_rad must be > 0");
  require(time_limit_levels >= 0, "replan.time_limit_levels must be >= 0");
  require(std::isfinite(min_reference_speed_mps) && min_reference_speed_mps > 0.0,
          "replan.min_reference_speed_mps must be > 0");
  require(std::isfinite(tolerance) && tolerance >= 0.0 && tolerance < 1e-3, "replan.tolerance must be in [0, 1e-3)");
}

std::string ReplanDecision::describe() const {
  std::string s;
  auto add = [&s](bool on, const char* name) {
    if (on) {
      s += s.empty() ? "" : ",";
      s += name;
    }
  };
  add(no_plan, "no_plan");
  add(speed, "speed");
  add(heading, "heading");
  add(time, "time");
  return s.empty() ? "none" : s;
}

void CollaborativeQLearningConfig::validate() const {
  lookahead.validate();
  goals.validate();
  qlearning.validate();
  replan.validate();
  if (!(std::isfinite(detection_dof) && detection_dof >= 1.0)) bad("detection_dof must be >= 1");
}

ReplanDecision evaluateReplan(const ReplanConfig& config, const TrackerState& reference, double reference_time_s,
                              const TrackerState& current, double time_s, double ts_s, int num_levels) {
  config.validate();
  validateEstimate(reference, "reference");
  validateEstimate(current, "estimate");
  require(std::isfinite(reference_time_s) && std::isfinite(time_s), "non-finite time");
  require(std::isfinite(ts_s) && ts_s > 0.0, "ts_s must be > 0");
  require(num_levels >= 1, "num_levels must be >= 1");

  ReplanDecision d;
  // 1. speed estimate change relative to the speed at the last plan ("% difference").
  const double v_ref = std::max(reference.speed_mps, config.min_reference_speed_mps);
  d.speed_change_fraction = std::abs(current.speed_mps - reference.speed_mps) / v_ref;
  d.speed = d.speed_change_fraction >= config.speed_change_fraction - config.tolerance;
  // 2. heading estimate change as a fraction of a half turn (see ReplanConfig).
  d.heading_change_fraction =
      wrappedAbsDiff(current.heading_rad, reference.heading_rad) / config.heading_full_scale_rad;
  const bool heading_defined = std::max(current.speed_mps, reference.speed_mps) >= config.min_reference_speed_mps;
  d.heading = heading_defined && d.heading_change_fraction >= config.heading_change_fraction - config.tolerance;
  // 3. time limit L_(N-2) x ts (Table 5.1).
  d.time_since_plan_s = time_s - reference_time_s;
  d.time_limit_s = timeLimitLevels(config, num_levels) * ts_s;
  d.time = d.time_since_plan_s >= d.time_limit_s - config.tolerance * std::max(1.0, d.time_limit_s);
  return d;
}

std::vector<Eigen::Vector2d> shortcutPath(const Eigen::Vector2d& start_m,
                                          const std::vector<Eigen::Vector2d>& waypoints_m, const TeamPlan& plan,
                                          double speed_mps, double sample_m) {
  if (!(std::isfinite(speed_mps) && speed_mps > 0.0)) bad("shortcutPath: speed_mps must be > 0");
  if (!(std::isfinite(sample_m) && sample_m > 0.0)) bad("shortcutPath: sample_m must be > 0");
  if (waypoints_m.size() < 2) return waypoints_m;
  const double r = plan.payout_maps.empty() ? 0.0 : plan.payout_maps.back().standoff_radius_m;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(waypoints_m.size() + 1);
  pts.push_back(start_m);
  pts.insert(pts.end(), waypoints_m.begin(), waypoints_m.end());
  auto clear = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t_a) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / sample_m)));
    for (int i = 0; i <= n; ++i) {
      const double s = len * i / n;
      const Eigen::Vector2d p = len > 0.0 ? Eigen::Vector2d(a + (b - a) * (s / len)) : a;
      if ((p - targetAt(plan, t_a + s / speed_mps)).norm() < r) return false;
    }
    return true;
  };
  std::vector<Eigen::Vector2d> out;
  std::size_t i = 0;
  double t = 0.0;  // arrival time at pts[i] along the shortened path [s]
  while (i + 1 < pts.size()) {
    std::size_t next = i + 1;
    for (std::size_t k = pts.size() - 1; k > i + 1; --k) {
      if (clear(pts[i], pts[k], t)) {
        next = k;
        break;
      }
    }
    t += (pts[next] - pts[i]).norm() / speed_mps;
    out.push_back(pts[next]);
    i = next;
  }
  return out;
}

namespace {

// A key of the `planner:` section and the field it sets; `unit` converts the section's value
// to the field's (percent -> fraction, deg -> rad).
struct PlannerKey {
  enum class Unit { kSame, kPercent, kDegrees };
  const char* key;
  double* real = nullptr;
  int* integer = nullptr;
  bool* boolean = nullptr;
  Unit unit = Unit::kSame;
};

// One flat table of key -> field (Table 5.1, then the project's choices): long, not complex.
std::vector<PlannerKey> plannerKeys(CollaborativeQLearningConfig& c) {
  using U = PlannerKey::Unit;
  auto& la = c.lookahead;
  auto& q = c.qlearning;
  auto& g = c.goals;
  auto& r = c.replan;
  return {
      // Table 5.1
      {"max_lookahead", nullptr, &la.num_levels},
      {"payout_map_m", &la.map_size_m},
      {"cell_m", &la.cell_size_m},
      {"gamma", &q.gamma},
      {"reward_gain", &q.reward_gain},
      {"epsilon", &q.epsilon},
      {"alpha", &q.alpha},
      {"velocity_change_pct", &r.speed_change_fraction, nullptr, nullptr, U::kPercent},
      {"heading_change_pct", &r.heading_change_fraction, nullptr, nullptr, U::kPercent},
      // project choices
      {"time_limit_levels", nullptr, &r.time_limit_levels},
      {"heading_full_scale_deg", &r.heading_full_scale_rad, nullptr, nullptr, U::kDegrees},
      {"standoff_m", &la.standoff_radius_m},
      {"prior", &la.prior},
      {"particles_per_level", nullptr, &la.particles_per_level},
      {"min_goal_spacing_m", &g.min_goal_spacing_m},
      {"min_bearing_separation_deg", &g.min_bearing_separation_rad, nullptr, nullptr, U::kDegrees},
      {"progress_reward_bits", &q.progress_reward_bits},
      {"forbid_standoff", nullptr, nullptr, &q.forbid_standoff},
      {"max_episodes", nullptr, &q.max_episodes},
      {"use_filter_levels", nullptr, nullptr, &c.use_filter_levels},
      {"require_initialized_target", nullptr, nullptr, &c.require_initialized_target},
      {"remove_collinear_waypoints", nullptr, nullptr, &c.remove_collinear_waypoints},
      {"shortcut_paths", nullptr, nullptr, &c.shortcut_paths},
  };
}

double fromSection(double v, PlannerKey::Unit u) {
  if (u == PlannerKey::Unit::kPercent) return v / 100.0;
  if (u == PlannerKey::Unit::kDegrees) return v * kDeg;
  return v;
}

double toSection(double v, PlannerKey::Unit u) {
  if (u == PlannerKey::Unit::kPercent) return v * 100.0;
  if (u == PlannerKey::Unit::kDegrees) return v / kDeg;
  return v;
}

}  // namespace

void applyPlannerSection(const YAML::Node& section, CollaborativeQLearningConfig& config, const std::string& where) {
  if (!section || section.IsNull()) return;
  if (!section.IsMap()) vehicle_sims::configError(where, "expected a map, got " + vehicle_sims::describeYaml(section));
  std::vector<PlannerKey> keys = plannerKeys(config);
  for (const auto& kv : section) {
    const std::string k = kv.first.as<std::string>();
    const auto it = std::find_if(keys.begin(), keys.end(), [&k](const PlannerKey& p) { return k == p.key; });
    if (it == keys.end()) vehicle_sims::configError(where, "unknown key '" + k + "'");
    const std::string at = vehicle_sims::keyPath(where, k);
    if (it->real != nullptr) *it->real = fromSection(vehicle_sims::valueAs<double>(kv.second, at), it->unit);
    if (it->integer != nullptr) *it->integer = vehicle_sims::valueAs<int>(kv.second, at);
    if (it->boolean != nullptr) *it->boolean = vehicle_sims::valueAs<bool>(kv.second, at);
    if (k == "prior") config.prior_from_mission = false;
  }
}

CollaborativeQLearningConfig collaborativeQLearningConfigFromYaml(const std::string& planner_yaml) {
  CollaborativeQLearningConfig c;
  YAML::Node root;
  try {
    root = YAML::Load(planner_yaml);
  } catch (const YAML::Exception& e) {
    bad(std::string("planner section is not valid YAML (") + e.what() + ")");
  }
  applyPlannerSection(root, c, "planner");
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    bad(std::string("invalid planner section: ") + e.what());
  }
  return c;
}

std::vector<PlannerSectionValue> plannerSectionValues(const CollaborativeQLearningConfig& config) {
  CollaborativeQLearningConfig c = config;  // plannerKeys points into a config it may write
  std::vector<PlannerSectionValue> out;
  for (const PlannerKey& k : plannerKeys(c)) {
    if (std::string(k.key) == "prior" && c.prior_from_mission) continue;
    PlannerSectionValue v;
    v.key = k.key;
    if (k.real != nullptr) {
      v.kind = PlannerSectionValue::Kind::kReal;
      v.value = toSection(*k.real, k.unit);
    } else if (k.integer != nullptr) {
      v.kind = PlannerSectionValue::Kind::kInteger;
      v.value = *k.integer;
    } else {
      v.kind = PlannerSectionValue::Kind::kBoolean;
      v.value = *k.boolean ? 1.0 : 0.0;
    }
    out.push_back(v);
  }
  return out;
}

CollaborativeQLearningConfig plannerConfigForMission(const TrackingMissionConfig& mission) {
  CollaborativeQLearningConfig c = mission.planner_config;
  // ts = cell / UUV speed uses the mission's UUV speed (Sec. 5.1.3); 0 = stationary UUVs,
  // for which the Table 5.1 2 kn default is kept (the planner is then never asked to move).
  if (mission.uuv_speed_mps > 0.0) c.lookahead.uuv_speed_mps = mission.uuv_speed_mps;
  // The payout is the same information measure as the detector's operating point.
  if (c.prior_from_mission) c.lookahead.prior = mission.detection_prior;
  c.detection_dof = mission.detection_dof;
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    bad(std::string("invalid mission-derived config: ") + e.what());
  }
  return c;
}

CollaborativeQLearningPlanner::CollaborativeQLearningPlanner(const CollaborativeQLearningConfig& config)
    : CollaborativeQLearningPlanner(config, informationPayout((config.validate(), config.detection_dof))) {}

CollaborativeQLearningPlanner::CollaborativeQLearningPlanner(const CollaborativeQLearningConfig& config,
                                                             PayoutFunction payout)
    : config_((config.validate(), config)),
      mapper_(config_.lookahead, std::move(payout)),
      qlearner_(config_.qlearning),
      rng_(0) {}

double CollaborativeQLearningPlanner::replanTimeLimit() const {
  return timeLimitLevels(config_.replan, config_.lookahead.num_levels) * cellCrossingTime();
}

std::vector<LookaheadLevel> CollaborativeQLearningPlanner::predictLevels(const TrackerState& estimate,
                                                                         double time_s) const {
  validateEstimate(estimate, "estimate");
  return predictConstantVelocity(estimate.position, estimate.speed_mps, estimate.heading_rad, time_s,
                                 cellCrossingTime(), config_.lookahead.num_levels);
}

ReplanDecision CollaborativeQLearningPlanner::needsReplan(double time_s, const TrackerState& estimate) const {
  if (!last_) {
    ReplanDecision d;
    d.no_plan = true;
    d.time_limit_s = replanTimeLimit();
    return d;
  }
  return evaluateReplan(config_.replan, last_->estimate, last_->time_s, estimate, time_s, last_->ts_s,
                        config_.lookahead.num_levels);
}

void CollaborativeQLearningPlanner::reset(std::uint64_t seed) {
  last_.reset();
  rng_.seed(seed);
  team_size_ = 0;
  plan_count_ = 0;
  last_decision_ = "none";
}

const TeamPlan& CollaborativeQLearningPlanner::makePlan(const TeamPlanRequest& request,
                                                        const std::vector<LookaheadLevel>& levels,
                                                        const SnrFunction& snr, std::mt19937_64& rng) {
  require(std::isfinite(request.t_s), "request.t_s is not finite");
  require(!request.uuv_positions.empty(), "request.uuv_positions is empty");
  for (std::size_t j = 0; j < request.uuv_positions.size(); ++j) {
    require(finite(request.uuv_positions[j]), "request.uuv_positions[" + std::to_string(j) + "] is not finite");
  }
  validateEstimate(request.target, "request.target");

  TeamPlan p;
  p.time_s = request.t_s;
  p.ts_s = cellCrossingTime();
  p.estimate = request.target;
  p.levels = levels.empty() ? predictLevels(request.target, request.t_s) : levels;
  p.payout_maps = mapper_.computeMaps(p.levels, snr);                                 // Sec. 5.1.3, Fig. 5.3
  p.goals = selectGoals(p.payout_maps.back(), request.uuv_positions, config_.goals);  // Fig. 5.4
  std::vector<CellIndex> goal_cells;
  goal_cells.reserve(p.goals.goals.size());
  for (const Goal& g : p.goals.goals) goal_cells.push_back(g.cell);
  p.paths = qlearner_.plan(p.payout_maps, request.uuv_positions, goal_cells, rng);  // Algorithm 3

  p.waypoints.reserve(p.paths.size());
  const double speed = config_.lookahead.uuv_speed_mps;
  for (std::size_t j = 0; j < p.paths.size(); ++j) {
    std::vector<Eigen::Vector2d> w = p.paths[j].waypoints_m;
    if (config_.shortcut_paths) w = shortcutPath(request.uuv_positions[j], w, p, speed);
    if (config_.remove_collinear_waypoints) w = removeCollinearWaypoints(w);
    p.waypoints.push_back(std::move(w));
  }
  last_ = std::move(p);
  return *last_;
}

// Levels L_1..L_N from the particle filter (empty: makePlan predicts them from the estimate).
std::vector<LookaheadLevel> CollaborativeQLearningPlanner::levelsFor(const TeamPlanRequest& request) const {
  if (!config_.use_filter_levels) return {};
  const ParticleFilter* f = request.filter;
  ParticlePredictor particles;
  if (config_.lookahead.particles_per_level > 0) particles = [f](double h) { return f->predictParticles(h); };
  return tracking_planner::predictLevels([f](double h) { return f->predictMean(h); }, particles,
                                         request.target.speed_mps, request.target.heading_rad, request.t_s,
                                         cellCrossingTime(), config_.lookahead.num_levels);
}

std::optional<TeamPlan> CollaborativeQLearningPlanner::plan(const TeamPlanRequest& request) {
  checkRequest(request);
  if (config_.require_initialized_target && !request.target.initialized) {
    last_decision_ = "target_not_initialized";
    return std::nullopt;
  }
  const TrackerState& est = request.target;
  if (!finite(est.position) || !std::isfinite(est.speed_mps) || !std::isfinite(est.heading_rad))
    bad("request.target holds a non-finite estimate");

  const ReplanDecision d = needsReplan(request.t_s, est);
  const bool team_changed = hasPlan() && request.uuv_positions.size() != team_size_;
  if (!d.any() && !team_changed) {
    last_decision_ = d.describe();
    return std::nullopt;
  }

  const TeamPlan& p =
      makePlan(request, levelsFor(request), channelSnr(*request.channel), request.rng != nullptr ? *request.rng : rng_);
  team_size_ = request.uuv_positions.size();
  ++plan_count_;
  std::string why = d.describe();
  if (team_changed) why = (d.any() ? why + "," : std::string()) + "team_size";
  last_decision_ = why;
  return p;
}

}  // namespace tracking_planner

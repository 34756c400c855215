#include "tracking_planner/multi_qlearning_policy.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "search_planner/payout.h"
#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace {

using vehicle_sims::kPi;
constexpr double kDeg = kPi / 180.0;

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("qlearning policy: " + what); }

template <typename T>
T read(const YAML::Node& n, const std::string& key) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception& e) {
    bad("planner." + key + ": bad value (" + e.what() + ")");
  }
}

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/** Predicted target position [m] at time @p tau_s after the plan (0 = the plan's estimate). */
Eigen::Vector2d targetAt(const TrackingPlan& plan, double tau_s) {
  const auto& lv = plan.levels;
  if (lv.empty() || !(plan.ts_s > 0.0)) return plan.estimate.position_m;
  const double u = std::max(0.0, tau_s) / plan.ts_s;
  const std::size_t n = lv.size();
  if (u >= static_cast<double>(n)) return lv.back().position_m;
  const std::size_t k = static_cast<std::size_t>(std::floor(u));  // between level k and k + 1
  const Eigen::Vector2d a = k == 0 ? plan.estimate.position_m : lv[k - 1].position_m;
  const Eigen::Vector2d b = lv[k].position_m;
  const double f = u - static_cast<double>(k);
  return (1.0 - f) * a + f * b;
}

// A planning context the policy can use: channel, filter, UUVs and time present and finite.
void checkContext(const PlanningContext& ctx) {
  if (ctx.channel == nullptr) bad("ctx.channel is null");
  if (ctx.filter == nullptr) bad("ctx.filter is null");
  if (ctx.uuv_positions.empty()) bad("ctx.uuv_positions is empty (no UUV to plan for)");
  if (!std::isfinite(ctx.t_s)) bad("ctx.t_s is not finite");
  for (std::size_t j = 0; j < ctx.uuv_positions.size(); ++j) {
    if (!finite(ctx.uuv_positions[j])) bad("ctx.uuv_positions[" + std::to_string(j) + "] is not finite");
  }
}

}  // namespace

std::vector<Eigen::Vector2d> shortcutPath(const Eigen::Vector2d& start_m,
                                          const std::vector<Eigen::Vector2d>& waypoints_m, const TrackingPlan& plan,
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

void MultiQLearningPolicyConfig::validate() const {
  planner.validate();
  if (!(std::isfinite(detection_dof) && detection_dof >= 1.0)) bad("detection_dof must be >= 1");
}

// One flat table of key -> field reads (Table 5.1, then the project's choices): long, not complex.
MultiQLearningPolicyConfig multiQLearningPolicyConfigFromYaml(const std::string& planner_yaml) {
  MultiQLearningPolicyConfig c;
  if (planner_yaml.empty()) return c;
  YAML::Node root;
  try {
    root = YAML::Load(planner_yaml);
  } catch (const YAML::Exception& e) {
    bad(std::string("planner section is not valid YAML (") + e.what() + ")");
  }
  if (root.IsNull()) return c;
  if (!root.IsMap()) bad("planner section must be a map");
  auto& la = c.planner.lookahead;
  auto& q = c.planner.qlearning;
  auto& g = c.planner.goals;
  auto& r = c.planner.replan;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    // Table 5.1
    if (k == "max_lookahead")
      la.num_levels = read<int>(v, k);
    else if (k == "payout_map_m")
      la.map_size_m = read<double>(v, k);
    else if (k == "cell_m")
      la.cell_size_m = read<double>(v, k);
    else if (k == "gamma")
      q.gamma = read<double>(v, k);
    else if (k == "reward_gain")
      q.reward_gain = read<double>(v, k);
    else if (k == "epsilon")
      q.epsilon = read<double>(v, k);
    else if (k == "alpha")
      q.alpha = read<double>(v, k);
    else if (k == "velocity_change_pct")
      r.speed_change_fraction = read<double>(v, k) / 100.0;
    else if (k == "heading_change_pct")
      r.heading_change_fraction = read<double>(v, k) / 100.0;
    // project choices
    else if (k == "time_limit_levels")
      r.time_limit_levels = read<int>(v, k);
    else if (k == "heading_full_scale_deg")
      r.heading_full_scale_rad = read<double>(v, k) * kDeg;
    else if (k == "standoff_m")
      la.standoff_radius_m = read<double>(v, k);
    else if (k == "prior")
      la.prior = read<double>(v, k);
    else if (k == "particles_per_level")
      la.particles_per_level = read<int>(v, k);
    else if (k == "min_goal_spacing_m")
      g.min_goal_spacing_m = read<double>(v, k);
    else if (k == "min_bearing_separation_deg")
      g.min_bearing_separation_rad = read<double>(v, k) * kDeg;
    else if (k == "progress_reward_bits")
      q.progress_reward_bits = read<double>(v, k);
    else if (k == "forbid_standoff")
      q.forbid_standoff = read<bool>(v, k);
    else if (k == "max_episodes")
      q.max_episodes = read<int>(v, k);
    else if (k == "use_filter_levels")
      c.use_filter_levels = read<bool>(v, k);
    else if (k == "require_initialized_target")
      c.require_initialized_target = read<bool>(v, k);
    else if (k == "remove_collinear_waypoints")
      c.remove_collinear_waypoints = read<bool>(v, k);
    else if (k == "shortcut_paths")
      c.shortcut_paths = read<bool>(v, k);
    else
      bad("unknown key 'planner." + k + "'");
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    bad(std::string("invalid planner section: ") + e.what());
  }
  return c;
}

MultiQLearningPolicyConfig multiQLearningPolicyConfigFromMission(const TrackingMissionConfig& mission) {
  MultiQLearningPolicyConfig c = multiQLearningPolicyConfigFromYaml(mission.planner_yaml);
  // ts = cell / UUV speed uses the mission's UUV speed (Sec. 5.1.3); 0 = stationary UUVs,
  // for which the Table 5.1 2 kn default is kept (the policy is then never asked to move).
  if (mission.uuv_speed_mps > 0.0) c.planner.lookahead.uuv_speed_mps = mission.uuv_speed_mps;
  // The payout is the same information measure as the detector's operating point.
  c.planner.lookahead.prior = mission.detection_prior;
  c.detection_dof = mission.detection_dof;
  // A `prior` key in the planner section still wins over the mission's detection prior.
  if (!mission.planner_yaml.empty()) {
    const YAML::Node root = YAML::Load(mission.planner_yaml);
    if (root.IsMap() && root["prior"]) c.planner.lookahead.prior = root["prior"].as<double>();
  }
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    bad(std::string("invalid mission-derived config: ") + e.what());
  }
  return c;
}

MultiQLearningPolicy::MultiQLearningPolicy(const MultiQLearningPolicyConfig& config)
    : config_((config.validate(), config)),
      planner_(
          config_.planner,
          // Eq. 5.3: active SNR of a UUV at `uuv` for the target at `tgt` with heading `h`;
          // the aspect is the UUV's bearing seen from the target relative to its heading.
          [this](const Eigen::Vector2d& uuv, const Eigen::Vector2d& tgt, double h) {
            if (channel_ == nullptr) bad("SNR requested without an acoustic channel");
            return channel_->acoustics().activeSnrDb((uuv - tgt).norm(),
                                                     aspectAngleRad(tgt.x(), tgt.y(), h, uuv.x(), uuv.y()));
          },
          // Eq. 4.24 (n = 1) / Eq. 4.30: single-pass information payout [bits].
          [opt = std::make_shared<search_planner::OperatingPointOptimizer>(config_.detection_dof)](
              double snr_linear, double prior) { return opt->optimise(snr_linear, prior, 1).info_bits; }),
      rng_(0) {}

void MultiQLearningPolicy::reset(std::uint64_t seed) {
  planner_.reset();
  rng_.seed(seed);
  team_size_ = 0;
  plan_count_ = 0;
  last_decision_ = "none";
}

std::optional<TeamPlan> MultiQLearningPolicy::plan(const PlanningContext& ctx) {
  checkContext(ctx);
  if (config_.require_initialized_target && !ctx.target.initialized) {
    last_decision_ = "target_not_initialized";
    return std::nullopt;
  }

  TargetEstimate est;
  est.position_m = ctx.target.position;
  est.speed_mps = ctx.target.speed_mps;
  est.heading_rad = ctx.target.heading_rad;
  if (!finite(est.position_m) || !std::isfinite(est.speed_mps) || !std::isfinite(est.heading_rad))
    bad("ctx.target holds a non-finite estimate");

  const ReplanDecision d = planner_.needsReplan(ctx.t_s, est);
  const bool team_changed = planner_.hasPlan() && ctx.uuv_positions.size() != team_size_;
  if (!d.any() && !team_changed) {
    last_decision_ = d.describe();
    return std::nullopt;
  }

  TeamPlanRequest req;
  req.time_s = ctx.t_s;
  req.uuv_positions_m = ctx.uuv_positions;
  req.estimate = est;
  if (config_.use_filter_levels) {
    const ParticleFilter* f = ctx.filter;
    ParticlePredictor particles;
    if (config_.planner.lookahead.particles_per_level > 0) particles = [f](double h) { return f->predictParticles(h); };
    req.levels = predictLevels([f](double h) { return f->predictMean(h); }, particles, est.speed_mps, est.heading_rad,
                               ctx.t_s, planner_.cellCrossingTime(), config_.planner.lookahead.num_levels);
  }

  // The SNR callback reads the channel of this call only (cleared again even on a throw).
  struct ChannelScope {
    const AcousticChannel*& slot;
    ~ChannelScope() { slot = nullptr; }
  } scope{channel_};
  channel_ = ctx.channel;
  const TrackingPlan& p = planner_.plan(req, ctx.rng != nullptr ? *ctx.rng : rng_);

  TeamPlan out;
  out.waypoints.reserve(p.paths.size());
  const double speed = config_.planner.lookahead.uuv_speed_mps;
  for (std::size_t j = 0; j < p.paths.size(); ++j) {
    std::vector<Eigen::Vector2d> w = p.paths[j].waypoints_m;
    if (config_.shortcut_paths) w = shortcutPath(ctx.uuv_positions[j], w, p, speed);
    if (config_.remove_collinear_waypoints) w = removeCollinearWaypoints(w);
    out.waypoints.push_back(std::move(w));
  }
  team_size_ = ctx.uuv_positions.size();
  ++plan_count_;
  std::string why = d.describe();
  if (team_changed) why = (d.any() ? why + "," : std::string()) + "team_size";
  last_decision_ = why;
  return out;
}

std::shared_ptr<UuvMotionPolicy> makeMultiQLearningPolicy(const TrackingMissionConfig& config) {
  return std::make_shared<MultiQLearningPolicy>(multiQLearningPolicyConfigFromMission(config));
}

}  // namespace tracking_planner

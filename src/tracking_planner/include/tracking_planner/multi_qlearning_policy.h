#pragma once
/**
 * @file multi_qlearning_policy.h
 * @brief Adapter that plugs the collaborative tracking planner (TrackingPlanner: look-ahead
 *        payout maps, goal selection, Algorithm 3 Q-learning, replanning criteria; thesis
 *        Sec. 5.1.3, Fig. 5.6, Table 5.1) into the TrackingMission engine as the
 *        "qlearning" UuvMotionPolicy. ROS-free; the mrobot ROS node uses the same class and
 *        publishes lastPlan()'s payout maps and goals.
 *
 * Per call of plan(ctx):
 *  1. TargetEstimate from ctx.target (weighted-mean position, running-average speed/heading,
 *     Eqs. 5.1-5.2);
 *  2. look-ahead levels L_1..L_N from ctx.filter (ParticleFilter::predictMean, and
 *     predictParticles when particles_per_level > 0), ts = cell / UUV speed apart;
 *  3. TrackingPlanner::needsReplan (speed 20 %, heading 20 %, time L_(N-2) ts, Table 5.1),
 *     plus a forced replan when the team size changes (a UUV lost or regained);
 *  4. on a trigger: TrackingPlanner::plan for the UUVs present in ctx.uuv_positions (goal
 *     selection for that many UUVs), SNR from ctx.channel (Eq. 5.3: activeSnrDb with the
 *     aspect angle of the UUV seen from the predicted target), payout from search_planner's
 *     OperatingPointOptimizer (Eq. 4.24 with n = 1, optimised over P_F per Eq. 4.30,
 *     tabulated once in the constructor).
 */

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "tracking_planner/policy.h"
#include "tracking_planner/tracking_planner.h"

namespace tracking_planner {

struct TrackingMissionConfig;

/** Policy parameters: the planner's (Table 5.1 defaults) plus the adapter's own. */
struct MultiQLearningPolicyConfig {
  /** Look-ahead / goal / Q-learning / replanning parameters (defaults = Table 5.1). */
  TrackingPlannerConfig planner;
  /**
   * Levels from the particle filter's prediction (Sec. 5.1.3: "the particle filter predicts
   * the target state at levels L_1..L_N"); false = constant-velocity prediction from the
   * estimate (Eqs. 5.1-5.2). Both give the same means when the filter is the estimate's
   * source; the filter path also supplies particles when particles_per_level > 0.
   */
  bool use_filter_levels = true;
  /** Do not plan before the tracker has an initialised estimate (prior or fix). */
  bool require_initialized_target = true;
  /** chi-squared degrees of freedom nu of the ROC used by the payout (Eq. 4.4; TrackingMissionConfig::detection_dof).
   */
  double detection_dof = 4.0;
  /**
   * Drop the interior waypoints of straight runs (removeCollinearWaypoints) before handing
   * the lists to the engine. Off by default: the engine follows cell-centre waypoints.
   */
  bool remove_collinear_waypoints = false;
  /**
   * Project choice: straighten each learnt cell path by line-of-sight shortcuts
   * (shortcutPath()): a run of waypoints is replaced by one straight leg when every point
   * of the leg stays outside the stand-off of the target predicted for the time the UUV is
   * there. The goal and the route's side of the target are kept; the 8-connected zig-zag
   * (up to ~1.5x the straight distance, which at equal UUV and target speed makes the UUVs
   * fall behind for good) is removed. See docs/fidelity/tracking_planner.md ("qlearning" policy section) for the
   * measured effect. false = the cell-centre waypoints of Algorithm 3 unchanged.
   */
  bool shortcut_paths = true;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/**
 * Policy config from a mission: Table 5.1 defaults, overridden by the keys of the raw
 * `planner:` YAML section (TrackingMissionConfig::planner_yaml) and by the mission's UUV speed,
 * detection prior and detection_dof. Recognised `planner:` keys (all optional):
 *   max_lookahead (L_N), payout_map_m, cell_m, gamma, reward_gain, epsilon, alpha,
 *   velocity_change_pct, heading_change_pct (Table 5.1);
 *   time_limit_levels, heading_full_scale_deg, standoff_m, prior, particles_per_level,
 *   min_goal_spacing_m, min_bearing_separation_deg, progress_reward_bits, forbid_standoff,
 *   max_episodes, use_filter_levels, require_initialized_target, remove_collinear_waypoints,
 *   shortcut_paths
 *   (project choices, see docs/fidelity/tracking_planner.md ("qlearning" policy section)).
 * @throws std::invalid_argument naming the key for an unknown key, a malformed value, or a
 *         value failing validation.
 */
MultiQLearningPolicyConfig multiQLearningPolicyConfigFromMission(const TrackingMissionConfig& mission);

/** Same from a raw `planner:` YAML map text (empty text = all defaults). */
MultiQLearningPolicyConfig multiQLearningPolicyConfigFromYaml(const std::string& planner_yaml);

/** The collaborative Q-learning team policy ("qlearning"). Not thread-safe. */
class MultiQLearningPolicy : public UuvMotionPolicy {
 public:
  /**
   * Builds the planner and tabulates payout(SNR) once (~75 ms).
   * @throws std::invalid_argument on an invalid config.
   */
  explicit MultiQLearningPolicy(const MultiQLearningPolicyConfig& config);
  /** Not copyable/movable: the planner's SNR callback refers to this object. */
  MultiQLearningPolicy(const MultiQLearningPolicy&) = delete;
  MultiQLearningPolicy& operator=(const MultiQLearningPolicy&) = delete;

  std::string name() const override { return "qlearning"; }

  /** Forget the plan and reseed the policy's own generator (used when ctx.rng is null). */
  void reset(std::uint64_t seed) override;

  /**
   * One planning period: a new TeamPlan (one waypoint list [m, map] per entry of
   * ctx.uuv_positions, ending at that UUV's goal) when a replanning criterion fires or there
   * is no plan (or the team size changed), else std::nullopt. Q-learning draws from ctx.rng
   * if set, else from the generator seeded by reset().
   * @throws std::invalid_argument if ctx.channel or ctx.filter is null, ctx.uuv_positions is
   *         empty or holds a non-finite position (the previous plan is kept).
   */
  std::optional<TeamPlan> plan(const PlanningContext& ctx) override;

  /** Last plan (payout maps, goals, paths) or nullptr before the first plan. */
  const TrackingPlan* lastPlan() const override { return planner_.hasPlan() ? &planner_.lastPlan() : nullptr; }
  /**
   * Why the last plan() call did (or did not) replan: a ReplanDecision::describe() string
   * ("no_plan", "speed,time", "none", ...), "team_size" when the number of UUVs changed, or
   * "target_not_initialized".
   */
  std::string lastDecision() const override { return last_decision_; }
  /** Number of plans made since construction / the last reset(). */
  int planCount() const { return plan_count_; }
  const MultiQLearningPolicyConfig& config() const { return config_; }
  const TrackingPlanner& planner() const { return planner_; }

 private:
  MultiQLearningPolicyConfig config_;
  const AcousticChannel* channel_ = nullptr;  // set from ctx for the SNR callback
  TrackingPlanner planner_;
  std::mt19937_64 rng_;
  std::size_t team_size_ = 0;
  std::string last_decision_ = "none";
  int plan_count_ = 0;
};

/**
 * Line-of-sight shortcut of a waypoint path (see MultiQLearningPolicyConfig::shortcut_paths).
 * @param start_m UUV position [m]; @param waypoints_m path after the start [m] (kept if empty);
 * @param plan the plan the path belongs to (level targets, stand-off radius, ts, time);
 * @param speed_mps UUV speed [m/s] used for the arrival time along a leg;
 * @param sample_m spacing of the clearance checks along a leg [m] (> 0).
 * Greedy: from the current point, jump to the farthest later waypoint whose leg is clear
 * (every sample at arrival time tau outside standoff_radius_m of the target interpolated
 * between the plan's estimate (tau = 0) and the levels (tau = n ts), held at L_N after).
 * The last waypoint (the goal) is always kept; a leg between consecutive waypoints is
 * always accepted. Throws std::invalid_argument on a non-positive speed or sample spacing.
 */
std::vector<Eigen::Vector2d> shortcutPath(const Eigen::Vector2d& start_m,
                                          const std::vector<Eigen::Vector2d>& waypoints_m, const TrackingPlan& plan,
                                          double speed_mps, double sample_m = 10.0);

/** Factory used by makePolicy("qlearning", config) (policy_factory.cpp). */
std::shared_ptr<UuvMotionPolicy> makeMultiQLearningPolicy(const TrackingMissionConfig& config);

}  // namespace tracking_planner

#pragma once
/**
 * @file collaborative_qlearning_planner.h
 * @brief The collaborative 3-UUV tracking planner, "qlearning" (thesis Sec. 5.1.3, Fig. 5.6,
 *        Table 5.1): look-ahead payout maps -> goal selection at L_N -> Algorithm 3 Q-learning
 *        per UUV -> waypoint lists, plus the three replanning triggers. ROS-free and
 *        clock-free: the caller passes the time, so the same object runs inside the
 *        TrackingMission batch engine and the mrobot ROS node (which publishes lastPlan()'s
 *        payout maps and goals).
 *
 * Per call of plan(request):
 *  1. the estimate request.target (weighted-mean position, running-average speed/heading,
 *     Eqs. 5.1-5.2);
 *  2. needsReplan (speed 20 %, heading 20 %, time L_(N-2) ts, Table 5.1), plus a forced replan
 *     when the team size changes (a UUV lost or regained);
 *  3. on a trigger: look-ahead levels L_1..L_N from request.filter (ParticleFilter::predictMean,
 *     and predictParticles when particles_per_level > 0), ts = cell / UUV speed apart, and
 *     makePlan for the UUVs present in request.uuv_positions (goal selection for that many
 *     UUVs), SNR from request.channel (Eq. 5.3: activeSnrDb with the aspect angle of the UUV
 *     seen from the predicted target), payout from search_planner's OperatingPointOptimizer
 *     (Eq. 4.24 with n = 1, optimised over P_F per Eq. 4.30, tabulated once in the constructor).
 */

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tracking_planner/goal_selection.h"
#include "tracking_planner/lookahead.h"
#include "tracking_planner/multi_qlearning.h"
#include "tracking_planner/planners.h"
#include "vehicle_sims/angles.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace tracking_planner {

struct TrackingMissionConfig;

/** Replanning criteria (Table 5.1). */
struct ReplanConfig {
  /** Speed trigger: |v - v_plan| / max(v_plan, min_reference_speed_mps) >= this (Table 5.1: 20 %). */
  double speed_change_fraction = 0.2;
  /**
   * Heading trigger: |wrap(h - h_plan)| / heading_full_scale_rad >= this (Table 5.1: 20 %).
   * "20 % of a heading" is read as 20 % of the largest possible heading difference, a
   * half turn (pi rad), i.e. 36 deg; a ratio of raw heading values would depend on the
   * frame's zero direction and blow up at heading 0 (trajectory T2 starts at 0 deg).
   */
  double heading_change_fraction = 0.2;
  double heading_full_scale_rad = vehicle_sims::kPi;  ///< [rad]
  /** Time trigger after time_limit_levels * ts; 0 = N - 2 levels (Table 5.1: L_(N-2) x ts), at least 1. */
  int time_limit_levels = 0;
  /**
   * Reference-speed floor [m/s] for the speed ratio; the heading trigger is also disabled when
   * both speeds are below it (the heading of a target at rest is undefined).
   */
  double min_reference_speed_mps = 0.1;
  /** Absolute tolerance on the fractions/time so a change of exactly the threshold fires despite rounding. */
  double tolerance = 1e-9;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** Which replanning criteria fired (several may fire at once). */
struct ReplanDecision {
  bool no_plan = false;                  ///< there is no plan yet
  bool speed = false;                    ///< criterion 1: speed estimate change
  bool heading = false;                  ///< criterion 2: heading estimate change
  bool time = false;                     ///< criterion 3: time limit
  double speed_change_fraction = 0.0;    ///< measured |dv| / v_ref
  double heading_change_fraction = 0.0;  ///< measured |dh| / full scale
  double time_since_plan_s = 0.0;        ///< [s]
  double time_limit_s = 0.0;             ///< [s]
  /** True if any trigger fired. */
  bool any() const { return no_plan || speed || heading || time; }
  /** E.g. "speed,time" or "none". */
  std::string describe() const;
};

/**
 * Pure evaluation of the three replanning criteria (Sec. 5.1.3) against a reference.
 * Uses the estimates' position, speed_mps and heading_rad.
 * @param reference estimate at the last plan, made at @p reference_time_s [s];
 * @param current current estimate at @p time_s [s]; @param ts_s cell-crossing time [s];
 * @param num_levels L_N.
 */
ReplanDecision evaluateReplan(const ReplanConfig& config, const TrackerState& reference, double reference_time_s,
                              const TrackerState& current, double time_s, double ts_s, int num_levels);

/** The planner's parameters (Table 5.1 defaults plus the project's choices). */
struct CollaborativeQLearningConfig {
  LookaheadConfig lookahead;       ///< look-ahead levels and payout maps (Sec. 5.1.3, Fig. 5.3)
  GoalSelectionConfig goals;       ///< goal selection at L_N (Fig. 5.4)
  MultiQLearningConfig qlearning;  ///< Algorithm 3
  ReplanConfig replan;             ///< replanning criteria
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
   * fall behind for good) is removed. See docs/fidelity/tracking_planner.md ("qlearning" planner section) for the
   * measured effect. false = the cell-centre waypoints of Algorithm 3 unchanged.
   */
  bool shortcut_paths = true;
  /**
   * The payout's prior (lookahead.prior) is the mission's detection prior
   * (TrackingMissionConfig::detection_prior, the same information measure as the detector's
   * operating point); false once a `planner:` section set `prior`.
   */
  bool prior_from_mission = true;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/**
 * Applies a `planner:` YAML map onto @p config (the trials loader calls it once per layer:
 * world defaults, trials-file overrides, trial overrides). Keys (all optional):
 *   max_lookahead (L_N), payout_map_m, cell_m, gamma, reward_gain, epsilon, alpha,
 *   velocity_change_pct, heading_change_pct (Table 5.1);
 *   time_limit_levels, heading_full_scale_deg, standoff_m, prior, particles_per_level,
 *   min_goal_spacing_m, min_bearing_separation_deg, progress_reward_bits, forbid_standoff,
 *   max_episodes, use_filter_levels, require_initialized_target, remove_collinear_waypoints,
 *   shortcut_paths
 *   (project choices, see docs/fidelity/tracking_planner.md ("qlearning" planner section)).
 * A `prior` key clears prior_from_mission. Does not validate (call validate() once every
 * layer is applied).
 * @param where the section's name in messages (e.g. "trials.yaml: overrides.planner")
 * @throws std::invalid_argument naming the key for an unknown key or a malformed value, or
 *         when @p section is not a map.
 */
void applyPlannerSection(const YAML::Node& section, CollaborativeQLearningConfig& config, const std::string& where);

/** A config from a `planner:` YAML map text (empty text = all defaults), validated. */
CollaborativeQLearningConfig collaborativeQLearningConfigFromYaml(const std::string& planner_yaml);

/** One key of the `planner:` section with its value in the section's units (pct, deg). */
struct PlannerSectionValue {
  enum class Kind { kInteger, kReal, kBoolean };
  std::string key;
  Kind kind = Kind::kReal;
  double value = 0.0;
};

/**
 * The `planner:` section that applyPlannerSection reads back to @p config: every key, `prior`
 * only when the section set it (prior_from_mission false).
 */
std::vector<PlannerSectionValue> plannerSectionValues(const CollaborativeQLearningConfig& config);

/**
 * The planner config of a mission: TrackingMissionConfig::planner_config with the mission's UUV
 * speed (ts = cell / speed, Sec. 5.1.3; a stationary mission keeps the 2 kn default), its
 * detection_dof and, unless the section set `prior`, its detection prior.
 * @throws std::invalid_argument naming the field when the result fails validation.
 */
CollaborativeQLearningConfig plannerConfigForMission(const TrackingMissionConfig& mission);

/** The collaborative Q-learning team planner ("qlearning"). Not thread-safe; one per mission. */
class CollaborativeQLearningPlanner : public TrackingPlanner {
 public:
  /**
   * Payout by search_planner's information measure (Eq. 4.24, n = 1, Eq. 4.30), tabulated
   * once (~75 ms).
   * @throws std::invalid_argument on an invalid config.
   */
  explicit CollaborativeQLearningPlanner(const CollaborativeQLearningConfig& config);
  /** The same with another single-pass payout [bits] of (linear SNR, prior) (e.g. a test stand-in). */
  CollaborativeQLearningPlanner(const CollaborativeQLearningConfig& config, PayoutFunction payout);

  std::string name() const override { return "qlearning"; }

  /** Forget the plan and reseed the planner's own generator (used when request.rng is null). */
  void reset(std::uint64_t seed) override;

  /**
   * One planning period: a new TeamPlan (one waypoint list [m, map] per entry of
   * request.uuv_positions, ending at that UUV's goal) when a replanning criterion fires or there
   * is no plan (or the team size changed), else std::nullopt. Q-learning draws from request.rng
   * if set, else from the generator seeded by reset().
   * @throws std::invalid_argument if request.channel or request.filter is null,
   *         request.uuv_positions is empty or holds a non-finite position (the previous plan is kept).
   */
  std::optional<TeamPlan> plan(const TeamPlanRequest& request) override;

  /**
   * The planning step of a triggered replan (Sec. 5.1.3, Fig. 5.6): payout maps of @p levels
   * (empty: predicted from request.target by the constant-velocity model of Eqs. 5.1-5.2) with
   * SNR @p snr (Eq. 5.3), goals at L_N (Fig. 5.4), Algorithm 3 per UUV of
   * request.uuv_positions, then the flown waypoint lists (shortcutPath /
   * removeCollinearWaypoints as configured). Kept as the replanning reference.
   * Uses request.t_s, request.uuv_positions and request.target only.
   * @throws std::invalid_argument on bad input (no UUVs, non-finite values, wrong number of
   *         levels); the previous plan is then kept.
   */
  const TeamPlan& makePlan(const TeamPlanRequest& request, const std::vector<LookaheadLevel>& levels,
                           const SnrFunction& snr, std::mt19937_64& rng);

  /** Which replanning triggers fire now (no_plan if no plan was made yet). */
  ReplanDecision needsReplan(double time_s, const TrackerState& estimate) const;

  /** Look-ahead levels from the constant-velocity model (Eqs. 5.1-5.2), ts apart from @p time_s. */
  std::vector<LookaheadLevel> predictLevels(const TrackerState& estimate, double time_s) const;

  /** Last plan (payout maps, goals, paths) or nullptr before the first plan. */
  const TeamPlan* lastPlan() const override { return last_ ? &*last_ : nullptr; }
  bool hasPlan() const { return last_.has_value(); }
  /**
   * Why the last plan() call did (or did not) replan: a ReplanDecision::describe() string
   * ("no_plan", "speed,time", "none", ...), "team_size" when the number of UUVs changed, or
   * "target_not_initialized".
   */
  std::string lastDecision() const override { return last_decision_; }
  /** Number of plans made since construction / the last reset(). */
  int planCount() const { return plan_count_; }
  const CollaborativeQLearningConfig& config() const { return config_; }

  /** ts = cell_size / UUV speed [s]. */
  double cellCrossingTime() const { return config_.lookahead.cellCrossingTime(); }
  /** Time trigger period (Table 5.1: L_(N-2) x ts) [s]. */
  double replanTimeLimit() const;

 private:
  std::vector<LookaheadLevel> levelsFor(const TeamPlanRequest& request) const;

  CollaborativeQLearningConfig config_;
  LookaheadMapper mapper_;
  MultiQLearner qlearner_;
  std::optional<TeamPlan> last_;
  std::mt19937_64 rng_;
  std::size_t team_size_ = 0;
  std::string last_decision_ = "none";
  int plan_count_ = 0;
};

/**
 * Line-of-sight shortcut of a waypoint path (see CollaborativeQLearningConfig::shortcut_paths).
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
                                          const std::vector<Eigen::Vector2d>& waypoints_m, const TeamPlan& plan,
                                          double speed_mps, double sample_m = 10.0);

}  // namespace tracking_planner

#pragma once
/**
 * @file tracking_planner.h
 * The 3-UUV tracking planner policy (thesis Sec. 5.1.3, Fig. 5.6, Table 5.1): look-ahead
 * payout maps -> goal selection at L_N -> Algorithm 3 Q-learning per UUV -> waypoint lists,
 * plus the three replanning triggers. ROS-free and clock-free: the caller passes the time,
 * so the same object runs inside the TrackingMission batch engine and the mrobot ROS node.
 */

#include "tracking_planner/goal_selection.h"
#include "tracking_planner/lookahead.h"
#include "tracking_planner/multi_qlearning.h"

#include <Eigen/Core>

#include <optional>
#include <random>
#include <string>
#include <vector>
#include "vehicle_sims/angles.h"

namespace tracking_planner {

/** Target state estimate (e.g. the particle filter's mean, Eqs. 5.1-5.2 running averages). */
struct TargetEstimate {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< [m, map ENU]
  double speed_mps = 0.0;                                ///< [m/s]
  double heading_rad = 0.0;                              ///< [rad, ENU from +x]
};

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

/** All planner parameters. */
struct TrackingPlannerConfig {
  LookaheadConfig lookahead;
  GoalSelectionConfig goals;
  MultiQLearningConfig qlearning;
  ReplanConfig replan;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** Planner input. */
struct TeamPlanRequest {
  double time_s = 0.0;                           ///< current time [s]
  std::vector<Eigen::Vector2d> uuv_positions_m;  ///< current UUV positions (estimates) [m]
  TargetEstimate estimate;                       ///< current target estimate
  /**
   * Particle-filter predictions for L_1..L_N (time_s + n*ts). Empty: predicted from
   * @ref estimate with the constant-velocity model of Eqs. 5.1-5.2.
   */
  std::vector<LookaheadLevel> levels;
};

/** Planner output. */
struct TrackingPlan {
  double time_s = 0.0;                 ///< time the plan was made [s]
  double ts_s = 0.0;                   ///< cell-crossing time [s]
  TargetEstimate estimate;             ///< estimate the plan was made from (replanning reference)
  std::vector<LookaheadLevel> levels;  ///< levels used
  std::vector<PayoutMap> payout_maps;  ///< one per level, same grid (centred on L_N)
  GoalSelection goals;                 ///< goals.goals[j] for UUV j
  std::vector<UuvPath> paths;          ///< paths[j].waypoints_m: waypoint list for UUV j [m, map]
};

/**
 * Pure evaluation of the three replanning criteria (Sec. 5.1.3) against a reference.
 * @param reference estimate at the last plan, made at @p reference_time_s [s];
 * @param current current estimate at @p time_s [s]; @param ts_s cell-crossing time [s];
 * @param num_levels L_N.
 */
ReplanDecision evaluateReplan(const ReplanConfig& config, const TargetEstimate& reference, double reference_time_s,
                              const TargetEstimate& current, double time_s, double ts_s, int num_levels);

/** The tracking planner policy. Not thread-safe; one instance per mission. */
class TrackingPlanner {
 public:
  /**
   * @param snr SNR [dB] for a UUV/target/heading (Eq. 5.3, tracking sonar model)
   * @param payout single-pass payout [bits] for (linear SNR, prior) (Eq. 4.24, search_planner)
   * Throws std::invalid_argument on a bad config or empty functions.
   */
  TrackingPlanner(const TrackingPlannerConfig& config, SnrFunction snr, PayoutFunction payout);

  /**
   * Makes a new plan and keeps it as the replanning reference.
   * @param rng seeded generator for Q-learning. Throws std::invalid_argument on bad input
   * (no UUVs, non-finite values, wrong number of levels); the previous plan is then kept.
   */
  const TrackingPlan& plan(const TeamPlanRequest& request, std::mt19937_64& rng);

  /** Which replanning triggers fire now (no_plan if plan() never succeeded). */
  ReplanDecision needsReplan(double time_s, const TargetEstimate& estimate) const;

  /** Look-ahead levels from the constant-velocity model (Eqs. 5.1-5.2), ts apart from @p time_s. */
  std::vector<LookaheadLevel> predictLevels(const TargetEstimate& estimate, double time_s) const;

  bool hasPlan() const { return last_.has_value(); }
  /** Last plan; throws std::logic_error if there is none. */
  const TrackingPlan& lastPlan() const;
  /** Forget the last plan (next needsReplan() reports no_plan). */
  void reset() { last_.reset(); }

  /** ts = cell_size / UUV speed [s]. */
  double cellCrossingTime() const { return config_.lookahead.cellCrossingTime(); }
  /** Time trigger period (Table 5.1: L_(N-2) x ts) [s]. */
  double replanTimeLimit() const;
  const TrackingPlannerConfig& config() const { return config_; }

 private:
  TrackingPlannerConfig config_;
  LookaheadMapper mapper_;
  MultiQLearningPlanner qlearning_;
  std::optional<TrackingPlan> last_;
};

}  // namespace tracking_planner

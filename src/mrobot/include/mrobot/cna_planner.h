#pragma once
/** @file cna_planner.h  Adaptive CNA heading planner with distance penalties (Algorithm 1, Fig. 3.4). */
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mrobot/cna_error_model.h"
#include "mrobot/world_model.h"

namespace mrobot {

struct CnaConfig {
  double period_s = 10.0;               ///< [s] tau, Alg. 1 runs every 10 s
  double speed_mps = 0.25;              ///< [m/s] s^CNA (Eq. 1)
  double max_turn_rate_rad_s = 0.157;   ///< [rad/s] bounds the heading options to +-rate*tau
  int num_headings = 9;                 ///< A options, evenly spaced (odd: includes 0)
  std::string error_model = "ellipse";  ///< "ellipse" (Eqs. 2-4) | "ekf"
  double alpha_m2_per_s = 0.001;        ///< [m^2/s] DR variance growth (Eq. 4)
  double range_sigma_m = 0.1;           ///< [m] range noise
  double acoustic_range_m = 100.0;      ///< [m] ranges are received within this distance
  double initial_error_m = 0.3;         ///< [m] initial 1-sigma error per axis
  double min_dist_m = 1.5;              ///< [m] Eq. 7: closer to a team-mate is penalised
  double max_dist_m = 12.0;             ///< [m] Eq. 8: farther from a team-mate is penalised
  double min_standoff_m = 1.5;          ///< [m] Eq. 9: closer to the target footprint is penalised
  double comms_range_m = 20.0;          ///< [m] Eq. 10: farther from the command ship is penalised
  Vec2 command_ship{-7.0, 0.0};         ///< [m] command ship / topside station position
  bool cumulative_penalties = false;    ///< false (thesis, Fig. 3.4): Eqs. 7-10 as an if/elseif
                                        ///< chain (first violated only); true: every one applies
  bool hard_constraints = false;        ///< variant "constrained": stand-off, comms range, tank
                                        ///< wall and collision are constraints (options violating
                                        ///< them are dropped while a feasible one exists)
  bool lookahead = false;               ///< variant "constrained": feasible = this step and some
                                        ///< next step feasible
  /** "greedy" (Algorithm 1: one step, Eq. 5/6 + Eqs. 7-10) | "horizon" (expected UUV covariance
   *  trace summed over horizon_steps steps, EKF propagation; Chitre 2010, Hudson & Seto 2014). */
  std::string planner = "greedy";
  int horizon_steps = 6;                 ///< horizon planner: steps of period_s looked ahead
  int horizon_branch = 3;                ///< horizon planner: heading options per later step
  double fix_probability = 1.0;          ///< horizon planner: P(range fix delivered) within
                                         ///< acoustic_range_m (expected-covariance weighting)
  int path_samples = 10;                 ///< samples along a step for the hard constraints
  double vehicle_turn_rate_rad_s = 0.0;  ///< [rad/s] the USV's physical turn rate: > 0 turns at
                                         ///< this rate, then runs straight (0: Eq. 1's instant turn)
  double constraint_margin_m = 0.2;      ///< [m] hard constraints hold with this margin
  /** @throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** A team-mate as the CNA sees it (estimate and velocity in `map`). */
struct CnaTeammate {
  std::string name;
  Vec3 position{0.0, 0.0, 0.0};  ///< [m]
  Vec3 velocity{0.0, 0.0, 0.0};  ///< [m/s]
  bool dead_reckoning = false;   ///< true: its error enters the cost (UUV); false: penalties only
  std::vector<Vec3> route;       ///< [m] remaining planned waypoints (horizon planner); empty:
                                 ///< constant velocity
  double route_speed_mps = 0.0;  ///< [m/s] speed along `route`
  /** Predicted position after `s` seconds [m]: along the route if one is given, else constant velocity. */
  Vec3 predict(double s) const;
};

/** Target region for Eq. 9: the footprint once measured, else a circle around the report. */
struct TargetRegion {
  bool has_footprint = false;
  Footprint footprint;
  Vec2 centre{0.0, 0.0};
  double radius_m = 0.0;
  /** Horizontal distance [m] from p to the target (0 inside). */
  double distance(const Vec2& p) const;
};

/** Which penalties (Eqs. 7-10, + tank wall) apply. */
struct CnaPenalties {
  bool too_close = false;  ///< Eq. 7
  bool too_far = false;    ///< Eq. 8
  bool standoff = false;   ///< Eq. 9
  bool comms = false;      ///< Eq. 10
  bool boundary = false;   ///< tank wall (extension)
  bool any() const { return too_close || too_far || standoff || comms || boundary; }
};

/** Distances of one candidate end position that drive the penalties [m]. */
struct PenaltyInputs {
  double d_mate_min = 1e18;
  double d_mate_max = 0.0;
  double d_target = 1e18;
  double d_ship = 0.0;
  double boundary_excess = -1.0;  ///< > 0: beyond the usable tank radius
};

/**
 * Apply Eqs. 7-10 to a cost C:
 *  Eq. 7  d_min < min_dist      : C = 2 (C + 2 (min_dist - d_min))
 *  Eq. 8  d_max > max_dist      : C = 2 (C + (d_max - max_dist))
 *  Eq. 9  d_tgt < min_standoff  : C = 2 (C + 2 (min_standoff - d_tgt))
 *  Eq. 10 d_ship > comms_range  : C = 2 (C + (d_ship - comms_range))
 *  wall   excess > 0            : C = 2 (C + 2 excess)
 * @param fired out: penalties that were applied (chain mode: the first violated only)
 */
double applyPenalties(double cost, const PenaltyInputs& in, const CnaConfig& cfg, CnaPenalties* fired);

/** One evaluated heading option. */
struct HeadingOption {
  double delta_rad = 0.0;    ///< heading change
  double heading_rad = 0.0;  ///< psi_{t+1} (Eq. 1)
  Vec2 position{0.0, 0.0};   ///< x_{t+1} (Eq. 1)
  double error_cost = 0.0;   ///< Eq. 6 [m^2]
  double cost = 0.0;         ///< after Eqs. 7-10
  PenaltyInputs distances;
  CnaPenalties violated;           ///< conditions that hold at x_{t+1}
  CnaPenalties fired;              ///< penalties applied
  bool feasible = true;            ///< hard constraints hold along the step (and lookahead)
  double violation_m = 0.0;        ///< [m] worst hard-constraint violation along this step (0 if none)
  bool range_predicted = false;    ///< a range fix to a dead-reckoning mate is predicted
  double shadow_error_cost = 0.0;  ///< Eq. 5 cost under the other error model (ellipse <-> EKF)
  double shadow_cost = 0.0;        ///< shadow_error_cost after Eqs. 7-10
};

/** One planning step seen by both error models (for the ellipse vs EKF comparison). */
struct ModelDisagreement {
  bool differ = false;         ///< the two models choose different headings
  bool penalty_fired = false;  ///< some option was penalised (Eqs. 7-10)
  bool range_gated = false;    ///< options differ in whether a range fix is predicted
  double spread_m2 = 0.0;      ///< max - min error cost over options (primary model) [m^2]
  double correlation = 0.0;    ///< |rho| of the EKF covariance in the CNA->UUV frame
  double regret_m2 = 0.0;      ///< EKF cost of the ellipse pick - EKF cost of the EKF pick [m^2]
};

/** Algorithm 1. Holds one error model per dead-reckoning team-mate. */
class CnaPlanner {
 public:
  /** @throws std::invalid_argument on a bad config. */
  explicit CnaPlanner(const CnaConfig& cfg);

  const CnaConfig& config() const { return cfg_; }
  /**
   * USV position after `s` seconds of a step from p0 with yaw0, commanded to `heading`
   * (Eq. 1; with vehicle_turn_rate_rad_s > 0 the turn takes time) [m].
   */
  Vec2 propagate(const Vec2& p0, double yaw0, double heading, double s) const;
  /** Heading changes delta_i [rad], i = 1..A. */
  std::vector<double> headingOptions() const;

  /** Evaluate every option from the USV pose `usv` (Eqs. 1-10). */
  std::vector<HeadingOption> evaluate(const Pose2& usv, const std::vector<CnaTeammate>& mates,
                                      const TargetRegion& target, const Environment& env);
  /** Pick the least-cost feasible option (ties: smallest |delta|); if none is feasible, the one
   *  with the smallest constraint violation (then the least cost). */
  static const HeadingOption& choose(const std::vector<HeadingOption>& options);
  /** The option the shadow (other) error model would choose (same rule as choose()). */
  static const HeadingOption& chooseShadow(const std::vector<HeadingOption>& options);
  /** Compare the primary and shadow choices of one evaluated step. */
  ModelDisagreement compareModels(const std::vector<HeadingOption>& options) const;
  /**
   * Horizon planner: the first heading of the sequence (A first options, horizon_branch later
   * options per step) minimising sum_k (E[trace P_k] with Eqs. 7-10 applied per step), with P
   * the EKF covariance of the dead-reckoning team-mate and range fixes expected with
   * fix_probability within acoustic range. Fills `options` (cost = best sequence cost).
   */
  HeadingOption planHorizon(const Pose2& usv, const std::vector<CnaTeammate>& mates, const TargetRegion& target,
                            const Environment& env, std::vector<HeadingOption>* options);
  /** evaluate + choose. */
  HeadingOption plan(const Pose2& usv, const std::vector<CnaTeammate>& mates, const TargetRegion& target,
                     const Environment& env);

  /**
   * Goal seeking with the same options and the hard constraints + look-ahead, whatever
   * hard_constraints says (used to bring the USV to the rendezvous; not Algorithm 1): the
   * feasible option whose end position is closest to `goal`.
   */
  HeadingOption planToward(const Pose2& usv, const Vec2& goal, const std::vector<CnaTeammate>& mates,
                           const TargetRegion& target, const Environment& env) const;

  /** Advance the error models to the actual positions after a step; range[j]: fix delivered to mate j. */
  void commit(const Vec2& usv, const std::vector<CnaTeammate>& mates, const std::vector<bool>& range);
  /** Modelled rms error [m] of a team-mate (0 if unknown). */
  double modelledError(const std::string& name) const;

 private:
  TeammateErrorModel& model(const std::string& name, const Vec2& usv, const Vec2& mate);
  bool stepFeasible(const Vec2& p0, double yaw0, double heading, const std::vector<CnaTeammate>& mates, double t0,
                    const TargetRegion& target, const Environment& env) const {
    return stepViolation(p0, yaw0, heading, mates, t0, target, env) <= 0.0;
  }
  /** [m] worst violation of the hard constraints (with margin) along a step; <= 0: feasible. */
  double stepViolation(const Vec2& p0, double yaw0, double heading, const std::vector<CnaTeammate>& mates, double t0,
                       const TargetRegion& target, const Environment& env) const;
  /** Feasibility by the hard constraints when `constrained` (+ one-step look-ahead when
   *  `lookahead`); else every option is feasible. */
  void finishOption(HeadingOption& o, const Pose2& usv, const std::vector<CnaTeammate>& mates,
                    const TargetRegion& target, const Environment& env, bool constrained, bool lookahead) const;

  CnaConfig cfg_;
  ErrorModelParams params_;
  std::map<std::string, std::unique_ptr<TeammateErrorModel>> models_;
  std::map<std::string, std::unique_ptr<TeammateErrorModel>> shadow_;  ///< the other error model
  std::map<std::string, EkfErrorModel> ekf_;
  double last_bearing_ = 0.0;  ///< [rad] CNA -> dead-reckoning mate at the last evaluate()                         ///<
                               ///< horizon planner state
  double horizonCost(const Pose2& start, double first_delta, const std::vector<CnaTeammate>& mates,
                     const TargetRegion& target, const Environment& env) const;
};

}  // namespace mrobot

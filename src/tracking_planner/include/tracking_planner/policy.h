#pragma once
/**
 * @file policy.h
 * @brief Interface between the tracking engine and the UUV motion planner (the collaborative planner plugs the
 *        collaborative Q-learning planner in here; the LBL baseline / stationary UUVs use
 *        StationaryPolicy).
 */

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/particle_filter.h"
#include "tracking_planner/trial_world.h"

namespace tracking_planner {

/** Everything a planner may look at when it is asked for a plan (all pointers non-null). */
struct PlanningContext {
  double t_s = 0.0;                            ///< mission time [s]
  TrackerState target;                         ///< lead's current estimate (Eqs. 5.1-5.2 state)
  const ParticleFilter* filter = nullptr;      ///< for look-ahead predictions (predictMean/Particles)
  std::vector<Eigen::Vector2d> uuv_positions;  ///< team positions [m], index 0 = lead (UUV 1)
  std::vector<double> uuv_headings_rad;        ///< team headings [rad]
  double uuv_speed_mps = 0.0;                  ///< cruise speed [m/s] (thesis: 2 kn)
  const AcousticChannel* channel = nullptr;    ///< sonar equation + ROC (SNR -> P_D, P_F)
  const Polygon* boundary = nullptr;           ///< operating area
  std::mt19937_64* rng = nullptr;              ///< seeded generator reserved for the policy
};

struct TrackingPlan;  // tracking_planner.h: payout maps, goals and paths of a planner

/** Waypoint lists, one per UUV (same order as PlanningContext::uuv_positions). */
struct TeamPlan {
  std::vector<std::vector<Eigen::Vector2d>> waypoints;  ///< [m]; an empty list = hold position
};

/** A UUV team motion policy (nav_core-style: one interface, implementation chosen by name). */
class UuvMotionPolicy {
 public:
  virtual ~UuvMotionPolicy() = default;
  /** Name used in configs and the summary ("stationary", "qlearning", ...). */
  virtual std::string name() const = 0;
  /** Called once before a mission starts (the engine passes its derived seed). */
  virtual void reset(std::uint64_t /*seed*/) {}
  /**
   * Called every planning period. Return a new TeamPlan to replace the current one, or
   * std::nullopt to keep following the current plan (the policy owns its replanning
   * criteria, e.g. Table 5.1's velocity/heading change thresholds and time limit).
   */
  virtual std::optional<TeamPlan> plan(const PlanningContext& ctx) = 0;
  /** What the last plan was built from (payout maps, goals) for display; nullptr if none. */
  virtual const TrackingPlan* lastPlan() const { return nullptr; }
  /** Why the last plan() call did or did not replan (for logs). */
  virtual std::string lastDecision() const { return name(); }
};

/** UUVs (or LBL beacons) hold their start positions: never plans. */
class StationaryPolicy : public UuvMotionPolicy {
 public:
  std::string name() const override { return "stationary"; }
  std::optional<TeamPlan> plan(const PlanningContext&) override { return std::nullopt; }
};

struct TrackingMissionConfig;
/**
 * Policy by name: "stationary" always; "qlearning" when the collaborative planner is compiled in
 * (header tracking_planner/multi_qlearning_policy.h providing
 * `std::shared_ptr<UuvMotionPolicy> makeMultiQLearningPolicy(const TrackingMissionConfig&)`).
 * @throws std::invalid_argument for an unknown or unavailable name.
 */
std::shared_ptr<UuvMotionPolicy> makePolicy(const std::string& name, const TrackingMissionConfig& config);

}  // namespace tracking_planner

#pragma once
/**
 * @file planners.h
 * @brief Tracking planners behind one interface (as search_planner's planners.h): the engine
 *        asks a TrackingPlanner for a TeamPlan every planning period; the implementation is
 *        chosen by name (makePlanner): "stationary" (the LBL baseline, UUVs that do not move)
 *        or "qlearning" (the collaborative Q-learning planner, CollaborativeQLearningPlanner).
 */

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/goal_selection.h"
#include "tracking_planner/lookahead.h"
#include "tracking_planner/multi_qlearning.h"
#include "tracking_planner/particle_filter.h"
#include "tracking_planner/trial_world.h"

namespace tracking_planner {

/** Everything a planner may use to plan the team (pointers non-null when the engine asks). */
struct TeamPlanRequest {
  double t_s = 0.0;                            ///< mission time [s]
  TrackerState target;                         ///< lead's current estimate (Eqs. 5.1-5.2 state)
  const ParticleFilter* filter = nullptr;      ///< for look-ahead predictions (predictMean/Particles)
  std::vector<Eigen::Vector2d> uuv_positions;  ///< team positions [m], index 0 = lead (UUV 1)
  std::vector<double> uuv_headings_rad;        ///< team headings [rad]
  double uuv_speed_mps = 0.0;                  ///< cruise speed [m/s] (thesis: 2 kn)
  const AcousticChannel* channel = nullptr;    ///< sonar equation + ROC (SNR -> P_D, P_F)
  const Polygon* boundary = nullptr;           ///< operating area
  std::mt19937_64* rng = nullptr;              ///< seeded generator reserved for the planner
};

/**
 * A team plan: the waypoint lists the UUVs fly (one per entry of TeamPlanRequest::uuv_positions)
 * and, for a planner that builds them (Sec. 5.1.3, Fig. 5.6), what they were built from.
 */
struct TeamPlan {
  std::vector<std::vector<Eigen::Vector2d>> waypoints;  ///< [m]; an empty list = hold position
  double time_s = 0.0;                                  ///< time the plan was made [s]
  double ts_s = 0.0;                                    ///< cell-crossing time [s]
  TrackerState estimate;                                ///< estimate planned from (replanning reference)
  std::vector<LookaheadLevel> levels;                   ///< look-ahead levels L_1..L_N used
  std::vector<PayoutMap> payout_maps;                   ///< one per level, same grid (centred on L_N)
  GoalSelection goals;                                  ///< goals.goals[j] for UUV j
  std::vector<UuvPath> paths;                           ///< learnt cell paths (Algorithm 3), before shortcuts
};

/** A UUV team tracking planner (nav_core-style: one interface, implementation chosen by name). */
class TrackingPlanner {
 public:
  virtual ~TrackingPlanner() = default;
  /** Name used in configs and the summary ("stationary", "qlearning"). */
  virtual std::string name() const = 0;
  /** Called once before a mission starts (the engine passes its derived seed). */
  virtual void reset(std::uint64_t /*seed*/) {}
  /**
   * Called every planning period. Return a new TeamPlan to replace the current one, or
   * std::nullopt to keep following the current plan (the planner owns its replanning
   * criteria, e.g. Table 5.1's velocity/heading change thresholds and time limit).
   */
  virtual std::optional<TeamPlan> plan(const TeamPlanRequest& request) = 0;
  /** The last plan made (payout maps, goals) for display; nullptr if none. */
  virtual const TeamPlan* lastPlan() const { return nullptr; }
  /** Why the last plan() call did or did not replan (for logs). */
  virtual std::string lastDecision() const { return name(); }
};

/** UUVs (or LBL beacons) hold their start positions: never plans. */
class StationaryPlanner : public TrackingPlanner {
 public:
  std::string name() const override { return "stationary"; }
  std::optional<TeamPlan> plan(const TeamPlanRequest&) override { return std::nullopt; }
};

/// Planner names makePlanner() accepts.
const std::vector<std::string>& plannerNames();

struct TrackingMissionConfig;
/**
 * Factory by name: "stationary" or "qlearning" (CollaborativeQLearningPlanner with the
 * mission's planner config, plannerConfigForMission()).
 * @throws std::invalid_argument naming an unknown planner or an invalid config.
 */
std::shared_ptr<TrackingPlanner> makePlanner(const std::string& name, const TrackingMissionConfig& config);

}  // namespace tracking_planner

#pragma once
/**
 * @file tracking_mission.h
 * @brief The batch world of one tracking trial (no ROS master, lockstep time, seeded): the
 *        UUVs and the target move with vehicle_sims' models, the AcousticChannel pings, and the
 *        lead's TrackingLead (the same engine the ROS node runs) fuses and plans.
 *
 * Usage:
 * @code
 *   TrialSet set = loadTrials(defaultConfigDir() + "/trials.yaml");
 *   TrackingMissionConfig cfg = set.byId(0).forSolution(Solution::kLbl);
 *   TrackingMission m(cfg, seed, makePlanner(cfg.planner, cfg));
 *   while (!m.done()) m.step(1.0);        // or m.run();
 *   MissionSummary s = m.summary();       // rmse_m, pcrlb_rmse_m, counters
 *   const auto& log = m.samples();        // one TrackingSample per sample_period_s
 * @endcode
 * Event-driven inside step(): the vehicles advance on a fixed kVehicleStepS grid (as the
 * vehicle_sim_nodes do); pings every ping_period_s (all sensors together) from the latest
 * vehicle states (the target extrapolated at constant velocity, as acoustic_channel_node does),
 * modem deliveries at their exact times, the lead's fusion, plans every planning_period_s and
 * samples every sample_period_s. Same seed -> identical run (deriveSeed() streams: channel here,
 * tracker and planner in the lead).
 *
 * Fault trial (TrackingMissionConfig::lost_sensor / lost_at_s): from lost_at_s on the lost UUV stops
 * where it is, pings no more, the planner sees only the active UUVs (its lists are mapped back
 * by index) and the tracker expects one report fewer per cycle.
 */

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/pcrlb.h"
#include "tracking_planner/planners.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/tracking_lead.h"
#include "tracking_planner/trial_config.h"
#include "tracking_planner/trial_world.h"
#include "vehicle_sims/target_vehicle.h"
#include "vehicle_sims/uuv.h"

namespace tracking_planner {

/** One logged sample (each sample_period_s). */
struct TrackingSample {
  double t_s = 0.0;
  Eigen::Vector2d truth = Eigen::Vector2d::Zero();     ///< target [m]
  Eigen::Vector2d estimate = Eigen::Vector2d::Zero();  ///< weighted-mean estimate [m]
  double error_m = 0.0;                                ///< |estimate - truth| [m]
  double pcrlb_m = 0.0;                                ///< position bound sqrt(P_xx + P_yy) [m]
  double est_speed_mps = 0.0, est_heading_rad = 0.0;
  int fixes = 0;                         ///< cumulative filter updates + re-inits
  std::vector<Eigen::Vector2d> sensors;  ///< UUV/beacon positions [m]
};

/** Result figures of one run. */
struct MissionSummary {
  int trial = -1;
  std::string solution;
  std::string planner;  ///< the planner's name (summary.csv column `policy`, kept for existing tables)
  std::uint64_t seed = 0;
  double duration_s = 0.0;
  double rmse_m = 0.0;        ///< sqrt(mean error^2) over all samples (thesis "avg. RMSE")
  double mean_error_m = 0.0;  ///< mean error over all samples
  double final_error_m = 0.0;
  double pcrlb_rmse_m = 0.0;  ///< sqrt(mean bound^2) over all samples
  double time_first_fix_s = -1.0;
  int pings = 0, target_echoes = 0, false_alarms = 0, misses = 0, dropped = 0, delivered = 0;
  TrackerStats tracker;
  LeadCounters lead;
  std::string fault;  ///< the lead's fault (empty if none)
};

class TrackingMission {
 public:
  /**
   * @param config validated mission (throws std::invalid_argument otherwise)
   * @param seed   master seed
   * @param planner UUV team planner (null -> StationaryPlanner)
   * @param detection SNR -> (P_D, P_F) model (null -> makeInformationOptimalDetectionModel(
   *                  config.detection_dof, config.detection_prior)); share one between runs
   */
  TrackingMission(const TrackingMissionConfig& config, std::uint64_t seed,
                  std::shared_ptr<TrackingPlanner> planner = nullptr,
                  std::shared_ptr<const DetectionModel> detection = nullptr);

  /** Advance the simulation by dt_s [s] (> 0); no-op once done(). */
  void step(double dt_s);
  /** Step (1 s) until done(). */
  void run();
  bool done() const { return t_ >= duration_ - 1e-9; }
  double time() const { return t_; }
  /** Mission length [s]: until the target reaches end_x (capped by max_duration_s). */
  double duration() const { return duration_; }

  Eigen::Vector2d targetPosition() const { return target_pos_; }
  const std::vector<Eigen::Vector2d>& sensorPositions() const { return pos_; }
  /** True if sensor i is active at the current time (false after its loss). */
  bool sensorActive(std::size_t i) const { return lead_.sensorActive(i); }
  /** Indices of the active sensors, in order (what the planner's lists refer to). */
  std::vector<std::size_t> activeSensors() const { return lead_.activeSensors(); }
  const TrackingLead& lead() const { return lead_; }
  const TargetTracker& tracker() const { return lead_.tracker(); }
  const AcousticChannel& channel() const { return channel_; }
  const Pcrlb& pcrlb() const { return pcrlb_; }
  const TrackingMissionConfig& config() const { return config_; }
  const std::vector<TrackingSample>& samples() const { return samples_; }
  /** All ping outcomes so far (for analysis / the channel node tests). */
  const std::vector<PingOutcome>& pings() const { return pings_; }
  MissionSummary summary() const;

 private:
  void advanceWorld(double t_next);
  void stepVehicles(double t_next);
  void syncPoses();
  void doPings();
  void doPlan();
  void doSample();
  void applyLoss();

  TrackingMissionConfig config_;
  std::uint64_t seed_;
  TrackingLead lead_;
  AcousticChannel channel_;
  Pcrlb pcrlb_;
  std::mt19937_64 channel_rng_;
  std::vector<std::unique_ptr<vehicle_sims::Uuv>> uuvs_;  ///< empty for fixed beacons (LBL)
  std::unique_ptr<vehicle_sims::TargetVehicle> target_;
  double t_ = 0.0, duration_ = 0.0, grid_t_ = 0.0;
  double next_ping_ = 0.0, next_sample_ = 0.0;
  std::vector<Eigen::Vector2d> pos_;
  std::vector<double> heading_;
  Eigen::Vector2d target_pos_ = Eigen::Vector2d::Zero(), target_vel_ = Eigen::Vector2d::Zero();
  double target_yaw_ = 0.0;
  bool loss_applied_ = false;
  std::deque<RangeReport> in_flight_;  // sorted by delivered_time_s
  std::vector<PingOutcome> pings_;
  std::vector<TrackingSample> samples_;
  double time_first_fix_ = -1.0;
};

}  // namespace tracking_planner

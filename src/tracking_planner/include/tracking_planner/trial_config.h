#pragma once
/**
 * @file trial_config.h
 * @brief Tracking trial configuration (Tables 5.2-5.5) and its YAML loader.
 *
 * Files (config/tracking/): `bedford_basin.yaml` (world, defaults, configurations 1/2,
 * trajectories T1-T3, acoustic environments) and `trials.yaml` (trials 0-37, which names the
 * world file). Every trial may override any default section; a user's file can add trials.
 * The format is documented at the top of config/tracking/trials.yaml.
 */

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/config_paths.h"  // defaultConfigDir(): the shipped trials
#include "tracking_planner/collaborative_qlearning_planner.h"
#include "tracking_planner/pcrlb.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/trial_world.h"

namespace tracking_planner {

constexpr double kKnotMps = 0.514444;  ///< 1 kn [m/s]

enum class Solution { kLbl, kUuv };
Solution solutionFromString(const std::string& s);  ///< "lbl" | "uuv"
std::string toString(Solution s);

/** Everything TrackingMission needs for one run (a trial resolved for one solution). */
struct TrackingMissionConfig {
  int trial_id = -1;
  std::string description;
  Solution solution = Solution::kLbl;
  AcousticConfig acoustics;
  ChannelConfig channel;
  TrackerConfig tracker;
  PcrlbConfig pcrlb;
  TrajectorySpec trajectory;
  double target_speed_mps = 2.0 * kKnotMps;
  std::vector<Eigen::Vector2d> sensor_positions;  ///< LBL beacons = UUV starts [m]
  double uuv_speed_mps = 2.0 * kKnotMps;          ///< 0 -> stationary UUVs
  int lead_index = 0;                             ///< receiver of all reports (UUV 1)
  /** Fault trial: index of the sensor (UUV) lost at lost_at_s; -1 = none. A lost
   *  sensor stops moving and pinging; it may not be the lead. */
  int lost_sensor = -1;
  double lost_at_s = std::numeric_limits<double>::infinity();  ///< time of the loss [s]
  double ping_period_s = 10.0;                                 ///< all sensors ping together every period
  double first_ping_s = 1.0;
  double max_duration_s = 12000.0;  ///< cap if the target never reaches end_x
  double sample_period_s = 1.0;     ///< RMSE sampling (thesis: 1 s)
  double planning_period_s = 1.0;   ///< how often the planner is asked
  double waypoint_acceptance_m = 5.0;
  Polygon boundary;
  int detection_dof = 4;         ///< chi-squared nu of the ROC
  double detection_prior = 0.5;  ///< prior of the information measure
  /** Planner name (makePlanner) used for Solution::kUuv; YAML key `mission.policy` (the key keeps
   *  its name so that existing trials files stay valid). */
  std::string planner = "stationary";
  /** The `planner:` section (defaults = Table 5.1), parsed once by the loader; the planner
   *  applies the mission's speed, prior and dof to it (plannerConfigForMission). */
  CollaborativeQLearningConfig planner_config;
  void validate() const;
};

/** Thesis reference values for a trial (NaN when not given). */
struct ThesisReference {
  double lbl_rmse_m = std::numeric_limits<double>::quiet_NaN();
  double uuv_rmse_m = std::numeric_limits<double>::quiet_NaN();
  double one_way_snr_6km_db = std::numeric_limits<double>::quiet_NaN();
};

/** One trial as defined in the YAML file (before choosing the solution). */
struct TrialSpec {
  int id = -1;
  std::string trajectory_name, configuration_name, environment_name;
  double target_speed_kn = 0.0, uuv_speed_kn = 0.0;
  ThesisReference thesis;
  TrackingMissionConfig base;  ///< fully resolved, solution not yet applied
  /** Mission config for one solution: LBL -> stationary beacons; UUV -> planner (stationary
   *  if uuv_speed_kn == 0, e.g. trials 0 and 19). */
  TrackingMissionConfig forSolution(Solution s) const;
};

/**
 * Where a world lies on the Earth (REP 105): ROS's `map` is ENU (x east, y north) with its
 * origin at (latitude_deg, longitude_deg, altitude_m); the world's own coordinates are the
 * frame `frame`, whose x axis points `x_bearing_deg` clockwise from north (90 = east: the
 * world is `map` itself), sharing map's origin and z.
 */
struct WorldDatum {
  double latitude_deg = 0.0;    ///< [deg] WGS 84, of the map origin
  double longitude_deg = 0.0;   ///< [deg] WGS 84, of the map origin
  double altitude_m = 0.0;      ///< [m] of the map origin
  std::string frame = "map";    ///< tf frame of the world's coordinates
  double x_bearing_deg = 90.0;  ///< [deg] compass bearing of the world's x axis
  /** [rad] yaw of the world frame in ENU map (REP 103, counter-clockwise from east). */
  double yawInMapRad() const;
  void validate(const std::string& where) const;  ///< @throws std::invalid_argument
};

/** A loaded trials file. */
struct TrialSet {
  std::string trials_file, world_file;
  WorldDatum datum;  ///< the world file's `datum:` (required)
  std::vector<TrialSpec> trials;
  const TrialSpec& byId(int id) const;  ///< @throws std::out_of_range naming the id
};

/**
 * Every field of a resolved mission as YAML text: the sections of a trial's `overrides`
 * (mission, acoustics, channel, tracker, pcrlb, planner), which a trials file's `overrides`
 * would read back to the same values, and a `trial` map (id, solution, description, speeds
 * [m/s], trajectory, sensor positions, boundary [m]) that the trial's table row decides. A
 * value that is unset (NaN) reads `none`; real numbers keep a decimal point. This is the
 * effective configuration a node publishes on the parameter server.
 */
std::string dumpMissionConfig(const TrackingMissionConfig& c);

/**
 * Load a trials file; its `world:` entry (path relative to the trials file) gives the world.
 * @throws std::invalid_argument (with file and field) on malformed YAML or bad values.
 */
TrialSet loadTrials(const std::string& trials_file);

}  // namespace tracking_planner

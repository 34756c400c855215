#pragma once
/**
 * @file param_loader.h
 * Parameter tree -> config for vehicle_sim_node. Starts from the struct defaults, overlays
 * the given keys, rejects unknown keys and validates, with the shared typed key reader
 * (vehicle_sims/param_source.h): every error is a std::invalid_argument whose message names
 * the parameter by its dotted path ("uuv.cruise_speed_mps: expected a finite number, got
 * 'fast'", "uuv: unknown key 'crusie_speed_mps'", "uuv.cruise_speed_mps must be > 0 (got -1)").
 */
#include <string>

#include <xmlrpcpp/XmlRpcValue.h>
#include <yaml-cpp/yaml.h>

#include "vehicle_sims/config.h"

namespace vehicle_sims {

/** Settings of one vehicle_sim_node. */
struct NodeConfig {
  VehicleConfig vehicle;
  double step_s = 0.1;            ///< [s] sim-time period of the stepping timer
  double publish_period_s = 0.0;  ///< [s] odom/tf period; 0 = every step
  double path_period_s = 1.0;     ///< [s] path sample period
  /// [s] period of the `path` message (the whole history, so its bag size grows with the
  /// square of the mission length when published often); it is also published at every
  /// waypoint reached, so the last message holds the whole path
  double path_publish_period_s = 10.0;
  int path_max_poses = 10000;    ///< oldest poses are dropped beyond this
  std::string frame_id = "map";  ///< world frame
  /// a restarted simulator (respawn) continues from the last pose it published under this
  /// master, instead of jumping back to initial_pose (the pose is kept in the parameter
  /// `<ns>/sim_resume`, removed on a clean exit)
  bool resume = true;
  /// lockstep with a mission (sim_clock_node's barrier): commands are taken only by service
  /// (set_waypoints, set_heading, apply_range_fix: synchronous, so the clock cannot pass a
  /// command's time before the model has it) and a mrobot_msgs/StepReport follows every step
  bool lockstep = false;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/**
 * Parse the private parameter namespace of the node (a map).
 * Required: `name`, `type`. See config/vehicles/uuv.yaml (and usv, uav, target) for all keys.
 * @throws std::invalid_argument naming the missing / mistyped / unknown / invalid parameter.
 */
NodeConfig parseNodeConfig(const YAML::Node& params);
/** The same, for the private namespace as the parameter server returns it (converted once). */
NodeConfig parseNodeConfig(const XmlRpc::XmlRpcValue& params);

}  // namespace vehicle_sims

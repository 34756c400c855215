#pragma once
/**
 * @file target_vehicle.h
 * The tracked target of thesis ch. 5: a planar vehicle on a scripted trajectory (constant
 * speed, heading changes when a coordinate passes a threshold, Table 5.3), on a waypoint
 * list, or stationary.
 */
#include <cstddef>

#include "vehicle_sims/unicycle.h"
#include "vehicle_sims/vehicle.h"

namespace vehicle_sims {

class TargetVehicle : public Vehicle {
 public:
  /** @throws std::invalid_argument if config or the initial pose are invalid. */
  TargetVehicle(std::string name, const TargetConfig& config, const Pose& initial);

  VehicleType type() const override { return VehicleType::Target; }
  /** Current mode (a waypoint list set at run time switches Scripted -> Waypoints). */
  TargetConfig::Mode mode() const { return mode_; }
  /** Number of scripted legs fired so far. */
  std::size_t legsFired() const { return next_leg_; }
  /** [m/s] current speed. */
  double speed() const { return speed_; }
  /** [rad] commanded heading. */
  double headingCommand() const { return heading_cmd_; }
  /** Planar distance. */
  double acceptanceDistance(const Pose& nav, const Waypoint& wp) const override;
  const TargetConfig& config() const { return cfg_; }

 protected:
  /**
   * Scripted mode: the step is split at the exact instant a leg's trigger is crossed
   * (linear interpolation inside the step), so the heading change happens at the
   * threshold (e.g. x = 4000 m) independently of dt.
   */
  void doStep(double dt_s) override;
  void checkWaypoint(const Waypoint& wp, const std::string& field) const override;
  void onPlanChanged() override;
  void onReset() override;

 private:
  bool triggered(const TargetLeg& leg, const Pose& p, double t) const;
  double triggerFraction(const TargetLeg& leg, const Pose& p0, const Pose& p1, double t0, double dt) const;
  void fireLeg();

  TargetConfig cfg_;
  UnicycleLimits limits_;
  TargetConfig::Mode mode_;
  std::size_t next_leg_ = 0;
  double heading_cmd_ = 0.0;
  double speed_ = 0.0;
  double script_time_s_ = 0.0;  ///< [s] since construction / reset (TimeAtLeast triggers)
};

}  // namespace vehicle_sims

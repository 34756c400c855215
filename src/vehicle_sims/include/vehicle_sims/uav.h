#pragma once
/**
 * @file uav.h
 * Quadrotor UAV: holonomic horizontal motion with speed and acceleration limits,
 * climb-rate-limited altitude, yaw turned (rate-limited) towards the direction of travel.
 */
#include "vehicle_sims/vehicle.h"

namespace vehicle_sims {

class Uav : public Vehicle {
 public:
  /** @throws std::invalid_argument if config or the initial pose are invalid. */
  Uav(std::string name, const UavConfig& config, const Pose& initial);

  VehicleType type() const override { return VehicleType::Uav; }
  /** [m/s] current horizontal speed. */
  double horizontalSpeed() const;
  const UavConfig& config() const { return cfg_; }

 protected:
  /**
   * Desired horizontal velocity: towards the waypoint at min(cruise or waypoint speed,
   * sqrt(2 a d), d / dt) so that the UAV brakes into each waypoint without overshoot; the
   * velocity vector changes by at most max_accel*dt per step. Without a waypoint it brakes
   * to a hover.
   */
  void doStep(double dt_s) override;
  void checkWaypoint(const Waypoint& wp, const std::string& field) const override;
  void checkPose(const Pose& pose) const override;
  void onReset() override;

 private:
  UavConfig cfg_;
  double vx_ = 0.0, vy_ = 0.0;
};

}  // namespace vehicle_sims

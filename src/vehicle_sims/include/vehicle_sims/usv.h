#pragma once
/**
 * @file usv.h
 * Planar USV: rate-limited unicycle at z = 0, driven by waypoints or by a direct
 * heading + speed command (the CNA planner of thesis ch. 3, Algorithm 1, steers by heading).
 */
#include "vehicle_sims/unicycle.h"
#include "vehicle_sims/vehicle.h"

namespace vehicle_sims {

class Usv : public Vehicle {
 public:
  /** What the USV currently obeys. */
  enum class Mode { Idle, Waypoints, Heading };

  /** @throws std::invalid_argument if config or the initial pose are invalid. */
  Usv(std::string name, const UsvConfig& config, const Pose& initial);

  VehicleType type() const override { return VehicleType::Usv; }

  /**
   * Steer to `heading_rad` (ENU, from +x CCW) at `speed_mps` (clamped to the max speed),
   * turn-rate limited, until the next command or waypoint list. Clears the waypoint plan.
   * @throws std::invalid_argument if heading is not finite or speed is negative/not finite.
   */
  void setHeadingCommand(double heading_rad, double speed_mps);
  /** Current mode. */
  Mode mode() const { return mode_; }
  /** [rad] commanded heading (Heading mode). */
  double headingCommand() const { return heading_cmd_; }
  /** [m/s] commanded speed (Heading mode). */
  double speedCommand() const { return speed_cmd_; }
  /** [m/s] current surge speed. */
  double speed() const { return speed_; }
  /** Planar distance (the USV stays at z = 0). */
  double acceptanceDistance(const Pose& nav, const Waypoint& wp) const override;
  const UsvConfig& config() const { return cfg_; }

 protected:
  void doStep(double dt_s) override;
  void onPlanChanged() override;
  void onReset() override;

 private:
  UsvConfig cfg_;
  UnicycleLimits limits_;
  Mode mode_ = Mode::Idle;
  double heading_cmd_ = 0.0;
  double speed_cmd_ = 0.0;
  double speed_ = 0.0;
};

}  // namespace vehicle_sims

#pragma once
/**
 * @file world.h
 * Lockstep batch harness: N vehicles stepped together without ROS (studies, benchmark,
 * tracking_planner's batch runner), plus the config -> vehicle factory.
 */
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vehicle_sims/config.h"
#include "vehicle_sims/target_vehicle.h"
#include "vehicle_sims/uav.h"
#include "vehicle_sims/usv.h"
#include "vehicle_sims/uuv.h"
#include "vehicle_sims/vehicle.h"

namespace vehicle_sims {

/**
 * Build the vehicle described by `config` (validated first). A UUV's dead-reckoning
 * generator is std::mt19937_64(config.seed).
 * @throws std::invalid_argument naming the bad field.
 */
std::unique_ptr<Vehicle> makeVehicle(const VehicleConfig& config);

class World {
 public:
  /** Take ownership of `v`. @throws std::invalid_argument if null or its name is taken. */
  Vehicle& add(std::unique_ptr<Vehicle> v);
  /** makeVehicle(config) and add it. */
  Vehicle& add(const VehicleConfig& config);

  /** @throws std::out_of_range naming the unknown vehicle. */
  Vehicle& vehicle(const std::string& name);
  const Vehicle& vehicle(const std::string& name) const;
  /** nullptr if absent. */
  Vehicle* find(const std::string& name);
  /** The vehicle `name` as model T. @throws std::out_of_range if absent, std::invalid_argument if of another type. */
  template <class T>
  T& as(const std::string& name) {
    T* t = dynamic_cast<T*>(&vehicle(name));
    if (t == nullptr) throw std::invalid_argument("vehicle '" + name + "' is not of the requested model type");
    return *t;
  }

  std::size_t size() const { return vehicles_.size(); }
  const std::vector<std::unique_ptr<Vehicle>>& vehicles() const { return vehicles_; }

  /** Step every vehicle by dt_s (in insertion order) and advance time(). @throws std::invalid_argument for bad dt. */
  void step(double dt_s);
  /**
   * Step until `duration_s` more seconds have been simulated: floor(duration/dt) full steps
   * and one final shorter step for the remainder (> 1e-9 s).
   */
  void run(double duration_s, double dt_s);
  /** [s] time since construction. */
  double time() const { return time_s_; }

 private:
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  double time_s_ = 0.0;
};

}  // namespace vehicle_sims

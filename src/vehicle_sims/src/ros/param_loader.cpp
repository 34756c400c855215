#include "ros/param_loader.h"

#include "vehicle_sims/param_source.h"
#include "vehicle_sims/ros/param_tree.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include "vehicle_sims/angles.h"

namespace vehicle_sims {

namespace {

/** One map of the parameter tree (as YAML) and its dotted path, read with the shared typed
 *  key reader (vehicle_sims/param_source.h). */
class Node {
 public:
  Node(const YAML::Node& v, std::string path) : v_(v), path_(std::move(path)) {
    if (!v_.IsMap()) configError(where(), "expected a map, got " + describeYaml(v_));
  }
  bool has(const std::string& k) const { return static_cast<bool>(v_[k]); }
  const std::string& path() const { return path_; }
  void allowOnly(const std::set<std::string>& keys) const { checkKeys(v_, where(), keys); }
  void number(const std::string& k, double& out) const { readKey(v_, k, out, path_); }
  void integer(const std::string& k, int& out) const { readKey(v_, k, out, path_); }
  void boolean(const std::string& k, bool& out) const { readKey(v_, k, out, path_); }
  void string(const std::string& k, std::string& out) const { readKey(v_, k, out, path_); }
  void requiredNumber(const std::string& k, double& out) const { requireKey(v_, k, out, where()); }
  std::string requiredString(const std::string& k) const {
    std::string s;
    requireKey(v_, k, s, where());
    return s;
  }
  Node child(const std::string& k) const { return Node(v_[k], keyPath(path_, k)); }
  YAML::Node raw(const std::string& k) const { return v_[k]; }

 private:
  std::string where() const { return path_.empty() ? std::string("parameters") : path_; }
  const YAML::Node v_;
  std::string path_;
};

void parsePose(const Node& n, Pose& p) {
  n.allowOnly({"x", "y", "z", "yaw"});
  n.number("x", p.x);
  n.number("y", p.y);
  n.number("z", p.z);
  n.number("yaw", p.yaw);
}

void parseDr(const Node& n, DeadReckoningConfig& c) {
  n.allowOnly({"enabled", "drift_fraction", "direction_walk_rad_per_sqrt_m", "initial_sigma_m"});
  n.boolean("enabled", c.enabled);
  n.number("drift_fraction", c.drift_fraction);
  n.number("direction_walk_rad_per_sqrt_m", c.direction_walk_rad_per_sqrt_m);
  n.number("initial_sigma_m", c.initial_sigma_m);
}

void parseUuv(const Node& n, UuvConfig& c) {
  n.allowOnly({"cruise_speed_mps", "max_speed_mps", "min_speed_mps", "max_accel_mps2", "max_turn_rate_rad_s",
               "max_depth_rate_mps", "max_depth_m", "acceptance_radius_m", "dead_reckoning"});
  n.number("cruise_speed_mps", c.cruise_speed_mps);
  n.number("max_speed_mps", c.max_speed_mps);
  n.number("min_speed_mps", c.min_speed_mps);
  n.number("max_accel_mps2", c.max_accel_mps2);
  n.number("max_turn_rate_rad_s", c.max_turn_rate_rad_s);
  n.number("max_depth_rate_mps", c.max_depth_rate_mps);
  n.number("max_depth_m", c.max_depth_m);
  n.number("acceptance_radius_m", c.acceptance_radius_m);
  if (n.has("dead_reckoning")) parseDr(n.child("dead_reckoning"), c.dead_reckoning);
}

void parseUsv(const Node& n, UsvConfig& c) {
  n.allowOnly({"cruise_speed_mps", "max_speed_mps", "min_speed_mps", "max_accel_mps2", "max_turn_rate_rad_s",
               "acceptance_radius_m"});
  n.number("cruise_speed_mps", c.cruise_speed_mps);
  n.number("max_speed_mps", c.max_speed_mps);
  n.number("min_speed_mps", c.min_speed_mps);
  n.number("max_accel_mps2", c.max_accel_mps2);
  n.number("max_turn_rate_rad_s", c.max_turn_rate_rad_s);
  n.number("acceptance_radius_m", c.acceptance_radius_m);
}

void parseUav(const Node& n, UavConfig& c) {
  n.allowOnly({"cruise_speed_mps", "max_speed_mps", "max_accel_mps2", "max_climb_rate_mps", "max_yaw_rate_rad_s",
               "min_altitude_m", "max_altitude_m", "acceptance_radius_m"});
  n.number("cruise_speed_mps", c.cruise_speed_mps);
  n.number("max_speed_mps", c.max_speed_mps);
  n.number("max_accel_mps2", c.max_accel_mps2);
  n.number("max_climb_rate_mps", c.max_climb_rate_mps);
  n.number("max_yaw_rate_rad_s", c.max_yaw_rate_rad_s);
  n.number("min_altitude_m", c.min_altitude_m);
  n.number("max_altitude_m", c.max_altitude_m);
  n.number("acceptance_radius_m", c.acceptance_radius_m);
}

YAML::Node listAt(const Node& n, const std::string& k) {
  YAML::Node l = n.raw(k);
  if (!l.IsSequence()) configError(keyPath(n.path(), k), "expected a list, got " + describeYaml(l));
  return l;
}

TargetLeg parseLeg(const Node& n) {
  n.allowOnly(
      {"trigger", "value", "heading_rad", "heading_deg", "heading_change_rad", "heading_change_deg", "speed_mps"});
  TargetLeg leg;
  leg.trigger = targetTriggerFromString(n.requiredString("trigger"), keyPath(n.path(), "trigger"));
  n.requiredNumber("value", leg.value);
  int given = 0;
  double h = 0.0;
  if (n.has("heading_rad")) {
    n.number("heading_rad", h);
    leg.heading_rad = h;
    leg.relative = false;
    ++given;
  }
  if (n.has("heading_deg")) {
    n.number("heading_deg", h);
    leg.heading_rad = h * kPi / 180.0;
    leg.relative = false;
    ++given;
  }
  if (n.has("heading_change_rad")) {
    n.number("heading_change_rad", h);
    leg.heading_rad = h;
    leg.relative = true;
    ++given;
  }
  if (n.has("heading_change_deg")) {
    n.number("heading_change_deg", h);
    leg.heading_rad = h * kPi / 180.0;
    leg.relative = true;
    ++given;
  }
  if (given != 1)
    throw std::invalid_argument(
        n.path() + ": exactly one of heading_rad, heading_deg, heading_change_rad, heading_change_deg is required");
  n.number("speed_mps", leg.speed_mps);
  return leg;
}

Waypoint parseWaypoint(const Node& n, std::uint32_t index) {
  n.allowOnly({"x", "y", "z", "acceptance_radius_m", "speed_mps"});
  Waypoint w;
  w.index = index;
  n.requiredNumber("x", w.x);
  n.requiredNumber("y", w.y);
  n.number("z", w.z);
  n.number("acceptance_radius_m", w.acceptance_radius_m);
  n.number("speed_mps", w.speed_mps);
  return w;
}

void parseTarget(const Node& n, TargetConfig& c) {
  n.allowOnly({"mode", "speed_mps", "speed_kn", "max_turn_rate_rad_s", "acceptance_radius_m", "legs", "waypoints"});
  std::string mode;
  n.string("mode", mode);
  if (!mode.empty()) c.mode = targetModeFromString(mode, keyPath(n.path(), "mode"));
  if (n.has("speed_mps") && n.has("speed_kn"))
    throw std::invalid_argument(n.path() + ": give speed_mps or speed_kn, not both");
  n.number("speed_mps", c.speed_mps);
  if (n.has("speed_kn")) {
    double kn = 0.0;
    n.number("speed_kn", kn);
    c.speed_mps = kn * 0.5144;  // 1 kn = 0.5144 m/s
  }
  n.number("max_turn_rate_rad_s", c.max_turn_rate_rad_s);
  n.number("acceptance_radius_m", c.acceptance_radius_m);
  if (n.has("legs")) {
    const YAML::Node l = listAt(n, "legs");
    c.legs.clear();
    for (std::size_t i = 0; i < l.size(); ++i)
      c.legs.push_back(parseLeg(Node(l[i], keyPath(n.path(), "legs[" + std::to_string(i) + "]"))));
  }
  if (n.has("waypoints")) {
    const YAML::Node l = listAt(n, "waypoints");
    c.waypoints.clear();
    for (std::size_t i = 0; i < l.size(); ++i)
      c.waypoints.push_back(parseWaypoint(Node(l[i], keyPath(n.path(), "waypoints[" + std::to_string(i) + "]")),
                                          static_cast<std::uint32_t>(i)));
  }
}

}  // namespace

void NodeConfig::validate() const {
  vehicle.validate();
  requirePositive(step_s, "step_s");
  requireNonNegative(publish_period_s, "publish_period_s");
  requirePositive(path_period_s, "path_period_s");
  requirePositive(path_publish_period_s, "path_publish_period_s");
  if (path_max_poses < 1)
    throw std::invalid_argument("path_max_poses must be >= 1 (got " + std::to_string(path_max_poses) + ")");
  if (frame_id.empty()) throw std::invalid_argument("frame_id must not be empty");
}

NodeConfig parseNodeConfig(const XmlRpc::XmlRpcValue& params) { return parseNodeConfig(toYaml(params)); }

NodeConfig parseNodeConfig(const YAML::Node& params) {
  Node root(params, "");
  root.allowOnly({"name", "type", "initial_pose", "seed", "step_s", "publish_period_s", "path_period_s",
                  "path_publish_period_s", "path_max_poses", "frame_id", "resume", "lockstep", "uuv", "usv", "uav",
                  "target"});
  NodeConfig c;
  c.vehicle.name = root.requiredString("name");
  c.vehicle.type = vehicleTypeFromString(root.requiredString("type"));
  if (root.has("initial_pose")) parsePose(root.child("initial_pose"), c.vehicle.initial_pose);
  int seed = 1;
  root.integer("seed", seed);
  if (seed < 0) throw std::invalid_argument("seed must be >= 0 (got " + std::to_string(seed) + ")");
  c.vehicle.seed = static_cast<std::uint64_t>(seed);
  root.number("step_s", c.step_s);
  root.number("publish_period_s", c.publish_period_s);
  root.number("path_period_s", c.path_period_s);
  root.number("path_publish_period_s", c.path_publish_period_s);
  root.integer("path_max_poses", c.path_max_poses);
  root.string("frame_id", c.frame_id);
  root.boolean("resume", c.resume);
  root.boolean("lockstep", c.lockstep);
  if (root.has("uuv")) parseUuv(root.child("uuv"), c.vehicle.uuv);
  if (root.has("usv")) parseUsv(root.child("usv"), c.vehicle.usv);
  if (root.has("uav")) parseUav(root.child("uav"), c.vehicle.uav);
  if (root.has("target")) parseTarget(root.child("target"), c.vehicle.target);
  c.validate();
  return c;
}

}  // namespace vehicle_sims

#include "ros/param_loader.h"

#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include "vehicle_sims/angles.h"

namespace vehicle_sims {

namespace {

using XmlRpc::XmlRpcValue;

std::string typeName(const XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpcValue::TypeBoolean:
      return "a bool";
    case XmlRpcValue::TypeInt:
      return "an int";
    case XmlRpcValue::TypeDouble:
      return "a double";
    case XmlRpcValue::TypeString:
      return "a string";
    case XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpcValue::TypeStruct:
      return "a dictionary";
    default:
      return "an unsupported value";
  }
}

std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/** Mutable-copy wrapper: XmlRpcValue's accessors are non-const. */
class Node {
 public:
  Node(const XmlRpcValue& v, std::string path) : v_(v), path_(std::move(path)) {  // XmlRpcValue has no move
    if (v_.getType() != XmlRpcValue::TypeStruct)
      throw std::invalid_argument((path_.empty() ? std::string("parameters") : path_) +
                                  ": expected a dictionary, got " + typeName(v_));
  }
  bool has(const std::string& k) { return v_.hasMember(k); }
  const std::string& path() const { return path_; }

  void allowOnly(const std::set<std::string>& keys) {
    for (auto it = v_.begin(); it != v_.end(); ++it)
      if (keys.count(it->first) == 0) throw std::invalid_argument(join(path_, it->first) + ": unknown parameter");
  }

  void number(const std::string& k, double& out) {
    if (!has(k)) return;
    XmlRpcValue& x = v_[k];
    if (x.getType() == XmlRpcValue::TypeDouble)
      out = static_cast<double>(x);
    else if (x.getType() == XmlRpcValue::TypeInt)
      out = static_cast<int>(x);
    else
      throw std::invalid_argument(join(path_, k) + ": expected a number, got " + typeName(x));
    if (!std::isfinite(out)) throw std::invalid_argument(join(path_, k) + " must be finite");
  }
  void integer(const std::string& k, int& out) {
    if (!has(k)) return;
    XmlRpcValue& x = v_[k];
    if (x.getType() != XmlRpcValue::TypeInt)
      throw std::invalid_argument(join(path_, k) + ": expected an int, got " + typeName(x));
    out = static_cast<int>(x);
  }
  void boolean(const std::string& k, bool& out) {
    if (!has(k)) return;
    XmlRpcValue& x = v_[k];
    if (x.getType() != XmlRpcValue::TypeBoolean)
      throw std::invalid_argument(join(path_, k) + ": expected true/false, got " + typeName(x));
    out = static_cast<bool>(x);
  }
  void string(const std::string& k, std::string& out) {
    if (!has(k)) return;
    XmlRpcValue& x = v_[k];
    if (x.getType() != XmlRpcValue::TypeString)
      throw std::invalid_argument(join(path_, k) + ": expected a string, got " + typeName(x));
    out = static_cast<std::string>(x);
  }
  std::string requiredString(const std::string& k) {
    if (!has(k)) throw std::invalid_argument(join(path_, k) + ": required parameter is missing");
    std::string s;
    string(k, s);
    return s;
  }
  Node child(const std::string& k) { return Node(v_[k], join(path_, k)); }
  XmlRpcValue& raw(const std::string& k) { return v_[k]; }

 private:
  XmlRpcValue v_;
  std::string path_;
};

void parsePose(Node n, Pose& p) {
  n.allowOnly({"x", "y", "z", "yaw"});
  n.number("x", p.x);
  n.number("y", p.y);
  n.number("z", p.z);
  n.number("yaw", p.yaw);
}

void parseDr(Node n, DeadReckoningConfig& c) {
  n.allowOnly({"enabled", "drift_fraction", "direction_walk_rad_per_sqrt_m", "initial_sigma_m"});
  n.boolean("enabled", c.enabled);
  n.number("drift_fraction", c.drift_fraction);
  n.number("direction_walk_rad_per_sqrt_m", c.direction_walk_rad_per_sqrt_m);
  n.number("initial_sigma_m", c.initial_sigma_m);
}

void parseUuv(Node n, UuvConfig& c) {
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

void parseUsv(Node n, UsvConfig& c) {
  n.allowOnly({"cruise_speed_mps", "max_speed_mps", "min_speed_mps", "max_accel_mps2", "max_turn_rate_rad_s",
               "acceptance_radius_m"});
  n.number("cruise_speed_mps", c.cruise_speed_mps);
  n.number("max_speed_mps", c.max_speed_mps);
  n.number("min_speed_mps", c.min_speed_mps);
  n.number("max_accel_mps2", c.max_accel_mps2);
  n.number("max_turn_rate_rad_s", c.max_turn_rate_rad_s);
  n.number("acceptance_radius_m", c.acceptance_radius_m);
}

void parseUav(Node n, UavConfig& c) {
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

XmlRpcValue& listAt(Node& n, const std::string& k) {
  XmlRpcValue& l = n.raw(k);
  if (l.getType() != XmlRpcValue::TypeArray)
    throw std::invalid_argument(join(n.path(), k) + ": expected a list, got " + typeName(l));
  return l;
}

TargetLeg parseLeg(Node n) {
  n.allowOnly(
      {"trigger", "value", "heading_rad", "heading_deg", "heading_change_rad", "heading_change_deg", "speed_mps"});
  TargetLeg leg;
  leg.trigger = targetTriggerFromString(n.requiredString("trigger"), join(n.path(), "trigger"));
  if (!n.has("value")) throw std::invalid_argument(join(n.path(), "value") + ": required parameter is missing");
  n.number("value", leg.value);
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

Waypoint parseWaypoint(Node n, std::uint32_t index) {
  n.allowOnly({"x", "y", "z", "acceptance_radius_m", "speed_mps"});
  Waypoint w;
  w.index = index;
  if (!n.has("x")) throw std::invalid_argument(join(n.path(), "x") + ": required parameter is missing");
  if (!n.has("y")) throw std::invalid_argument(join(n.path(), "y") + ": required parameter is missing");
  n.number("x", w.x);
  n.number("y", w.y);
  n.number("z", w.z);
  n.number("acceptance_radius_m", w.acceptance_radius_m);
  n.number("speed_mps", w.speed_mps);
  return w;
}

void parseTarget(Node n, TargetConfig& c) {
  n.allowOnly({"mode", "speed_mps", "speed_kn", "max_turn_rate_rad_s", "acceptance_radius_m", "legs", "waypoints"});
  std::string mode;
  n.string("mode", mode);
  if (!mode.empty()) c.mode = targetModeFromString(mode, join(n.path(), "mode"));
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
    XmlRpcValue& l = listAt(n, "legs");
    c.legs.clear();
    for (int i = 0; i < l.size(); ++i)
      c.legs.push_back(parseLeg(Node(l[i], join(n.path(), "legs[" + std::to_string(i) + "]"))));
  }
  if (n.has("waypoints")) {
    XmlRpcValue& l = listAt(n, "waypoints");
    c.waypoints.clear();
    for (int i = 0; i < l.size(); ++i)
      c.waypoints.push_back(parseWaypoint(Node(l[i], join(n.path(), "waypoints[" + std::to_string(i) + "]")),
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

NodeConfig parseNodeConfig(const XmlRpc::XmlRpcValue& params) {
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

#include "mrobot/survey_config.h"

#include <stdexcept>

namespace mrobot {

namespace {

Vec2 vec2(const ParamSource& p, const std::string& key, const Vec2& def) {
  std::vector<double> v;
  if (!p.get(key, &v)) return def;
  if (v.size() != 2)
    vehicle_sims::configError(p.where(key), "expected a list [x, y], got " + std::to_string(v.size()) + " numbers");
  return Vec2(v[0], v[1]);
}

Vec3 vec3(const ParamSource& p, const std::string& key, const Vec3& def) {
  std::vector<double> v;
  if (!p.get(key, &v)) return def;
  if (v.size() != 3)
    vehicle_sims::configError(p.where(key), "expected a list [x, y, z], got " + std::to_string(v.size()) + " numbers");
  return Vec3(v[0], v[1], v[2]);
}

}  // namespace

// One flat table of parameter reads, one line per field, in the order of the YAML file: long, not complex.
// NOLINTNEXTLINE(readability-function-size)
SurveyMissionConfig loadSurveyMissionConfig(const ParamSource& p) {
  SurveyMissionConfig c;
  p.get("target.reported.x", &c.reported_position.x());
  p.get("target.reported.y", &c.reported_position.y());
  p.get("target.reported.length_m", &c.reported_length_m);
  p.get("target.reported.width_m", &c.reported_width_m);
  p.get("target.reported.height_m", &c.reported_height_m);
  p.get("target.reported.draft_m", &c.reported_draft_m);
  p.get("target.reported.uncertainty_m", &c.report_uncertainty_m);
  p.get("target.max_footprint_offset_m", &c.max_footprint_offset_m);

  auto& e = c.environment;
  p.get("environment.name", &e.name);
  p.get("environment.bounded", &e.bounded);
  e.centre = vec2(p, "environment.centre", e.centre);
  p.get("environment.tank_radius_m", &e.tank_radius_m);
  p.get("environment.water_depth_m", &e.water_depth_m);
  p.get("environment.wall_margin_m", &e.wall_margin_m);
  p.get("environment.datum.latitude_deg", &e.datum_latitude_deg);
  p.get("environment.datum.longitude_deg", &e.datum_longitude_deg);

  c.camera = loadCameraModel(p);
  p.get("initial_survey.altitude_m", &c.initial_survey_altitude_m);
  p.get("initial_survey.acceptance_diameter_m", &c.initial_acceptance_diameter_m);

  auto& u = c.uav;
  p.get("uav_spiral.top_altitude_m", &u.top_altitude_m);
  p.get("uav_spiral.layer_step_m", &u.layer_step_m);
  p.get("uav_spiral.layers", &u.layers);
  p.get("uav_spiral.waypoints_per_layer", &u.waypoints_per_layer);
  p.get("uav_spiral.fov_fill", &u.fov_fill);
  p.get("uav_spiral.min_wall_offset_m", &u.min_wall_offset_m);
  p.get("uav_spiral.max_wall_offset_m", &u.max_wall_offset_m);
  p.get("uav_spiral.standoff_m", &u.standoff_m);
  p.get("uav_spiral.acceptance_diameter_m", &u.acceptance_diameter_m);
  p.get("uav_spiral.speed_mps", &u.speed_mps);

  auto& b = c.uuv;
  p.get("uuv_boustrophedon.swath_width_m", &b.swath_width_m);
  p.get("uuv_boustrophedon.overlap_pct", &b.overlap_pct);
  p.get("uuv_boustrophedon.depth_clearance_m", &b.depth_clearance_m);
  p.get("uuv_boustrophedon.run_in_m", &b.run_in_m);
  p.get("uuv_boustrophedon.acceptance_diameter_m", &b.acceptance_diameter_m);
  p.get("uuv_boustrophedon.speed_mps", &b.speed_mps);

  auto& n = c.cna;
  p.get("cna.period_s", &n.period_s);
  p.get("cna.speed_mps", &n.speed_mps);
  p.get("cna.max_turn_rate_rad_s", &n.max_turn_rate_rad_s);
  p.get("cna.num_headings", &n.num_headings);
  p.get("cna.error_model", &n.error_model);
  p.get("cna.alpha_m2_per_s", &n.alpha_m2_per_s);
  p.get("cna.range_sigma_m", &n.range_sigma_m);
  p.get("cna.acoustic_range_m", &n.acoustic_range_m);
  p.get("cna.initial_error_m", &n.initial_error_m);
  p.get("cna.min_dist_m", &n.min_dist_m);
  p.get("cna.max_dist_m", &n.max_dist_m);
  p.get("cna.min_standoff_m", &n.min_standoff_m);
  p.get("cna.comms_range_m", &n.comms_range_m);
  n.command_ship = vec2(p, "cna.command_ship", n.command_ship);
  p.get("cna.cumulative_penalties", &n.cumulative_penalties);
  p.get("cna.hard_constraints", &n.hard_constraints);
  p.get("cna.lookahead", &n.lookahead);
  p.get("cna.path_samples", &n.path_samples);
  p.get("cna.vehicle_turn_rate_rad_s", &n.vehicle_turn_rate_rad_s);
  p.get("cna.constraint_margin_m", &n.constraint_margin_m);
  p.get("cna.planner", &n.planner);
  p.get("cna.horizon_steps", &n.horizon_steps);
  p.get("cna.horizon_branch", &n.horizon_branch);
  p.get("cna.fix_probability", &n.fix_probability);
  p.get("uuv_route_speed_mps", &c.uuv_route_speed_mps);

  std::string mode = toString(c.usv_mode);
  p.get("usv_mode", &mode);
  c.usv_mode = usvModeFromString(mode);
  p.get("circle.radius_m", &c.circle_radius_m);
  p.get("circle.gain", &c.circle_gain);
  p.get("circle.period_s", &c.circle_period_s);
  if (p.has("station")) c.station = vec2(p, "station", Vec2::Zero());
  p.get("range_period_s", &c.range_period_s);
  c.rendezvous_uav = vec3(p, "rendezvous.uav", c.rendezvous_uav);
  c.rendezvous_usv = vec3(p, "rendezvous.usv", c.rendezvous_usv);
  c.rendezvous_uuv = vec3(p, "rendezvous.uuv", c.rendezvous_uuv);
  p.get("rendezvous.acceptance_diameter_m", &c.rendezvous_acceptance_diameter_m);
  p.get("usv_acceptance_diameter_m", &c.usv_acceptance_diameter_m);
  p.get("resend_period_s", &c.resend_period_s);
  p.get("usv_steer_period_s", &c.usv_steer_period_s);
  p.get("usv_switch_heading_rad", &c.usv_switch_heading_rad);
  c.validate();
  return c;
}

BatchVehicle loadBatchVehicle(const ParamSource& p, const std::string& type) {
  BatchVehicle v;
  p.get("initial_pose.x", &v.start.x());
  p.get("initial_pose.y", &v.start.y());
  p.get("initial_pose.z", &v.start.z());
  p.get("initial_pose.yaw", &v.yaw_rad);
  p.get(type + ".cruise_speed_mps", &v.cruise_speed_mps);
  p.get(type + ".max_turn_rate_rad_s", &v.max_turn_rate_rad_s);
  p.get(type + ".dead_reckoning.drift_fraction", &v.drift_fraction);
  p.get(type + ".dead_reckoning.direction_walk_rad_per_sqrt_m", &v.direction_walk);
  // (the reader refuses NaN and inf: what is left to check are the signs)
  if (!(v.cruise_speed_mps > 0.0)) vehicle_sims::configError(p.where(type + ".cruise_speed_mps"), "must be > 0");
  if (!(v.max_turn_rate_rad_s > 0.0)) vehicle_sims::configError(p.where(type + ".max_turn_rate_rad_s"), "must be > 0");
  if (!(v.drift_fraction >= 0.0))
    vehicle_sims::configError(p.where(type + ".dead_reckoning.drift_fraction"), "must be >= 0");
  if (!(v.direction_walk >= 0.0))
    vehicle_sims::configError(p.where(type + ".dead_reckoning.direction_walk_rad_per_sqrt_m"), "must be >= 0");
  return v;
}

}  // namespace mrobot

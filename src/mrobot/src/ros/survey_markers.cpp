#include "mrobot/ros/survey_markers.h"

#include <cmath>

#include "mrobot/ros/conversions.h"

namespace mrobot {

namespace {

void rgba(visualization_msgs::Marker* m, float r, float g, float b, float a = 1.0f) {
  m->color.r = r;
  m->color.g = g;
  m->color.b = b;
  m->color.a = a;
}

visualization_msgs::Marker circle(const std::string& ns, int id, const Vec2& c, double radius, double z,
                                  const ros::Time& stamp, float r, float g, float b) {
  auto m = makeMarker(ns, id, visualization_msgs::Marker::LINE_STRIP, stamp);
  m.scale.x = std::max(0.03, radius * 0.01);
  rgba(&m, r, g, b, 0.8f);
  for (int k = 0; k <= 72; ++k) {
    const double a = 2.0 * kPi * k / 72.0;
    geometry_msgs::Point p;
    p.x = c.x() + radius * std::cos(a);
    p.y = c.y() + radius * std::sin(a);
    p.z = z;
    m.points.push_back(p);
  }
  return m;
}

/** Rounded rectangle at distance d around a footprint (the stand-off boundary). */
visualization_msgs::Marker offsetFootprint(const std::string& ns, int id, const Footprint& fp, double d,
                                           const ros::Time& stamp) {
  auto m = makeMarker(ns, id, visualization_msgs::Marker::LINE_STRIP, stamp);
  m.scale.x = 0.04;
  rgba(&m, 1.0f, 0.5f, 0.0f, 0.9f);
  const double a = 0.5 * fp.length(), b = 0.5 * fp.width();
  const Vec2 corners[4] = {{a, b}, {-a, b}, {-a, -b}, {a, -b}};
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k <= 9; ++k) {
      const double ang = kPi / 2.0 * c + kPi / 2.0 * k / 9.0;
      const Vec2 q = fp.toMap(corners[c] + d * Vec2(std::cos(ang), std::sin(ang)));
      geometry_msgs::Point p;
      p.x = q.x();
      p.y = q.y();
      m.points.push_back(p);
    }
  }
  m.points.push_back(m.points.front());
  return m;
}

// Target: the measured footprint's box and its stand-off, else the reported circle.
void appendTargetMarkers(const TargetRegion& region, const MarkerInputs& in, const CnaConfig& cna,
                         const ros::Time& stamp, visualization_msgs::MarkerArray& arr) {
  if (region.has_footprint) {
    auto t = makeMarker("target", 0, visualization_msgs::Marker::CUBE, stamp);
    const Footprint& fp = region.footprint;
    t.pose.position.x = fp.centre().x();
    t.pose.position.y = fp.centre().y();
    t.pose.position.z = 0.5 * (in.target_height_m - in.target_draft_m);
    t.pose.orientation = quatFromYaw(fp.yaw());
    t.scale.x = fp.length();
    t.scale.y = fp.width();
    t.scale.z = in.target_height_m + in.target_draft_m;
    rgba(&t, 0.8f, 0.8f, 0.75f, 0.9f);
    arr.markers.push_back(t);
    arr.markers.push_back(offsetFootprint("cna_standoff", 0, fp, cna.min_standoff_m, stamp));
  } else {
    arr.markers.push_back(circle("target_reported", 0, region.centre, region.radius_m, 0.0, stamp, 0.8f, 0.8f, 0.8f));
    arr.markers.push_back(
        circle("cna_standoff", 0, region.centre, region.radius_m + cna.min_standoff_m, 0.0, stamp, 1.0f, 0.5f, 0.0f));
  }
}

void appendVehicleMarkers(const MarkerInputs& in, const CnaConfig& cna, const ros::Time& stamp,
                          visualization_msgs::MarkerArray& arr) {
  // Vehicles and the CNA's distance constraints around the team-mates.
  const struct {
    const char* name;
    const std::optional<Pose3>& pose;
    float r, g, b;
  } vs[] = {{"uav", in.uav, 0.9f, 0.1f, 0.1f}, {"usv", in.usv, 0.1f, 0.3f, 1.0f}, {"uuv", in.uuv, 1.0f, 0.9f, 0.1f}};
  int id = 0;
  for (const auto& v : vs) {
    if (!v.pose) continue;
    auto s = makeMarker("vehicles", id, visualization_msgs::Marker::ARROW, stamp);
    s.pose.position.x = v.pose->position.x();
    s.pose.position.y = v.pose->position.y();
    s.pose.position.z = v.pose->position.z();
    s.pose.orientation = quatFromYaw(v.pose->yaw_rad);
    s.scale.x = 0.8;
    s.scale.y = s.scale.z = 0.25;
    rgba(&s, v.r, v.g, v.b);
    arr.markers.push_back(s);
    auto txt = makeMarker("labels", id, visualization_msgs::Marker::TEXT_VIEW_FACING, stamp);
    txt.pose.position = s.pose.position;
    txt.pose.position.z += 0.6;
    txt.scale.z = 0.4;
    txt.text = v.name;
    arr.markers.push_back(txt);
    if (std::string(v.name) != "usv") {
      arr.markers.push_back(
          circle("cna_min_dist", id, v.pose->position.head<2>(), cna.min_dist_m, 0.0, stamp, 1.0f, 0.0f, 0.0f));
      arr.markers.push_back(
          circle("cna_max_dist", id, v.pose->position.head<2>(), cna.max_dist_m, 0.0, stamp, 0.0f, 0.8f, 0.0f));
    }
    ++id;
  }
}

void appendCnaOptionMarkers(const SurveyMission& mission, const MarkerInputs& in, const ros::Time& stamp,
                            visualization_msgs::MarkerArray& arr) {
  // Heading options of the last CNA step (green: chosen, grey: feasible, red: infeasible).
  const auto& opts = mission.lastCnaOptions();
  if (!opts.empty() && in.usv) {
    const HeadingOption& best = CnaPlanner::choose(opts);
    auto lines = makeMarker("cna_options", 0, visualization_msgs::Marker::LINE_LIST, stamp);
    lines.scale.x = 0.03;
    for (const auto& o : opts) {
      geometry_msgs::Point a, b;
      a.x = in.usv->position.x();
      a.y = in.usv->position.y();
      b.x = o.position.x();
      b.y = o.position.y();
      std_msgs::ColorRGBA c;
      c.a = 1.0f;
      if (&o == &best)
        c.g = 1.0f;
      else if (o.feasible)
        c.r = c.g = c.b = 0.6f;
      else
        c.r = 1.0f;
      lines.points.push_back(a);
      lines.points.push_back(b);
      lines.colors.push_back(c);
      lines.colors.push_back(c);
    }
    arr.markers.push_back(lines);
  }
}

}  // namespace

visualization_msgs::MarkerArray makeSurveyMarkers(const SurveyMission& mission, const MarkerInputs& in,
                                                  const ros::Time& stamp) {
  visualization_msgs::MarkerArray arr;
  const auto& cfg = mission.config();
  const auto& cna = cfg.cna;
  const TargetRegion region = mission.targetRegion();
  appendTargetMarkers(region, in, cna, stamp, arr);
  appendVehicleMarkers(in, cna, stamp, arr);
  arr.markers.push_back(
      circle("cna_comms_range", 0, cna.command_ship, cna.comms_range_m, 0.0, stamp, 0.6f, 0.0f, 0.8f));
  auto ship = makeMarker("command_ship", 0, visualization_msgs::Marker::CYLINDER, stamp);
  ship.pose.position.x = cna.command_ship.x();
  ship.pose.position.y = cna.command_ship.y();
  ship.scale.x = ship.scale.y = 0.6;
  ship.scale.z = 0.3;
  rgba(&ship, 0.6f, 0.0f, 0.8f);
  arr.markers.push_back(ship);
  if (cfg.environment.bounded)
    arr.markers.push_back(
        circle("tank_wall", 0, cfg.environment.centre, cfg.environment.tank_radius_m, 0.0, stamp, 0.5f, 0.5f, 0.5f));
  // The UUV's error bound as mRobot models it: a 2-sigma circle around its reported position
  // (the CNA error model; the acoustic-range circle around the USV next to it).
  const double sigma = mission.cna().modelledError("uuv");
  if (in.uuv && sigma > 0.0)
    arr.markers.push_back(circle("uuv_error_bound", 0, in.uuv->position.head<2>(), 2.0 * sigma, in.uuv->position.z(),
                                 stamp, 1.0f, 0.5f, 0.0f));
  if (in.usv)
    arr.markers.push_back(circle("cna_acoustic_range", 0, in.usv->position.head<2>(), cna.acoustic_range_m, 0.0, stamp,
                                 0.0f, 0.6f, 1.0f));
  appendCnaOptionMarkers(mission, in, stamp, arr);
  return arr;
}

}  // namespace mrobot

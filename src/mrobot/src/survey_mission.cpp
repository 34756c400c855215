#include "mrobot/survey_mission.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrobot {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const WaypointList kEmpty;

void requireFiniteVec(const Vec3& v, const std::string& name) {
  if (!v.allFinite()) throw std::invalid_argument(name + " must be finite");
}
}  // namespace

UsvMode usvModeFromString(const std::string& s) {
  if (s == "adaptive") return UsvMode::kAdaptive;
  if (s == "station") return UsvMode::kStation;
  if (s == "circle") return UsvMode::kCircle;
  if (s == "none") return UsvMode::kNone;
  throw std::invalid_argument("usv_mode: unknown mode '" + s + "' (adaptive | station | circle | none)");
}

std::string toString(UsvMode m) {
  switch (m) {
    case UsvMode::kAdaptive:
      return "adaptive";
    case UsvMode::kStation:
      return "station";
    case UsvMode::kCircle:
      return "circle";
    case UsvMode::kNone:
      return "none";
  }
  return "?";
}

std::string toString(SurveyState s) {
  switch (s) {
    case SurveyState::kWaitForTeam:
      return "WAIT_FOR_TEAM";
    case SurveyState::kUavInitialSurvey:
      return "UAV_INITIAL_SURVEY";
    case SurveyState::kFootprint:
      return "FOOTPRINT";
    case SurveyState::kSurvey:
      return "SURVEY";
    case SurveyState::kRendezvous:
      return "RENDEZVOUS";
    case SurveyState::kComplete:
      return "COMPLETE";
  }
  return "?";
}

void SurveyMissionConfig::validate() const {
  if (!reported_position.allFinite()) throw std::invalid_argument("target.reported_position must be finite");
  const Footprint reported = Footprint::fromPose(reported_position, 0.0, reported_length_m, reported_width_m);
  if (!(reported_height_m > 0.0)) throw std::invalid_argument("target.height_m must be > 0");
  if (!(reported_draft_m >= 0.0)) throw std::invalid_argument("target.draft_m must be >= 0");
  if (!(report_uncertainty_m >= 0.0)) throw std::invalid_argument("target.report_uncertainty_m must be >= 0");
  if (!(max_footprint_offset_m > 0.0)) throw std::invalid_argument("target.max_footprint_offset_m must be > 0");
  environment.validate();
  environment.checkTargetFits(reported, reported_draft_m);
  camera.validate();
  uav.validate();
  uuv.validate();
  cna.validate();
  if (!(initial_survey_altitude_m >= 0.0)) throw std::invalid_argument("initial_survey_altitude_m must be >= 0");
  if (!(initial_acceptance_diameter_m > 0.0)) throw std::invalid_argument("initial_acceptance_diameter_m must be > 0");
  if (!(circle_radius_m > 0.0)) throw std::invalid_argument("circle_radius_m must be > 0");
  if (!(circle_period_s > 0.0)) throw std::invalid_argument("circle_period_s must be > 0");
  if (!(uuv_route_speed_mps > 0.0)) throw std::invalid_argument("uuv_route_speed_mps must be > 0");
  if (!(range_period_s > 0.0)) throw std::invalid_argument("range_period_s must be > 0");
  if (!(rendezvous_acceptance_diameter_m > 0.0))
    throw std::invalid_argument("rendezvous_acceptance_diameter_m must be > 0");
  if (!(usv_acceptance_diameter_m > 0.0)) throw std::invalid_argument("usv_acceptance_diameter_m must be > 0");
  if (!(resend_period_s >= 0.0)) throw std::invalid_argument("resend_period_s must be >= 0");
  if (!(usv_steer_period_s > 0.0)) throw std::invalid_argument("usv_steer_period_s must be > 0");
  if (!(usv_switch_heading_rad > 0.0 && usv_switch_heading_rad <= kPi))
    throw std::invalid_argument("usv_switch_heading_rad must be in (0, pi]");
  requireFiniteVec(rendezvous_uav, "rendezvous.uav");
  requireFiniteVec(rendezvous_usv, "rendezvous.usv");
  requireFiniteVec(rendezvous_uuv, "rendezvous.uuv");
  if (!(rendezvous_uav.z() > 0.0)) throw std::invalid_argument("rendezvous.uav z (altitude) must be > 0");
  if (!(rendezvous_uuv.z() < 0.0) || -rendezvous_uuv.z() >= environment.water_depth_m)
    throw std::invalid_argument("rendezvous.uuv z must be < 0 and above the bottom");
  for (const auto& [n, p] : {std::pair<const char*, Vec3>{"rendezvous.usv", rendezvous_usv},
                             std::pair<const char*, Vec3>{"rendezvous.uuv", rendezvous_uuv}})
    if (environment.excess(p.head<2>()) > 0.0)
      throw std::invalid_argument(std::string(n) + " lies outside the usable area of '" + environment.name + "'");
  if (reported.distanceTo(rendezvous_usv.head<2>()) < cna.min_standoff_m)
    throw std::invalid_argument("rendezvous.usv is inside the target stand-off (cna.min_standoff_m)");
  if (station && !station->allFinite()) throw std::invalid_argument("station must be finite");
}

SurveyMission::SurveyMission(const SurveyMissionConfig& cfg) : cfg_(cfg), cna_(cfg.cna) {
  cfg_.validate();
  const double tan_h = cfg_.uav.fov_fill * std::tan(cfg_.camera.inscribedHalfFovRad());
  const double r = 0.5 * std::hypot(cfg_.reported_length_m, cfg_.reported_width_m) + cfg_.report_uncertainty_m;
  const double needed = cfg_.reported_height_m + std::max(r / tan_h, cfg_.uav.standoff_m);
  if (cfg_.initial_survey_altitude_m <= 0.0) {
    initial_alt_m_ = needed;
  } else if (cfg_.initial_survey_altitude_m < needed - 1e-9) {
    std::ostringstream os;
    os << "initial_survey_altitude_m " << cfg_.initial_survey_altitude_m << " m is too low: the camera needs " << needed
       << " m to see the reported target area";
    throw std::invalid_argument(os.str());
  } else {
    initial_alt_m_ = cfg_.initial_survey_altitude_m;
  }
  for (const char* v : {"uav", "usv", "uuv"}) tracks_[v].vehicle = v;
  t_start_ = t_footprint_ = t_uav_done_ = t_uuv_done_ = t_complete_ = kNaN;
}

SurveyMission::Track& SurveyMission::track(const std::string& v) {
  const auto it = tracks_.find(v);
  if (it == tracks_.end()) throw std::out_of_range("survey mission: unknown vehicle '" + v + "'");
  return it->second;
}
const SurveyMission::Track& SurveyMission::track(const std::string& v) const {
  const auto it = tracks_.find(v);
  if (it == tracks_.end()) throw std::out_of_range("survey mission: unknown vehicle '" + v + "'");
  return it->second;
}

void SurveyMission::setPlan(Track& tr, const std::string& phase, WaypointList plan) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    plan[i].vehicle = tr.vehicle;
    plan[i].index = static_cast<unsigned>(i);
  }
  tr.phase = phase;
  tr.plan = std::move(plan);
  tr.index = 0;
  tr.reached_flag = false;
  tr.resend = !tr.plan.empty();
}

void SurveyMission::dispatch(Track& tr, double t, MissionCommands* out) {
  if (tr.done()) return;
  out->waypoints.push_back(tr.plan[tr.index]);
  tr.last_sent_s = t;
  tr.resend = false;
}

bool SurveyMission::advance(Track& tr, double t, const VehicleObs& obs, MissionCommands* out) {
  if (tr.done()) return false;
  const Waypoint& wp = tr.plan[tr.index];
  const bool inside =
      obs.valid && obs.pose.position.allFinite() && (obs.pose.position - wp.position).norm() <= wp.acceptance_radius_m;
  if (!inside && !tr.reached_flag) return false;
  log_.push_back({tr.vehicle, tr.phase, wp.index, t});
  if (tr.phase != "station") ++acquired_;
  if (wp.photo) out->photos.push_back(wp);
  ++tr.index;
  tr.reached_flag = false;
  out->status_changed = true;
  dispatch(tr, t, out);
  return true;
}

void SurveyMission::notifyWaypointReached(const std::string& vehicle, unsigned index) {
  auto it = tracks_.find(vehicle);
  if (it == tracks_.end()) return;
  Track& tr = it->second;
  if (!tr.done() && tr.plan[tr.index].index == index) tr.reached_flag = true;
}

void SurveyMission::notifyRangeFix(bool delivered) { range_since_commit_ = range_since_commit_ || delivered; }

void SurveyMission::requestResend(const std::string& vehicle) {
  auto it = tracks_.find(vehicle);
  if (it != tracks_.end() && !it->second.done()) it->second.resend = true;
}

TargetRegion SurveyMission::targetRegion() const {
  TargetRegion r;
  if (footprint_) {
    r.has_footprint = true;
    r.footprint = *footprint_;
    r.centre = footprint_->centre();
    r.radius_m = footprint_->circumradius();
  } else {
    r.centre = cfg_.reported_position;
    r.radius_m = 0.5 * std::hypot(cfg_.reported_length_m, cfg_.reported_width_m) + cfg_.report_uncertainty_m;
  }
  return r;
}

bool SurveyMission::rangingActive() const {
  if (cfg_.usv_mode == UsvMode::kNone) return false;
  return state_ != SurveyState::kWaitForTeam && state_ != SurveyState::kComplete;
}

void SurveyMission::cnaSupport(double t, const TeamObs& obs, const TargetRegion& region, MissionCommands* out) {
  if (t + 1e-9 < next_cna_s_) return;
  std::vector<CnaTeammate> mates(2);
  mates[0].name = "uav";
  mates[0].position = obs.uav.pose.position;
  mates[1].name = "uuv";
  mates[1].position = obs.uuv.pose.position;
  mates[1].dead_reckoning = true;
  const double dt = t - cna_prev_t_;
  for (auto& m : mates) {
    const auto it = cna_prev_pos_.find(m.name);
    if (it != cna_prev_pos_.end() && dt > 1e-6) m.velocity = (m.position - it->second) / dt;
    cna_prev_pos_[m.name] = m.position;
  }
  cna_prev_t_ = t;
  if (cna_started_) cna_.commit(obs.usv.pose.position.head<2>(), mates, {false, range_since_commit_});
  range_since_commit_ = false;
  cna_started_ = true;
  Pose2 usv;
  usv.position = obs.usv.pose.position.head<2>();
  usv.yaw_rad = obs.usv.pose.yaw_rad;
  if (cfg_.cna.planner == "horizon") {
    // mRobot planned the UUV's route: predict it along the remaining waypoints.
    const Track& tu = track("uuv");
    if (!tu.done())
      for (std::size_t i = tu.index; i < tu.plan.size(); ++i) mates[1].route.push_back(tu.plan[i].position);
    mates[1].route_speed_mps = cfg_.uuv_route_speed_mps;
    out->usv_heading_rad = cna_.planHorizon(usv, mates, region, cfg_.environment, &last_options_).heading_rad;
  } else {
    last_options_ = cna_.evaluate(usv, mates, region, cfg_.environment);
    out->usv_heading_rad = CnaPlanner::choose(last_options_).heading_rad;
    disagreements_.push_back(cna_.compareModels(last_options_));
  }
  next_cna_s_ = t + cfg_.cna.period_s;
}

void SurveyMission::usvSupport(double t, const TeamObs& obs, MissionCommands* out) {
  const TargetRegion region = targetRegion();
  switch (cfg_.usv_mode) {
    case UsvMode::kAdaptive:
      cnaSupport(t, obs, region, out);
      return;
    case UsvMode::kCircle: {
      if (t + 1e-9 < next_circle_s_) return;
      const Vec2 r = obs.usv.pose.position.head<2>() - region.centre;
      const double d = r.norm();
      const Vec2 er = d > 1e-6 ? Vec2(r / d) : Vec2(1.0, 0.0);
      const Vec2 et(-er.y(), er.x());
      const Vec2 want = et + cfg_.circle_gain * (cfg_.circle_radius_m - d) * er;
      out->usv_heading_rad = std::atan2(want.y(), want.x());
      next_circle_s_ = t + cfg_.circle_period_s;
      return;
    }
    case UsvMode::kStation:
    case UsvMode::kNone: {
      Track& tr = track("usv");
      if (!station_) {
        station_ = cfg_.station ? *cfg_.station : Vec2(obs.usv.pose.position.head<2>());
        Waypoint w;
        w.position = Vec3(station_->x(), station_->y(), 0.0);
        w.acceptance_radius_m = 0.5 * cfg_.usv_acceptance_diameter_m;
        setPlan(tr, "station", {w});
      }
      return;
    }
  }
}

bool SurveyMission::straightClear(const Vec2& from, const Vec2& to) const {
  const TargetRegion region = targetRegion();
  const double keep = cfg_.cna.min_standoff_m + cfg_.cna.constraint_margin_m;
  const int n = std::max(10, static_cast<int>(std::ceil((to - from).norm() / 0.05)));
  for (int k = 0; k <= n; ++k)
    if (region.distance(from + (to - from) * (static_cast<double>(k) / n)) < keep) return false;
  return true;
}

void SurveyMission::steerUsvToRendezvous(double t, const TeamObs& obs, MissionCommands* out) {
  if (!usv_steering_) return;
  const Vec2 p = obs.usv.pose.position.head<2>();
  const Vec2 goal = cfg_.rendezvous_usv.head<2>();
  const double bearing = std::atan2(goal.y() - p.y(), goal.x() - p.x());
  const double err = std::abs(wrapAngle(bearing - obs.usv.pose.yaw_rad));
  if ((goal - p).norm() <= 0.5 * cfg_.rendezvous_acceptance_diameter_m ||
      (err <= cfg_.usv_switch_heading_rad && straightClear(p, goal))) {
    // Pointing along a clear line: the waypoint takes over (no U-turn near the target).
    usv_steering_ = false;
    setPlan(track("usv"), "rendezvous", usvDetour(p, cfg_.rendezvous_usv, cfg_.rendezvous_acceptance_diameter_m));
    return;
  }
  if (t + 1e-9 < next_steer_s_) return;
  next_steer_s_ = t + cfg_.usv_steer_period_s;
  std::vector<CnaTeammate> mates(2);
  mates[0].name = "uav";
  mates[0].position = obs.uav.pose.position;
  mates[1].name = "uuv";
  mates[1].position = obs.uuv.pose.position;
  Pose2 usv;
  usv.position = p;
  usv.yaw_rad = obs.usv.pose.yaw_rad;
  out->usv_heading_rad = cna_.planToward(usv, goal, mates, targetRegion(), cfg_.environment).heading_rad;
}

WaypointList SurveyMission::usvDetour(const Vec2& from, const Vec3& goal, double acc_diam) const {
  WaypointList out;
  const TargetRegion region = targetRegion();
  const double keep = cfg_.cna.min_standoff_m + 0.2;
  bool clear = true;
  for (int k = 0; k <= 50; ++k) {
    const Vec2 p = from + (goal.head<2>() - from) * (k / 50.0);
    if (region.distance(p) < keep) {
      clear = false;
      break;
    }
  }
  if (!clear) {
    // Radially out to a circle around the target, along it in <= 30 deg steps, then radially
    // to the goal: the distance to a convex footprint never decreases along a ray from its
    // centre, and chords of 30 deg stay outside R cos 15 deg.
    const double step = kPi / 6.0;
    const double R = (region.radius_m + keep) / std::cos(0.5 * step);
    const double a0 = std::atan2(from.y() - region.centre.y(), from.x() - region.centre.x());
    const double a1 = std::atan2(goal.y() - region.centre.y(), goal.x() - region.centre.x());
    const double da = wrapAngle(a1 - a0);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(da) / step)));
    auto onCircle = [&](double a) {
      Waypoint w;
      w.position = Vec3(region.centre.x() + R * std::cos(a), region.centre.y() + R * std::sin(a), 0.0);
      w.acceptance_radius_m = 0.5 * cfg_.usv_acceptance_diameter_m;
      return w;
    };
    if ((from - region.centre).norm() < R) out.push_back(onCircle(a0));
    for (int k = 1; k <= n; ++k) out.push_back(onCircle(a0 + da * k / n));
  }
  Waypoint g;
  g.position = goal;
  g.acceptance_radius_m = 0.5 * acc_diam;
  out.push_back(g);
  return out;
}

void SurveyMission::enterRendezvous(double t, const TeamObs& obs, MissionCommands* out) {
  state_ = SurveyState::kRendezvous;
  message_ = "survey done: gathering the team at the rendezvous";
  const double acc = cfg_.rendezvous_acceptance_diameter_m;
  Waypoint uav;
  uav.position = cfg_.rendezvous_uav;
  uav.acceptance_radius_m = 0.5 * acc;
  setPlan(track("uav"), "rendezvous", {uav});
  // UUV: first across at its survey depth (clear of the hull), then up to the rendezvous depth.
  const double z_survey = std::min(obs.uuv.pose.position.z(), cfg_.rendezvous_uuv.z());
  Waypoint u1, u2;
  u1.position = Vec3(cfg_.rendezvous_uuv.x(), cfg_.rendezvous_uuv.y(), z_survey);
  u1.acceptance_radius_m = 0.5 * acc;
  u2.position = cfg_.rendezvous_uuv;
  u2.acceptance_radius_m = 0.5 * acc;
  setPlan(track("uuv"), "rendezvous", {u1, u2});
  // USV: steered by heading (same options and hard constraints as the CNA) until it points
  // along a clear straight line to its rendezvous, then by waypoint (steerUsvToRendezvous).
  Waypoint us;
  us.position = cfg_.rendezvous_usv;
  us.acceptance_radius_m = 0.5 * acc;
  setPlan(track("usv"), "rendezvous", {us});
  track("usv").resend = false;
  usv_steering_ = true;
  next_steer_s_ = -1e18;
  for (const char* v : {"uav", "uuv"}) dispatch(track(v), t, out);
  steerUsvToRendezvous(t, obs, out);
  out->status_changed = true;
}

bool SurveyMission::submitFootprint(const Footprint& fp, std::string* error) {
  auto fail = [&](const std::string& why) {
    ++footprint_rejections_;
    message_ = "footprint rejected: " + why;
    if (error) *error = why;
    return false;
  };
  if (state_ != SurveyState::kFootprint)
    return fail("the mission is not waiting for a footprint (state " + toString(state_) + ")");
  try {
    if (!fp.centre().allFinite() || !(fp.length() > 0.0) || !(fp.width() > 0.0))
      throw std::invalid_argument("degenerate footprint (zero length or width)");
    cfg_.environment.checkTargetFits(fp, cfg_.reported_draft_m);
    const double off = (fp.centre() - cfg_.reported_position).norm();
    if (off > cfg_.max_footprint_offset_m) {
      std::ostringstream os;
      os << "footprint centre is " << off << " m from the reported position (max_footprint_offset_m "
         << cfg_.max_footprint_offset_m << ")";
      throw std::invalid_argument(os.str());
    }
    TargetVolume tv;
    tv.footprint = fp;
    tv.height_m = cfg_.reported_height_m;
    tv.draft_m = cfg_.reported_draft_m;
    WaypointList uav = planUavSpiral(tv, cfg_.camera, cfg_.uav);
    WaypointList uuv = planUuvBoustrophedon(tv, cfg_.uuv, cfg_.environment);
    if (cfg_.environment.bounded)
      for (const auto& w : uav)
        if ((w.position.head<2>() - cfg_.environment.centre).norm() > cfg_.environment.tank_radius_m)
          throw std::invalid_argument("uav_spiral: waypoint " + std::to_string(w.index) +
                                      " lies outside the tank (lower top_altitude_m or max_wall_offset_m)");
    if (fp.distanceTo(cfg_.rendezvous_usv.head<2>()) < cfg_.cna.min_standoff_m)
      throw std::invalid_argument("rendezvous.usv is inside the stand-off of the measured footprint");
    if (distanceToBox(fp, -tv.draft_m, tv.height_m, cfg_.rendezvous_uuv) < cfg_.uuv.depth_clearance_m)
      throw std::invalid_argument("rendezvous.uuv is inside the stand-off of the measured footprint");
    footprint_ = fp;
    survey_plans_["uav"] = uav;
    survey_plans_["uuv"] = uuv;
    setPlan(track("uav"), "survey", std::move(uav));
    setPlan(track("uuv"), "survey", std::move(uuv));
  } catch (const std::invalid_argument& e) {
    return fail(e.what());
  }
  state_ = SurveyState::kSurvey;
  t_footprint_ = t_last_;
  std::ostringstream os;
  os << "surveying: footprint " << fp.length() << " x " << fp.width() << " m at (" << fp.centre().x() << ", "
     << fp.centre().y() << "), yaw " << fp.yaw() << " rad";
  message_ = os.str();
  return true;
}

void SurveyMission::startWhenTeamReady(double t, const TeamObs& obs, MissionCommands* out) {
  if (!obs.uav.valid || !obs.usv.valid || !obs.uuv.valid) return;
  t_start_ = t;
  Waypoint w;
  w.position = Vec3(cfg_.reported_position.x(), cfg_.reported_position.y(), initial_alt_m_);
  w.acceptance_radius_m = 0.5 * cfg_.initial_acceptance_diameter_m;
  w.photo = true;
  setPlan(track("uav"), "initial", {w});
  state_ = SurveyState::kUavInitialSurvey;
  message_ = "UAV flying the initial survey waypoint";
  out->status_changed = true;
}

void SurveyMission::advancePhase(double t, const TeamObs& obs, MissionCommands* out) {
  switch (state_) {
    case SurveyState::kUavInitialSurvey:
      advance(track("uav"), t, obs.uav, out);
      if (track("uav").done()) {
        state_ = SurveyState::kFootprint;
        message_ = "UAV over the target: extracting the footprint";
        out->status_changed = true;
      }
      break;
    case SurveyState::kSurvey:
      advance(track("uav"), t, obs.uav, out);
      advance(track("uuv"), t, obs.uuv, out);
      if (track("uav").done() && std::isnan(t_uav_done_)) t_uav_done_ = t;
      if (track("uuv").done() && std::isnan(t_uuv_done_)) t_uuv_done_ = t;
      if (track("uav").done() && track("uuv").done()) {
        out->usv_heading_rad.reset();  // a heading command would override the USV's waypoint
        enterRendezvous(t, obs, out);
      }
      break;
    case SurveyState::kRendezvous: {
      steerUsvToRendezvous(t, obs, out);
      bool all = true;
      for (const char* v : {"uav", "usv", "uuv"}) {
        const VehicleObs& o = std::string(v) == "uav" ? obs.uav : (std::string(v) == "usv" ? obs.usv : obs.uuv);
        advance(track(v), t, o, out);
        all = all && track(v).done();
      }
      if (all) {
        state_ = SurveyState::kComplete;
        t_complete_ = t;
        message_ = "mission complete: team at the rendezvous";
        out->status_changed = true;
      }
      break;
    }
    default:
      break;
  }
}

MissionCommands SurveyMission::step(double t, const TeamObs& obs) {
  MissionCommands out;
  if (!std::isfinite(t)) return out;
  t_last_ = t;
  if (state_ == SurveyState::kWaitForTeam) {
    startWhenTeamReady(t, obs, &out);
    if (state_ == SurveyState::kWaitForTeam) return out;  // the team has not reported yet
  }
  if (state_ == SurveyState::kUavInitialSurvey || state_ == SurveyState::kFootprint || state_ == SurveyState::kSurvey)
    usvSupport(t, obs, &out);

  advancePhase(t, obs, &out);
  if (cfg_.usv_mode == UsvMode::kStation || cfg_.usv_mode == UsvMode::kNone) {
    if (state_ != SurveyState::kRendezvous && state_ != SurveyState::kComplete) advance(track("usv"), t, obs.usv, &out);
  }
  if (state_ == SurveyState::kFootprint) out.footprint_needed = true;
  if (rangingActive() && t + 1e-9 >= next_ping_s_) {
    out.cna_ping = true;
    next_ping_s_ = t + cfg_.range_period_s;
  }
  for (auto& [name, tr] : tracks_) {
    if (tr.done() || (name == "usv" && usv_steering_)) continue;
    if (tr.resend || (cfg_.resend_period_s > 0.0 && t - tr.last_sent_s >= cfg_.resend_period_s)) dispatch(tr, t, &out);
  }
  return out;
}

unsigned SurveyMission::acquiredCount() const { return acquired_; }

unsigned SurveyMission::totalCount() const {
  unsigned n = 1;
  for (const auto& [v, p] : survey_plans_) n += static_cast<unsigned>(p.size());
  if (state_ == SurveyState::kRendezvous || state_ == SurveyState::kComplete)
    for (const auto& [v, tr] : tracks_) n += static_cast<unsigned>(tr.plan.size());
  return n;
}

double SurveyMission::progress() const {
  if (state_ == SurveyState::kComplete) return 1.0;
  return std::min(0.99, static_cast<double>(acquired_) / std::max(1u, totalCount()));
}

const WaypointList& SurveyMission::plan(const std::string& vehicle) const { return track(vehicle).plan; }

std::optional<Waypoint> SurveyMission::currentWaypoint(const std::string& vehicle) const {
  const Track& tr = track(vehicle);
  if (tr.done()) return std::nullopt;
  return tr.plan[tr.index];
}

const WaypointList& SurveyMission::surveyPlan(const std::string& vehicle) const {
  const auto it = survey_plans_.find(vehicle);
  return it == survey_plans_.end() ? kEmpty : it->second;
}

}  // namespace mrobot

#include "mrobot/survey_batch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tracking_planner/world_acoustics.h>
#include <vehicle_sims/world.h>

#include "mrobot/footprint_extractor.h"
#include <deque>

namespace mrobot {

namespace {

vehicle_sims::Waypoint toSim(const Waypoint& w) {
  vehicle_sims::Waypoint s;
  s.x = w.position.x();
  s.y = w.position.y();
  s.z = w.position.z();
  s.acceptance_radius_m = w.acceptance_radius_m;
  s.speed_mps = w.speed_mps;
  s.index = w.index;
  s.photo = w.photo;
  return s;
}

VehicleObs obsOf(const vehicle_sims::Vehicle& v) {
  VehicleObs o;
  const auto p = v.estimatedPose();
  o.valid = true;
  o.pose.position = Vec3(p.x, p.y, p.z);
  o.pose.yaw_rad = p.yaw;
  return o;
}

Vec3 truthOf(const vehicle_sims::Vehicle& v) {
  const auto p = v.truePose();
  return Vec3(p.x, p.y, p.z);
}

vehicle_sims::VehicleConfig makeCfg(const std::string& name, vehicle_sims::VehicleType type, const BatchVehicle& b,
                                    std::uint64_t seed) {
  vehicle_sims::VehicleConfig c;
  c.name = name;
  c.type = type;
  c.initial_pose.x = b.start.x();
  c.initial_pose.y = b.start.y();
  c.initial_pose.z = b.start.z();
  c.initial_pose.yaw = b.yaw_rad;
  c.seed = seed;
  switch (type) {
    case vehicle_sims::VehicleType::Uav:
      c.uav.cruise_speed_mps = b.cruise_speed_mps;
      c.uav.max_speed_mps = std::max(c.uav.max_speed_mps, b.cruise_speed_mps);
      break;
    case vehicle_sims::VehicleType::Usv:
      c.usv.cruise_speed_mps = b.cruise_speed_mps;
      c.usv.max_speed_mps = std::max(c.usv.max_speed_mps, b.cruise_speed_mps);
      c.usv.max_turn_rate_rad_s = b.max_turn_rate_rad_s;
      break;
    case vehicle_sims::VehicleType::Uuv:
      c.uuv.cruise_speed_mps = b.cruise_speed_mps;
      c.uuv.max_speed_mps = std::max(c.uuv.max_speed_mps, b.cruise_speed_mps);
      c.uuv.max_turn_rate_rad_s = b.max_turn_rate_rad_s;
      c.uuv.dead_reckoning.drift_fraction = b.drift_fraction;
      c.uuv.dead_reckoning.direction_walk_rad_per_sqrt_m = b.direction_walk;
      break;
    default:
      break;
  }
  return c;
}

}  // namespace

void BatchConfig::validate() const {
  const BatchConfig& cfg = *this;
  if (!(cfg.dt_s > 0.0)) throw std::invalid_argument("batch.dt_s must be > 0");
  if (!(cfg.camera_period_s > 0.0)) throw std::invalid_argument("batch.camera_period_s must be > 0");
  if (!(cfg.series_period_s > 0.0)) throw std::invalid_argument("batch.series_period_s must be > 0");
  if (!(cfg.max_time_s > 0.0) || !std::isfinite(cfg.max_time_s))
    throw std::invalid_argument("batch.max_time_s must be > 0");
  for (const auto& [n, b] :
       {std::pair<const char*, const BatchVehicle*>{"uav", &cfg.uav}, {"usv", &cfg.usv}, {"uuv", &cfg.uuv}}) {
    if (!b->start.allFinite() || !std::isfinite(b->yaw_rad))
      throw std::invalid_argument(std::string(n) + ".initial_pose must be finite");
    if (!(b->cruise_speed_mps > 0.0) || !std::isfinite(b->cruise_speed_mps))
      throw std::invalid_argument(std::string(n) + ".cruise_speed_mps must be > 0 and finite (got " +
                                  std::to_string(b->cruise_speed_mps) + ")");
    if (!(b->max_turn_rate_rad_s > 0.0) || !std::isfinite(b->max_turn_rate_rad_s))
      throw std::invalid_argument(std::string(n) + ".max_turn_rate_rad_s must be > 0 and finite");
  }
  mission.validate();
  target.validate();
  channel.validate();
}

namespace {

// Running tallies of one batch run (sampling clocks [s] and the UUV error sums).
struct RunTally {
  double next_cam = 0.0;
  double next_sample = 0.0;
  double next_series = 0.0;
  double err2_sum = 0.0;
  long err_n = 0;
};

// [m] largest distance from a corner of fp to the nearest corner of the true footprint.
double cornerErrorM(const Footprint& fp, const Footprint& truth_fp) {
  double e = 0.0;
  const auto a = fp.corners();
  for (const auto& c : a) {
    double best = 1e18;
    for (const auto& q : truth_fp.corners()) best = std::min(best, (c - q).norm());
    e = std::max(e, best);
  }
  return e;
}

// The heading change the CNA planner chose at this step, and whether a constraint shaped it.
void recordCnaStep(const SurveyMission& mission, const BatchConfig& cfg, BatchResult& res) {
  const auto& opts = mission.lastCnaOptions();
  if (cfg.mission.usv_mode == UsvMode::kAdaptive && !opts.empty()) {
    res.cna_deltas.push_back(CnaPlanner::choose(opts).delta_rad);
    if (std::any_of(opts.begin(), opts.end(), [](const HeadingOption& o) { return !o.feasible || o.fired.any(); }))
      ++res.cna_steps_constrained;
  }
}

// Renders the UAV's nadir image, extracts the footprint and submits it to the mission.
void captureFootprint(const BatchConfig& cfg, const vehicle_sims::Vehicle& uav, const Footprint& truth_fp,
                      FootprintExtractor& extractor, std::mt19937_64& render_rng, SurveyMission& mission,
                      BatchResult& res) {
  const auto p = uav.truePose();
  Pose3 cam;
  cam.position = Vec3(p.x, p.y, p.z);
  cam.yaw_rad = p.yaw;
  const cv::Mat img = renderNadirImage(cfg.mission.camera, cam, cfg.target, render_rng, cfg.render);
  try {
    const Footprint fp = extractor.extract(img, cfg.mission.camera, cam, cfg.mission.reported_height_m);
    std::string err;
    if (mission.submitFootprint(fp, &err)) {
      res.footprint_error_m = cornerErrorM(fp, truth_fp);
    }
  } catch (const std::exception&) {
    // target not (fully) in view or degenerate: try the next image
  }
}

// Applies the range fixes whose delivery time has come.
void deliverRangeFixes(double t, std::deque<vehicle_sims::RangeDelivery>& in_flight, vehicle_sims::Uuv& uuv,
                       SurveyMission& mission, BatchResult& res) {
  while (!in_flight.empty() && in_flight.front().deliver_time_s <= t + 1e-9) {
    const auto& d = in_flight.front();
    uuv.applyRangeFix3d(d.source_position, d.range_m, d.sigma_m);
    mission.notifyRangeFix(true);
    ++res.range_fixes;
    in_flight.pop_front();
  }
}

// Metrics on the truth: USV stand-off and ship distance, UUV navigation error, USV track.
void recordTruthMetrics(double t, const BatchConfig& cfg, const SurveyMission& mission, const Footprint& truth_fp,
                        const vehicle_sims::Vehicle& usv, const vehicle_sims::Uuv& uuv, RunTally& tally,
                        BatchResult& res) {
  const Vec3 pu = truthOf(usv);
  if (mission.state() != SurveyState::kWaitForTeam) {
    res.usv_min_standoff_m = std::min(res.usv_min_standoff_m, truth_fp.distanceTo(pu.head<2>()));
    res.usv_max_ship_m = std::max(res.usv_max_ship_m, (pu.head<2>() - cfg.mission.cna.command_ship).norm());
  }
  if (mission.state() == SurveyState::kSurvey && std::isnan(mission.tUuvDone())) {
    const auto e = uuv.estimatedPose();
    const auto tr = uuv.truePose();
    const double d = std::hypot(e.x - tr.x, e.y - tr.y);
    tally.err2_sum += d * d;
    ++tally.err_n;
    res.uuv_err_max_m = std::max(res.uuv_err_max_m, d);
    res.uuv_err_final_m = d;
    const double ts = t - mission.tFootprint();
    if (ts + 1e-9 >= tally.next_series) {
      res.error_series.push_back({ts, d, uuv.estimateSigma()});
      tally.next_series = ts + cfg.series_period_s;
    }
  }
  if (t + 1e-9 >= tally.next_sample) {
    res.usv_track.push_back(pu);
    tally.next_sample = t + 1.0;
  }
}

// The mission's outcome at the end of the run (last time t [s]).
void finishResult(const SurveyMission& mission, double t, const RunTally& tally, BatchResult& res) {
  res.complete = mission.state() == SurveyState::kComplete;
  res.final_state = toString(mission.state());
  res.message = mission.message();
  res.t_complete_s = res.complete ? mission.tComplete() - mission.tStart() : t;
  // Unfinished phases count up to the end of the run (complete = false says so): no NaN.
  const double t_fp = std::isnan(mission.tFootprint()) ? t : mission.tFootprint();
  res.uav_survey_s = (std::isnan(mission.tUavDone()) ? t : mission.tUavDone()) - t_fp;
  res.uuv_survey_s = (std::isnan(mission.tUuvDone()) ? t : mission.tUuvDone()) - t_fp;
  res.uuv_err_rms_m = tally.err_n > 0 ? std::sqrt(tally.err2_sum / tally.err_n) : 0.0;
  res.footprint_rejections = mission.footprintRejections();
  res.acquired = mission.acquired();
  res.model_disagreements = mission.modelDisagreements();
}

}  // namespace

BatchResult runSurveyBatch(const BatchConfig& cfg) {
  cfg.validate();
  SurveyMission mission(cfg.mission);
  std::mt19937_64 seeder(cfg.seed);
  vehicle_sims::World world;
  auto& uav = world.add(makeCfg("uav", vehicle_sims::VehicleType::Uav, cfg.uav, seeder()));
  auto& usv =
      world.as<vehicle_sims::Usv>(world.add(makeCfg("usv", vehicle_sims::VehicleType::Usv, cfg.usv, seeder())).name());
  auto& uuv =
      world.as<vehicle_sims::Uuv>(world.add(makeCfg("uuv", vehicle_sims::VehicleType::Uuv, cfg.uuv, seeder())).name());
  std::map<std::string, vehicle_sims::Vehicle*> by_name{{"uav", &uav}, {"usv", &usv}, {"uuv", &uuv}};

  std::mt19937_64 render_rng(seeder());
  vehicle_sims::SurveyRangeChannel channel(
      cfg.channel, seeder(),
      cfg.channel.model == "acoustic" ? tracking_planner::makeInformationOptimalDetectionModel() : nullptr);
  std::deque<vehicle_sims::RangeDelivery> in_flight;
  FootprintExtractor extractor;
  const Footprint truth_fp = cfg.target.footprint();

  BatchResult res;
  res.usv_min_standoff_m = 1e18;
  RunTally tally;
  double t = 0.0;
  const long max_steps = static_cast<long>(std::ceil(cfg.max_time_s / cfg.dt_s));
  for (long k = 0; k <= max_steps; ++k) {
    t = k * cfg.dt_s;
    TeamObs obs{obsOf(uav), obsOf(usv), obsOf(uuv)};
    MissionCommands cmd = mission.step(t, obs);
    if (cmd.usv_heading_rad) {
      usv.setHeadingCommand(*cmd.usv_heading_rad, cfg.usv.cruise_speed_mps);
      recordCnaStep(mission, cfg, res);
    }
    for (const auto& w : cmd.waypoints) by_name.at(w.vehicle)->setWaypoints({toSim(w)});  // after the heading
    if (cmd.footprint_needed && t + 1e-9 >= tally.next_cam) {
      tally.next_cam = t + cfg.camera_period_s;
      captureFootprint(cfg, uav, truth_fp, extractor, render_rng, mission, res);
    }
    if (cmd.cna_ping) {
      ++res.pings;
      const auto d = channel.ping(t, truthOf(usv), truthOf(uuv));
      if (d) in_flight.push_back(*d);
    }
    deliverRangeFixes(t, in_flight, uuv, mission, res);
    recordTruthMetrics(t, cfg, mission, truth_fp, usv, uuv, tally, res);
    if (mission.state() == SurveyState::kComplete) break;
    world.step(cfg.dt_s);
  }
  finishResult(mission, t, tally, res);
  return res;
}

}  // namespace mrobot

#include "tracking_planner/trial_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <type_traits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tracking_planner/planners.h"
#include "vehicle_sims/param_source.h"
#include "vehicle_sims/yaml_file.h"
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace {

// The shared typed key reader (vehicle_sims/param_source.h).
using vehicle_sims::checkKeys;
using vehicle_sims::configError;
using vehicle_sims::readKey;

/** A finite number, or `none` for "not set" (NaN: the uncalibrated formula is used). */
void getOptional(const YAML::Node& n, const char* key, double& out, const std::string& where) {
  if (!n || !n[key]) return;
  if (n[key].IsScalar() && n[key].Scalar() == "none") {
    out = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  readKey(n, key, out, where);
}

Eigen::Vector2d vec2(const YAML::Node& n, const std::string& where) {
  if (!n.IsSequence() || n.size() != 2) configError(where, "expected [x, y], got " + vehicle_sims::describeYaml(n));
  return Eigen::Vector2d(vehicle_sims::valueAs<double>(n[0], where + "[0]"),
                         vehicle_sims::valueAs<double>(n[1], where + "[1]"));
}

void getVec2(const YAML::Node& n, const char* key, Eigen::Vector2d& out, const std::string& where) {
  if (n && n[key]) out = vec2(n[key], where + "." + key);
}

std::vector<Eigen::Vector2d> points(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsSequence()) configError(where, "expected a list of [x, y]");
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(vec2(n[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

void applyMission(const YAML::Node& n, TrackingMissionConfig& c, const std::string& w) {
  checkKeys(n, w,
            {"ping_period_s", "first_ping_s", "max_duration_s", "sample_period_s", "planning_period_s",
             "waypoint_acceptance_m", "lead_index", "detection_dof", "detection_prior", "policy", "lost_sensor",
             "lost_at_s"});
  readKey(n, "ping_period_s", c.ping_period_s, w);
  readKey(n, "first_ping_s", c.first_ping_s, w);
  readKey(n, "max_duration_s", c.max_duration_s, w);
  readKey(n, "sample_period_s", c.sample_period_s, w);
  readKey(n, "planning_period_s", c.planning_period_s, w);
  readKey(n, "waypoint_acceptance_m", c.waypoint_acceptance_m, w);
  readKey(n, "lead_index", c.lead_index, w);
  readKey(n, "detection_dof", c.detection_dof, w);
  readKey(n, "detection_prior", c.detection_prior, w);
  readKey(n, "policy", c.planner, w);  // the planner's name; the key keeps its name
  readKey(n, "lost_sensor", c.lost_sensor, w);
  readKey(n, "lost_at_s", c.lost_at_s, w);
}

void applyAcoustics(const YAML::Node& n, AcousticConfig& a, const std::string& w) {
  checkKeys(n, w,
            {"frequency_khz", "power_w", "temperature_c", "salinity_ppt", "ph", "depth_m", "noise_level_db",
             "spreading", "transition_range_m", "absorption_override_db_per_km", "target"});
  readKey(n, "frequency_khz", a.frequency_khz, w);
  readKey(n, "power_w", a.power_w, w);
  readKey(n, "temperature_c", a.temperature_c, w);
  readKey(n, "salinity_ppt", a.salinity_ppt, w);
  readKey(n, "ph", a.ph, w);
  readKey(n, "depth_m", a.depth_m, w);
  readKey(n, "noise_level_db", a.noise_level_db, w);
  readKey(n, "transition_range_m", a.transition_range_m, w);
  getOptional(n, "absorption_override_db_per_km", a.absorption_override_db_per_km, w);
  if (n && n["spreading"])
    a.spreading = spreadingFromString(vehicle_sims::valueAs<std::string>(n["spreading"], w + ".spreading"));
  if (n && n["target"]) {
    const YAML::Node t = n["target"];
    const std::string wt = w + ".target";
    checkKeys(t, wt, {"length_m", "beam_m", "draught_m", "aspect_model", "broadside_ts_db"});
    readKey(t, "length_m", a.target.length_m, wt);
    readKey(t, "beam_m", a.target.beam_m, wt);
    readKey(t, "draught_m", a.target.draught_m, wt);
    getOptional(t, "broadside_ts_db", a.target.broadside_ts_db, wt);
    if (t["aspect_model"])
      a.target.aspect_model =
          aspectModelFromString(vehicle_sims::valueAs<std::string>(t["aspect_model"], wt + ".aspect_model"));
  }
}

void applyChannel(const YAML::Node& n, ChannelConfig& c, const std::string& w) {
  checkKeys(n, w, {"sound_speed_mps", "range_sigma_m", "max_range_m", "comm_snr_threshold_db", "modem_latency_s"});
  readKey(n, "sound_speed_mps", c.sound_speed_mps, w);
  readKey(n, "range_sigma_m", c.range_sigma_m, w);
  readKey(n, "max_range_m", c.max_range_m, w);
  readKey(n, "comm_snr_threshold_db", c.comm_snr_threshold_db, w);
  readKey(n, "modem_latency_s", c.modem_latency_s, w);
}

void applyTracker(const YAML::Node& n, TrackerConfig& c, const std::string& w) {
  checkKeys(n, w,
            {"mode", "expected_reports", "cycle_timeout_s", "compensate_delay", "max_residual_sigma",
             "reinit_gate_sigma", "prior_position", "prior_sigma_m", "reinit_on_first_fix", "use_sensor_model",
             "range_pair_fixes", "pair_confirmations", "trilateration", "filter"});
  if (n && n["mode"]) c.mode = measurementModeFromString(vehicle_sims::valueAs<std::string>(n["mode"], w + ".mode"));
  readKey(n, "expected_reports", c.expected_reports, w);
  readKey(n, "cycle_timeout_s", c.cycle_timeout_s, w);
  readKey(n, "compensate_delay", c.compensate_delay, w);
  readKey(n, "max_residual_sigma", c.max_residual_sigma, w);
  readKey(n, "reinit_gate_sigma", c.reinit_gate_sigma, w);
  getVec2(n, "prior_position", c.prior_position, w);
  readKey(n, "prior_sigma_m", c.prior_sigma_m, w);
  readKey(n, "reinit_on_first_fix", c.reinit_on_first_fix, w);
  readKey(n, "use_sensor_model", c.use_sensor_model, w);
  readKey(n, "range_pair_fixes", c.range_pair_fixes, w);
  readKey(n, "pair_confirmations", c.pair_confirmations, w);
  if (n && n["trilateration"]) {
    const YAML::Node t = n["trilateration"];
    const std::string wt = w + ".trilateration";
    checkKeys(t, wt, {"max_gdop", "min_condition", "max_iterations", "tolerance_m"});
    readKey(t, "max_gdop", c.trilateration.max_gdop, wt);
    readKey(t, "min_condition", c.trilateration.min_condition, wt);
    readKey(t, "max_iterations", c.trilateration.max_iterations, wt);
    readKey(t, "tolerance_m", c.trilateration.tolerance_m, wt);
  }
  if (n && n["filter"]) {
    const YAML::Node f = n["filter"];
    const std::string wf = w + ".filter";
    auto& p = c.filter;
    checkKeys(f, wf,
              {"num_particles", "init_sigma_m", "position_diffusion_m_per_sqrt_s", "velocity_sigma_mps",
               "unknown_velocity_sigma_mps", "velocity_window_s", "min_velocity_baseline_s", "max_speed_mps",
               "resample_ess_fraction", "outlier_probability", "outlier_extent_m", "motion_model", "cv_accel_psd_m2_s3",
               "cv_initial_velocity_sigma_mps"});
    readKey(f, "num_particles", p.num_particles, wf);
    readKey(f, "init_sigma_m", p.init_sigma_m, wf);
    readKey(f, "position_diffusion_m_per_sqrt_s", p.position_diffusion_m_per_sqrt_s, wf);
    readKey(f, "velocity_sigma_mps", p.velocity_sigma_mps, wf);
    readKey(f, "unknown_velocity_sigma_mps", p.unknown_velocity_sigma_mps, wf);
    readKey(f, "velocity_window_s", p.velocity_window_s, wf);
    readKey(f, "min_velocity_baseline_s", p.min_velocity_baseline_s, wf);
    readKey(f, "max_speed_mps", p.max_speed_mps, wf);
    readKey(f, "resample_ess_fraction", p.resample_ess_fraction, wf);
    readKey(f, "outlier_probability", p.outlier_probability, wf);
    readKey(f, "outlier_extent_m", p.outlier_extent_m, wf);
    std::string model = toString(p.motion_model);
    readKey(f, "motion_model", model, wf);
    try {
      p.motion_model = motionModelFromString(model);
    } catch (const std::invalid_argument&) {
      configError(wf + ".motion_model", "must be running_average or constant_velocity, got '" + model + "'");
    }
    readKey(f, "cv_accel_psd_m2_s3", p.cv_accel_psd_m2_s3, wf);
    readKey(f, "cv_initial_velocity_sigma_mps", p.cv_initial_velocity_sigma_mps, wf);
  }
}

void applyPcrlb(const YAML::Node& n, PcrlbConfig& c, const std::string& w) {
  checkKeys(n, w, {"accel_psd_m2_s3", "prior_position_sigma_m", "prior_velocity_sigma_mps"});
  readKey(n, "accel_psd_m2_s3", c.accel_psd_m2_s3, w);
  readKey(n, "prior_position_sigma_m", c.prior_position_sigma_m, w);
  readKey(n, "prior_velocity_sigma_mps", c.prior_velocity_sigma_mps, w);
}

/** Apply a `defaults`/`overrides` map (sections mission, acoustics, ...). */
void applySections(const YAML::Node& n, TrackingMissionConfig& c, const std::string& w) {
  if (!n) return;
  checkKeys(n, w, {"mission", "acoustics", "channel", "tracker", "pcrlb", "planner"});
  applyMission(n["mission"], c, w + ".mission");
  applyAcoustics(n["acoustics"], c.acoustics, w + ".acoustics");
  applyChannel(n["channel"], c.channel, w + ".channel");
  applyTracker(n["tracker"], c.tracker, w + ".tracker");
  applyPcrlb(n["pcrlb"], c.pcrlb, w + ".pcrlb");
  if (n["planner"]) {
    if (!n["planner"].IsMap()) configError(w + ".planner", "expected a map");
    applyPlannerSection(n["planner"], c.planner_config, w + ".planner");
  }
}

YAML::Node loadFile(const std::string& path) { return vehicle_sims::loadYamlFile(path, "YAML file"); }

std::string dirOf(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? std::string(".") : path.substr(0, p);
}

}  // namespace

namespace {

/// Shortest round-trip text of a double with a decimal point (a YAML float); NaN -> "none".
std::string realText(double v) {
  if (std::isnan(v)) return "none";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

class Dump {
 public:
  YAML::Emitter em;
  void real(const char* k, double v) { em << YAML::Key << k << YAML::Value << realText(v); }
  void integer(const char* k, long long v) { em << YAML::Key << k << YAML::Value << v; }
  void boolean(const char* k, bool v) { em << YAML::Key << k << YAML::Value << v; }
  void text(const char* k, const std::string& v) { em << YAML::Key << k << YAML::Value << YAML::DoubleQuoted << v; }
  void point(const Eigen::Vector2d& p) {
    em << YAML::Flow << YAML::BeginSeq << realText(p.x()) << realText(p.y()) << YAML::EndSeq;
  }
  void point(const char* k, const Eigen::Vector2d& p) {
    em << YAML::Key << k << YAML::Value;
    point(p);
  }
  void points(const char* k, const std::vector<Eigen::Vector2d>& ps) {
    em << YAML::Key << k << YAML::Value << YAML::BeginSeq;
    for (const auto& p : ps) point(p);
    em << YAML::EndSeq;
  }
  void begin(const char* k) { em << YAML::Key << k << YAML::Value << YAML::BeginMap; }
  void end() { em << YAML::EndMap; }
};

}  // namespace

namespace {

void dumpTrial(Dump& d, const TrackingMissionConfig& c) {
  d.begin("trial");
  d.integer("id", c.trial_id);
  d.text("solution", toString(c.solution));
  d.text("description", c.description);
  d.real("target_speed_mps", c.target_speed_mps);
  d.real("uuv_speed_mps", c.uuv_speed_mps);
  d.points("sensor_positions", c.sensor_positions);
  d.points("boundary", c.boundary.vertices);
  d.begin("trajectory");
  d.text("name", c.trajectory.name);
  d.point("start", c.trajectory.start);
  d.real("initial_heading_deg", c.trajectory.initial_heading_deg);
  d.real("change_x_m", c.trajectory.change_x_m);
  d.real("heading_change_deg", c.trajectory.heading_change_deg);
  d.real("end_x_m", c.trajectory.end_x_m);
  d.end();
  d.end();
}

void dumpMission(Dump& d, const TrackingMissionConfig& c) {
  d.begin("mission");
  d.real("ping_period_s", c.ping_period_s);
  d.real("first_ping_s", c.first_ping_s);
  d.real("max_duration_s", c.max_duration_s);
  d.real("sample_period_s", c.sample_period_s);
  d.real("planning_period_s", c.planning_period_s);
  d.real("waypoint_acceptance_m", c.waypoint_acceptance_m);
  d.integer("lead_index", c.lead_index);
  d.integer("detection_dof", c.detection_dof);
  d.real("detection_prior", c.detection_prior);
  d.text("policy", c.planner);
  d.integer("lost_sensor", c.lost_sensor);
  if (std::isfinite(c.lost_at_s)) d.real("lost_at_s", c.lost_at_s);  // never lost: no time (a file cannot say inf)
  d.end();
}

void dumpAcoustics(Dump& d, const AcousticConfig& a) {
  d.begin("acoustics");
  d.real("frequency_khz", a.frequency_khz);
  d.real("power_w", a.power_w);
  d.real("temperature_c", a.temperature_c);
  d.real("salinity_ppt", a.salinity_ppt);
  d.real("ph", a.ph);
  d.real("depth_m", a.depth_m);
  d.real("noise_level_db", a.noise_level_db);
  d.text("spreading", toString(a.spreading));
  d.real("transition_range_m", a.transition_range_m);
  d.real("absorption_override_db_per_km", a.absorption_override_db_per_km);
  d.begin("target");
  d.real("length_m", a.target.length_m);
  d.real("beam_m", a.target.beam_m);
  d.real("draught_m", a.target.draught_m);
  d.text("aspect_model", a.target.aspect_model == AspectModel::kProjected ? "projected" : "facet");
  d.real("broadside_ts_db", a.target.broadside_ts_db);
  d.end();
  d.end();
}

void dumpChannel(Dump& d, const ChannelConfig& c) {
  d.begin("channel");
  d.real("sound_speed_mps", c.sound_speed_mps);
  d.real("range_sigma_m", c.range_sigma_m);
  d.real("max_range_m", c.max_range_m);
  d.real("comm_snr_threshold_db", c.comm_snr_threshold_db);
  d.real("modem_latency_s", c.modem_latency_s);
  d.end();
}

void dumpTracker(Dump& d, const TrackerConfig& t) {
  d.begin("tracker");
  d.text("mode", toString(t.mode));
  d.integer("expected_reports", t.expected_reports);
  d.real("cycle_timeout_s", t.cycle_timeout_s);
  d.boolean("compensate_delay", t.compensate_delay);
  d.real("max_residual_sigma", t.max_residual_sigma);
  d.real("reinit_gate_sigma", t.reinit_gate_sigma);
  d.point("prior_position", t.prior_position);
  d.real("prior_sigma_m", t.prior_sigma_m);
  d.boolean("reinit_on_first_fix", t.reinit_on_first_fix);
  d.boolean("use_sensor_model", t.use_sensor_model);
  d.boolean("range_pair_fixes", t.range_pair_fixes);
  d.integer("pair_confirmations", t.pair_confirmations);
  d.begin("trilateration");
  d.real("max_gdop", t.trilateration.max_gdop);
  d.real("min_condition", t.trilateration.min_condition);
  d.integer("max_iterations", t.trilateration.max_iterations);
  d.real("tolerance_m", t.trilateration.tolerance_m);
  d.end();
  d.begin("filter");
  d.integer("num_particles", t.filter.num_particles);
  d.real("init_sigma_m", t.filter.init_sigma_m);
  d.real("position_diffusion_m_per_sqrt_s", t.filter.position_diffusion_m_per_sqrt_s);
  d.real("velocity_sigma_mps", t.filter.velocity_sigma_mps);
  d.real("unknown_velocity_sigma_mps", t.filter.unknown_velocity_sigma_mps);
  d.real("velocity_window_s", t.filter.velocity_window_s);
  d.real("min_velocity_baseline_s", t.filter.min_velocity_baseline_s);
  d.real("max_speed_mps", t.filter.max_speed_mps);
  d.real("resample_ess_fraction", t.filter.resample_ess_fraction);
  d.real("outlier_probability", t.filter.outlier_probability);
  d.real("outlier_extent_m", t.filter.outlier_extent_m);
  d.text("motion_model", toString(t.filter.motion_model));
  d.real("cv_accel_psd_m2_s3", t.filter.cv_accel_psd_m2_s3);
  d.real("cv_initial_velocity_sigma_mps", t.filter.cv_initial_velocity_sigma_mps);
  d.end();
  d.end();
}

void dumpPcrlb(Dump& d, const PcrlbConfig& c) {
  d.begin("pcrlb");
  d.real("accel_psd_m2_s3", c.accel_psd_m2_s3);
  d.real("prior_position_sigma_m", c.prior_position_sigma_m);
  d.real("prior_velocity_sigma_mps", c.prior_velocity_sigma_mps);
  d.end();
}

void dumpPlanner(Dump& d, const CollaborativeQLearningConfig& c) {
  d.begin("planner");  // every key of the section, in its units (pct, deg)
  for (const PlannerSectionValue& v : plannerSectionValues(c)) {
    if (v.kind == PlannerSectionValue::Kind::kReal) d.real(v.key.c_str(), v.value);
    if (v.kind == PlannerSectionValue::Kind::kInteger) d.integer(v.key.c_str(), std::llround(v.value));
    if (v.kind == PlannerSectionValue::Kind::kBoolean) d.boolean(v.key.c_str(), v.value != 0.0);
  }
  d.end();
}

}  // namespace

std::string dumpMissionConfig(const TrackingMissionConfig& c) {
  Dump d;
  d.em << YAML::BeginMap;
  dumpTrial(d, c);
  dumpMission(d, c);
  dumpAcoustics(d, c.acoustics);
  dumpChannel(d, c.channel);
  dumpTracker(d, c.tracker);
  dumpPcrlb(d, c.pcrlb);
  dumpPlanner(d, c.planner_config);
  d.em << YAML::EndMap;
  return d.em.c_str();
}

Solution solutionFromString(const std::string& s) {
  if (s == "lbl") return Solution::kLbl;
  if (s == "uuv") return Solution::kUuv;
  throw std::invalid_argument("unknown solution '" + s + "' (expected lbl | uuv)");
}

std::string toString(Solution s) { return s == Solution::kLbl ? "lbl" : "uuv"; }

void TrackingMissionConfig::validate() const {
  const std::string w = "trial " + std::to_string(trial_id);
  acoustics.validate();
  channel.validate();
  tracker.validate();
  pcrlb.validate();
  trajectory.validate();
  planner_config.validate();  // the section alone; plannerConfigForMission checks it with the mission's values
  if (!(target_speed_mps > 0.0)) configError(w, "target_speed must be > 0");
  if (!(uuv_speed_mps >= 0.0)) configError(w, "uuv_speed must be >= 0");
  if (sensor_positions.empty()) configError(w, "no sensor (beacon/UUV) positions");
  for (const auto& p : sensor_positions) {
    if (!p.allFinite()) configError(w, "sensor position not finite");
  }
  if (lead_index < 0 || lead_index >= static_cast<int>(sensor_positions.size()))
    configError(w, "lead_index " + std::to_string(lead_index) + " out of range");
  if (lost_sensor != -1) {
    if (lost_sensor < 0 || lost_sensor >= static_cast<int>(sensor_positions.size()))
      configError(w, "lost_sensor " + std::to_string(lost_sensor) + " out of range (-1 or 0.." +
                         std::to_string(sensor_positions.size() - 1) + ")");
    if (lost_sensor == lead_index)
      configError(w,
                  "lost_sensor " + std::to_string(lost_sensor) + " is the lead (lead_index): the lead cannot be lost");
    if (!(lost_at_s >= 0.0) || std::isnan(lost_at_s)) configError(w, "lost_at_s must be >= 0");
    if (tracker.mode == MeasurementMode::kTrilateration && sensor_positions.size() < 4)
      configError(w,
                  "lost_sensor with tracker.mode trilateration leaves fewer than 3 ranges per cycle "
                  "(no fix possible): use tracker: {mode: ranges}");
  }
  if (!(ping_period_s > 0.0)) configError(w, "ping_period_s must be > 0");
  if (!(first_ping_s >= 0.0)) configError(w, "first_ping_s must be >= 0");
  if (!(max_duration_s > 0.0)) configError(w, "max_duration_s must be > 0");
  if (!(sample_period_s > 0.0)) configError(w, "sample_period_s must be > 0");
  if (!(planning_period_s > 0.0)) configError(w, "planning_period_s must be > 0");
  if (!(waypoint_acceptance_m > 0.0)) configError(w, "waypoint_acceptance_m must be > 0");
  if (detection_dof < 1) configError(w, "detection_dof must be >= 1");
  if (!(detection_prior > 0.0 && detection_prior < 1.0)) configError(w, "detection_prior must be in (0, 1)");
  boundary.validate(w + " boundary");
}

TrackingMissionConfig TrialSpec::forSolution(Solution s) const {
  TrackingMissionConfig c = base;
  c.solution = s;
  if (s == Solution::kLbl || !(c.uuv_speed_mps > 0.0)) {
    c.planner = "stationary";
    if (s == Solution::kLbl) c.uuv_speed_mps = 0.0;
  }
  return c;
}

const TrialSpec& TrialSet::byId(int id) const {
  for (const auto& t : trials) {
    if (t.id == id) return t;
  }
  throw std::out_of_range("trial " + std::to_string(id) + " not defined in '" + trials_file + "'");
}

namespace {
TrialSet loadTrialsChain(const std::string& trials_file, std::vector<std::string>& chain);
}  // namespace

double WorldDatum::yawInMapRad() const { return (90.0 - x_bearing_deg) * vehicle_sims::kPi / 180.0; }

void WorldDatum::validate(const std::string& where) const {
  if (!(latitude_deg >= -90.0 && latitude_deg <= 90.0)) configError(where + ".latitude_deg", "must be in [-90, 90]");
  if (!(longitude_deg >= -180.0 && longitude_deg <= 180.0))
    configError(where + ".longitude_deg", "must be in [-180, 180]");
  if (!std::isfinite(altitude_m)) configError(where + ".altitude_m", "must be finite");
  if (!(x_bearing_deg >= 0.0 && x_bearing_deg < 360.0)) configError(where + ".x_bearing_deg", "must be in [0, 360)");
  if (frame.empty() || frame.find_first_of(" \t/") != std::string::npos)
    configError(where + ".frame", "must be a tf frame name without spaces or '/' (got '" + frame + "')");
  if (frame == "map" && std::abs(x_bearing_deg - 90.0) > 1e-9)
    configError(where + ".frame", "`map` is ENU: a world rotated from east needs its own frame name");
}

TrialSet loadTrials(const std::string& trials_file) {
  std::vector<std::string> chain;
  try {
    return loadTrialsChain(trials_file, chain);
  } catch (const YAML::Exception& e) {  // a node of the wrong kind (e.g. a map where a name goes)
    throw std::invalid_argument(trials_file + ": " + e.what());
  }
}

namespace {

/** Adds `trials_file` to the `base:` chain of the files that (transitively) import it; an
 *  include cycle or a chain deeper than 16 files is an error instead of a recursion. */
void enterChain(const std::string& trials_file, std::vector<std::string>& chain) {
  constexpr std::size_t kMaxBaseDepth = 16;
  std::error_code ec;
  const std::string canonical = std::filesystem::weakly_canonical(trials_file, ec).string();
  const std::string key = ec ? trials_file : canonical;
  for (const auto& c : chain) {
    if (c == key) {
      std::string cycle;
      for (const auto& x : chain) cycle += x + " -> ";
      configError(trials_file, "`base` include cycle: " + cycle + key);
    }
  }
  if (chain.size() >= kMaxBaseDepth)
    configError(trials_file, "`base` chain deeper than " + std::to_string(kMaxBaseDepth) + " files");
  chain.push_back(key);
}

/** `base: other.yaml` imports that file's world and trials; `environment_overrides` and the
 *  top-level `overrides` then apply to every trial (e.g. a sensitivity variant of the table). */
TrialSet loadBasedTrials(const YAML::Node& root, const std::string& trials_file, std::vector<std::string>& chain) {
  std::string base = vehicle_sims::valueAs<std::string>(root["base"], trials_file + ": base");
  if (base.empty() || base[0] != '/') base = dirOf(trials_file) + "/" + base;
  TrialSet b = loadTrialsChain(base, chain);
  if (root["trials"] || root["world"]) configError(trials_file, "`base` cannot be combined with `world`/`trials`");
  const YAML::Node env_over = root["environment_overrides"];
  if (env_over && !env_over.IsMap()) configError(trials_file + ": environment_overrides", "expected a map");
  if (root["overrides"] || env_over) {
    for (auto& t : b.trials) {
      if (env_over && env_over[t.environment_name]) {
        applyAcoustics(env_over[t.environment_name], t.base.acoustics,
                       trials_file + ": environment_overrides." + t.environment_name);
      }
      applySections(root["overrides"], t.base, trials_file + ": overrides");
      try {
        t.base.validate();
      } catch (const std::invalid_argument& e) {
        configError(trials_file + ": overrides (trial " + std::to_string(t.id) + ")", e.what());
      }
    }
  }
  b.trials_file = trials_file;
  return b;
}

/** The world file's `datum:` (required). */
WorldDatum readDatum(const YAML::Node& w, const std::string& world) {
  const YAML::Node d = w["datum"];
  const std::string wd = world + ": datum";
  if (!d) configError(world, "missing `datum` (latitude_deg, longitude_deg of the map origin, frame, x_bearing_deg)");
  checkKeys(d, wd, {"latitude_deg", "longitude_deg", "altitude_m", "frame", "x_bearing_deg"});
  if (!d["latitude_deg"] || !d["longitude_deg"]) configError(wd, "latitude_deg and longitude_deg are required");
  WorldDatum datum;
  readKey(d, "latitude_deg", datum.latitude_deg, wd);
  readKey(d, "longitude_deg", datum.longitude_deg, wd);
  readKey(d, "altitude_m", datum.altitude_m, wd);
  readKey(d, "frame", datum.frame, wd);
  readKey(d, "x_bearing_deg", datum.x_bearing_deg, wd);
  datum.validate(wd);
  return datum;
}

/** A trajectory of the world file's `trajectories:` (Table 5.3). */
TrajectorySpec readTrajectory(const YAML::Node& traj, const std::string& name, const std::string& wt) {
  checkKeys(traj, wt, {"start", "initial_heading_deg", "change_x_m", "heading_change_deg", "end_x_m"});
  TrajectorySpec spec;
  spec.name = name;
  getVec2(traj, "start", spec.start, wt);
  readKey(traj, "initial_heading_deg", spec.initial_heading_deg, wt);
  readKey(traj, "change_x_m", spec.change_x_m, wt);
  readKey(traj, "heading_change_deg", spec.heading_change_deg, wt);
  readKey(traj, "end_x_m", spec.end_x_m, wt);
  return spec;
}

/** A trial's `thesis:` reference values (NaN when not given). */
ThesisReference readThesis(const YAML::Node& n, const std::string& wt) {
  ThesisReference r;
  if (!n) return r;
  checkKeys(n, wt, {"lbl_rmse_m", "uuv_rmse_m", "one_way_snr_6km_db"});
  readKey(n, "lbl_rmse_m", r.lbl_rmse_m, wt);
  readKey(n, "uuv_rmse_m", r.uuv_rmse_m, wt);
  readKey(n, "one_way_snr_6km_db", r.one_way_snr_6km_db, wt);
  return r;
}

/** What a trial entry is read against: its file's root, the world file and its defaults. */
struct TrialContext {
  const YAML::Node& root;
  const std::string& trials_file;
  const YAML::Node& world;
  const std::string& world_file;
  const TrackingMissionConfig& defaults;
};

/** Entry `i` of `trials:` (its id added to `ids`, a duplicate is an error): its table row (configuration, trajectory,
 * environment, speeds) resolved in the world file, then the file's and the trial's overrides. */
TrialSpec readTrial(const YAML::Node& t, std::size_t i, const TrialContext& x, std::set<int>& ids) {
  std::string where = x.trials_file + ": trials[" + std::to_string(i) + "]";
  checkKeys(t, where,
            {"id", "configuration", "trajectory", "environment", "target_speed_kn", "uuv_speed_kn", "description",
             "thesis", "overrides"});
  TrialSpec spec;
  if (!t["id"]) configError(where, "missing `id`");
  readKey(t, "id", spec.id, where);
  where += " (id " + std::to_string(spec.id) + ")";
  if (!ids.insert(spec.id).second) configError(where, "duplicate id");
  for (const char* k : {"configuration", "trajectory", "environment", "target_speed_kn", "uuv_speed_kn"}) {
    if (!t[k]) configError(where, std::string("missing `") + k + "`");
  }
  readKey(t, "configuration", spec.configuration_name, where);
  readKey(t, "trajectory", spec.trajectory_name, where);
  readKey(t, "environment", spec.environment_name, where);
  readKey(t, "target_speed_kn", spec.target_speed_kn, where);
  readKey(t, "uuv_speed_kn", spec.uuv_speed_kn, where);
  TrackingMissionConfig c = x.defaults;
  c.trial_id = spec.id;
  readKey(t, "description", c.description, where);
  const YAML::Node conf = x.world["configurations"][spec.configuration_name];
  if (!conf) configError(where, "unknown configuration '" + spec.configuration_name + "'");
  c.sensor_positions = points(conf, x.world_file + ": configurations." + spec.configuration_name);
  const YAML::Node traj = x.world["trajectories"][spec.trajectory_name];
  if (!traj) configError(where, "unknown trajectory '" + spec.trajectory_name + "'");
  c.trajectory = readTrajectory(traj, spec.trajectory_name, x.world_file + ": trajectories." + spec.trajectory_name);
  const YAML::Node env = x.world["environments"][spec.environment_name];
  if (!env) configError(where, "unknown environment '" + spec.environment_name + "'");
  applyAcoustics(env, c.acoustics, x.world_file + ": environments." + spec.environment_name);
  spec.thesis = readThesis(t["thesis"], where + ".thesis");
  applySections(x.root["overrides"], c, x.trials_file + ": overrides");
  applySections(t["overrides"], c, where + ".overrides");
  if (!(spec.target_speed_kn > 0.0)) configError(where, "target_speed_kn must be > 0");
  if (!(spec.uuv_speed_kn >= 0.0)) configError(where, "uuv_speed_kn must be >= 0");
  c.target_speed_mps = spec.target_speed_kn * kKnotMps;
  c.uuv_speed_mps = spec.uuv_speed_kn * kKnotMps;
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    configError(where, e.what());
  }
  spec.base = c;
  return spec;
}

/** Loads one file of a `base:` chain (see enterChain). */
TrialSet loadTrialsChain(const std::string& trials_file, std::vector<std::string>& chain) {
  enterChain(trials_file, chain);
  const YAML::Node root = loadFile(trials_file);
  if (!root.IsMap()) configError(trials_file, "expected a map with `world` and `trials`");
  checkKeys(root, trials_file, {"world", "trials", "base", "overrides", "environment_overrides"});
  if (root["base"]) return loadBasedTrials(root, trials_file, chain);

  TrialSet set;
  set.trials_file = trials_file;
  if (!root["world"]) configError(trials_file, "missing `world`");
  std::string world = vehicle_sims::valueAs<std::string>(root["world"], trials_file + ": world");
  if (world.empty() || world[0] != '/') world = dirOf(trials_file) + "/" + world;
  set.world_file = world;
  const YAML::Node w = loadFile(world);
  checkKeys(w, world, {"datum", "boundary", "defaults", "configurations", "trajectories", "environments"});
  set.datum = readDatum(w, world);

  TrackingMissionConfig defaults;
  defaults.boundary.vertices = points(w["boundary"], world + ": boundary");
  applySections(w["defaults"], defaults, world + ": defaults");

  const YAML::Node trials = root["trials"];
  if (!trials || !trials.IsSequence()) configError(trials_file, "`trials` must be a list");
  const TrialContext context{root, trials_file, w, world, defaults};
  std::set<int> ids;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    set.trials.push_back(readTrial(trials[i], i, context, ids));
  }
  return set;
}

}  // namespace

}  // namespace tracking_planner

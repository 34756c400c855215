#include "tracking_planner/tracking_lead.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracking_planner/trial_world.h"

namespace tracking_planner {
namespace {

const TrackingMissionConfig& validated(const TrackingMissionConfig& c) {
  c.validate();
  return c;
}

const LeadOptions& validated(const LeadOptions& o) {
  o.validate();
  return o;
}

std::shared_ptr<const DetectionModel> orDefault(std::shared_ptr<const DetectionModel> d,
                                                const TrackingMissionConfig& c) {
  if (d) return d;
  return makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior);
}

constexpr double kEps = 1e-9;

}  // namespace

std::uint64_t deriveSeed(std::uint64_t seed, SeedStream stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream)};
  std::uint32_t out[2];
  seq.generate(out, out + 2);
  return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

double missionDuration(const TrackingMissionConfig& config) {
  const ScriptedTarget target(config.trajectory, config.target_speed_mps);
  return std::min(config.max_duration_s, target.endTime());
}

void LeadOptions::validate() const {
  if (!std::isfinite(report_window_s) || !(report_window_s > 0.0))
    throw std::invalid_argument("lead: report_window_s must be finite and > 0");
  if (!std::isfinite(report_future_s) || report_future_s < 0.0)
    throw std::invalid_argument("lead: report_future_s must be finite and >= 0");
  if (!std::isfinite(stall_timeout_s) || stall_timeout_s < 0.0)
    throw std::invalid_argument("lead: stall_timeout_s must be finite and >= 0 (0 = off)");
}

std::string toString(ReportVerdict v) {
  switch (v) {
    case ReportVerdict::kAccepted:
      return "accepted";
    case ReportVerdict::kBeforeStart:
      return "pinged before the mission start";
    case ReportVerdict::kOutOfWindow:
      return "ping time outside the window of the current ping cycle";
    case ReportVerdict::kInvalid:
      return "non-finite or negative value";
    case ReportVerdict::kUnknownSource:
      return "unknown source";
    case ReportVerdict::kLostSource:
      return "source declared lost";
  }
  return "?";
}

TrackingLead::TrackingLead(const TrackingMissionConfig& config, std::uint64_t seed,
                           std::shared_ptr<TrackingPlanner> planner, std::shared_ptr<const DetectionModel> detection,
                           const LeadOptions& options)
    : config_(validated(config)),
      options_(validated(options)),
      planner_(planner ? std::move(planner) : std::make_shared<StationaryPlanner>()),
      sensor_model_(config_.acoustics, config_.channel, orDefault(std::move(detection), config_)),
      tracker_(config_.tracker, deriveSeed(seed, SeedStream::kTracker)),
      planner_rng_(deriveSeed(seed, SeedStream::kPlannerRng)) {
  mobile_ = config_.solution == Solution::kUuv && config_.uuv_speed_mps > 0.0;
  duration_ = missionDuration(config_);
  active_.assign(config_.sensor_positions.size(), true);
  next_ping_event_ = config_.first_ping_s;
  tracker_.reset(0.0);
  // The ranges mode evaluates the same sonar equation + ROC per particle that the channel
  // simulates (both harnesses: the sensor model belongs to the lead, not to the world).
  tracker_.setSensorModel(&sensor_model_);
  tracker_.setBoundary(&config_.boundary);  // ranges mode: the target is in the basin
  planner_->reset(deriveSeed(seed, SeedStream::kPlannerReset));
}

std::vector<std::size_t> TrackingLead::activeSensors() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < active_.size(); ++i)
    if (active_[i]) out.push_back(i);
  return out;
}

void TrackingLead::loseSensor(int index) {
  if (index < 0 || index >= static_cast<int>(active_.size()) || index == config_.lead_index)
    throw std::invalid_argument("lead: cannot lose sensor " + std::to_string(index));
  const auto i = static_cast<std::size_t>(index);
  if (!active_[i]) return;
  active_[i] = false;
  tracker_.setExpectedReports(std::max(1, tracker_.config().expected_reports - 1));
}

ReportVerdict TrackingLead::addReport(RangeReport r, double t_now_s) {
  auto reject = [this](ReportVerdict v) {
    ++counters_.rejected;
    if (v == ReportVerdict::kOutOfWindow) ++counters_.out_of_window;
    return v;
  };
  if (r.source < 0 || r.source >= static_cast<int>(active_.size())) return reject(ReportVerdict::kUnknownSource);
  if (!active_[static_cast<std::size_t>(r.source)]) return reject(ReportVerdict::kLostSource);
  if (!r.source_position.allFinite() || !std::isfinite(r.range_m) || !std::isfinite(r.ping_time_s) ||
      !std::isfinite(r.reply_time_s) || !std::isfinite(r.delivered_time_s) || !std::isfinite(r.sigma_m) ||
      !(r.sigma_m > 0.0) || (r.detected && r.range_m < 0.0) || !std::isfinite(t_now_s))
    return reject(ReportVerdict::kInvalid);
  if (r.ping_time_s < 0.0 && r.ping_time_s >= -options_.report_window_s) {
    ++counters_.before_start;
    return ReportVerdict::kBeforeStart;
  }
  if (r.ping_time_s > t_now_s + options_.report_future_s || r.ping_time_s < t_now_s - options_.report_window_s)
    return reject(ReportVerdict::kOutOfWindow);
  // Times the tracker schedules on are kept causal: nothing is delivered before it was
  // pinged or after it was received (a forged stamp cannot postpone a cycle's fusion).
  r.delivered_time_s = std::clamp(r.delivered_time_s, r.ping_time_s, std::max(r.ping_time_s, t_now_s));
  r.reply_time_s = std::clamp(r.reply_time_s, r.ping_time_s, r.delivered_time_s);
  // One cycle per ping time (ms resolution; the window bounds the value).
  r.cycle = static_cast<int>(std::llround(r.ping_time_s * 1000.0));
  auto it = std::upper_bound(queue_.begin(), queue_.end(), r.delivered_time_s,
                             [](double t, const RangeReport& x) { return t < x.delivered_time_s; });
  queue_.insert(it, r);
  ++counters_.accepted;
  return ReportVerdict::kAccepted;
}

void TrackingLead::advanceTo(double t_s) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("lead: advanceTo needs a finite time");
  t_ = std::max(t_, t_s);
  // Walk the events up to t in time order: each delivery (its reports join the tracker) and
  // each ping time of the schedule. The tracker (and its generator) thus sees the same
  // sequence of times however often the harness calls: per event (batch) or per planning
  // period (ROS).
  for (;;) {
    double e = next_ping_event_;
    if (!queue_.empty()) e = std::min(e, queue_.front().delivered_time_s);
    if (e > t_ + kEps) break;
    while (!queue_.empty() && queue_.front().delivered_time_s <= e + kEps) {
      tracker_.addReport(queue_.front());
      queue_.pop_front();
    }
    while (next_ping_event_ <= e + kEps) next_ping_event_ += config_.ping_period_s;
    tracker_.advanceTo(std::max(e, tracker_.filter().time()));
  }
  tracker_.advanceTo(std::max(t_, tracker_.filter().time()));
  if (tracker_.stats().cycles > cycles_seen_) {
    cycles_seen_ = tracker_.stats().cycles;
    last_progress_t_ = t_;
  }
  if (fault_.empty() && options_.stall_timeout_s > 0.0 && t_ - last_progress_t_ > options_.stall_timeout_s) {
    fault_ = "no ping cycle completed for " + std::to_string(options_.stall_timeout_s) +
             " s (last at t = " + std::to_string(last_progress_t_) + " s)";
  }
}

bool TrackingLead::planDue() const { return t_ >= next_plan_ - kEps; }

std::optional<TeamPlan> TrackingLead::plan(const std::vector<Eigen::Vector2d>& positions,
                                           const std::vector<double>& headings) {
  if (positions.size() != active_.size() || headings.size() != active_.size())
    throw std::invalid_argument("lead: plan needs " + std::to_string(active_.size()) + " positions and headings, got " +
                                std::to_string(positions.size()) + " and " + std::to_string(headings.size()));
  while (next_plan_ <= t_ + kEps) next_plan_ += config_.planning_period_s;
  const std::vector<std::size_t> act = activeSensors();
  TeamPlanRequest request;
  request.t_s = t_;
  request.target = tracker_.state();
  request.filter = &tracker_.filter();
  for (std::size_t i : act) {
    if (!positions[i].allFinite() || !std::isfinite(headings[i]))
      throw std::invalid_argument("lead: non-finite position or heading of sensor " + std::to_string(i));
    request.uuv_positions.push_back(positions[i]);
    request.uuv_headings_rad.push_back(headings[i]);
  }
  request.uuv_speed_mps = config_.uuv_speed_mps;
  request.channel = &sensor_model_;
  request.boundary = &config_.boundary;
  request.rng = &planner_rng_;
  std::optional<TeamPlan> p = planner_->plan(request);
  if (!p) return std::nullopt;
  auto refuse = [this](const std::string& why) {
    ++counters_.rejected;
    ++counters_.rejected_plans;
    throw std::invalid_argument("planner '" + planner_->name() + "' " + why);
  };
  if (p->waypoints.size() != act.size())
    refuse("returned " + std::to_string(p->waypoints.size()) + " waypoint lists for " + std::to_string(act.size()) +
           " active UUVs");
  for (const auto& list : p->waypoints)
    for (const auto& w : list)
      if (!w.allFinite()) refuse("returned a non-finite waypoint");
  TeamPlan out;
  out.waypoints.assign(active_.size(), {});
  for (std::size_t j = 0; j < act.size(); ++j) out.waypoints[act[j]] = std::move(p->waypoints[j]);
  ++counters_.plans;
  return out;
}

double TrackingLead::sampleError(const Eigen::Vector2d& truth) {
  const double e = (tracker_.state().position - truth).norm();
  sq_error_sum_ += e * e;
  ++error_samples_;
  return e;
}

double TrackingLead::rmse() const { return error_samples_ > 0 ? std::sqrt(sq_error_sum_ / error_samples_) : 0.0; }

}  // namespace tracking_planner

#include "tracking_planner/tracking_mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracking_planner/tracking_vehicles.h"

namespace tracking_planner {
namespace {

const TrackingMissionConfig& validated(const TrackingMissionConfig& c) {
  c.validate();
  return c;
}

constexpr double kEps = 1e-9;

}  // namespace

TrackingMission::TrackingMission(const TrackingMissionConfig& config, std::uint64_t seed,
                                 std::shared_ptr<TrackingPlanner> planner,
                                 std::shared_ptr<const DetectionModel> detection)
    : config_(validated(config)),
      seed_(seed),
      lead_(config_, seed, std::move(planner), std::move(detection)),
      // the world draws with the lead's own detection model (the given one or its default)
      channel_(config_.acoustics, config_.channel, lead_.sensorModel().detectionPtr()),
      pcrlb_(config_.pcrlb),
      channel_rng_(deriveSeed(seed, SeedStream::kChannel)) {
  duration_ = lead_.duration();
  pos_ = config_.sensor_positions;
  heading_.assign(pos_.size(), 0.0);
  if (config_.solution == Solution::kUuv) {
    const vehicle_sims::UuvConfig ucfg = uuvModelConfig(config_);
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      // Dead reckoning is off: the generator is never drawn from.
      uuvs_.push_back(std::make_unique<vehicle_sims::Uuv>("uuv" + std::to_string(i + 1), ucfg,
                                                          sensorStartPose(config_, i), std::mt19937_64(i + 1)));
    }
  }
  target_ =
      std::make_unique<vehicle_sims::TargetVehicle>("target", targetModelConfig(config_), targetStartPose(config_));
  syncPoses();
  next_ping_ = config_.first_ping_s;
  next_sample_ = 0.0;
  applyLoss();
  doPlan();
  doSample();
}

void TrackingMission::syncPoses() {
  for (std::size_t i = 0; i < uuvs_.size(); ++i) {
    const auto& p = uuvs_[i]->truePose();
    pos_[i] = Eigen::Vector2d(p.x, p.y);
    heading_[i] = p.yaw;
  }
  const auto& tp = target_->truePose();
  const auto& tv = target_->trueTwist();
  target_pos_ = Eigen::Vector2d(tp.x, tp.y);
  target_vel_ = Eigen::Vector2d(tv.vx, tv.vy);
  target_yaw_ = tp.yaw;
}

void TrackingMission::applyLoss() {
  if (loss_applied_ || config_.lost_sensor < 0 || t_ < config_.lost_at_s - kEps) return;
  loss_applied_ = true;
  const int src = config_.lost_sensor;
  lead_.loseSensor(src);
  // Reports the lost UUV had not yet delivered to the lead are lost with it.
  const double t_loss = config_.lost_at_s;
  in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(),
                                  [&](const RangeReport& r) { return r.source == src && r.delivered_time_s > t_loss; }),
                   in_flight_.end());
  for (auto& o : pings_) {
    if (o.source == src && o.delivered && o.delivered_time_s > t_loss) o.delivered = false;
  }
}

void TrackingMission::stepVehicles(double t_next) {
  // Fixed-step models, as in vehicle_sim_node: state changes only at grid times.
  while (grid_t_ + kVehicleStepS <= t_next + kEps) {
    for (std::size_t i = 0; i < uuvs_.size(); ++i)
      if (lead_.sensorActive(i)) uuvs_[i]->step(kVehicleStepS);  // a lost UUV stops where it is
    target_->step(kVehicleStepS);
    grid_t_ += kVehicleStepS;
  }
  syncPoses();
}

void TrackingMission::advanceWorld(double t_next) {
  // A loss inside (t_, t_next] is applied exactly at lost_at_s: move up to it, then stop.
  if (!loss_applied_ && config_.lost_sensor >= 0 && t_next > config_.lost_at_s + kEps && t_ < config_.lost_at_s) {
    advanceWorld(config_.lost_at_s);
    applyLoss();
  }
  const double dt = t_next - t_;
  if (dt <= 0.0) return;
  stepVehicles(t_next);
  pcrlb_.predict(dt);
  t_ = t_next;
}

void TrackingMission::doPings() {
  const TargetTruth truth = extrapolatedTruth(target_pos_, target_vel_, target_yaw_, grid_t_);
  const Eigen::Vector2d lead = pos_[static_cast<std::size_t>(config_.lead_index)];
  std::vector<PcrlbRange> info;
  const Eigen::Vector2d pt = truth.position_at(t_);
  const double ht = truth.heading_at(t_);
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (!lead_.sensorActive(i)) continue;
    const bool is_lead = static_cast<int>(i) == config_.lead_index;
    PingOutcome o = channel_.ping(static_cast<int>(i), pos_[i], t_, truth, lead, is_lead, channel_rng_);
    pings_.push_back(o);
    if (o.delivered) {
      RangeReport r;
      r.source = o.source;
      r.source_position = o.source_position;
      r.ping_time_s = o.ping_time_s;
      r.reply_time_s = o.reply_time_s;
      r.delivered_time_s = o.delivered_time_s;
      r.detected = o.detected;
      r.range_m = o.detected ? o.range_m : 0.0;
      r.sigma_m = config_.channel.range_sigma_m;
      auto it = std::upper_bound(in_flight_.begin(), in_flight_.end(), r.delivered_time_s,
                                 [](double t, const RangeReport& x) { return t < x.delivered_time_s; });
      in_flight_.insert(it, r);
    }
    const double aspect = aspectAngleRad(pt.x(), pt.y(), ht, pos_[i].x(), pos_[i].y());
    info.push_back(
        {pos_[i], channel_.targetDetectionProbability((pt - pos_[i]).norm(), aspect), config_.channel.range_sigma_m});
  }
  pcrlb_.update(pt, info);
}

void TrackingMission::doPlan() {
  const auto plan = lead_.plan(pos_, heading_);
  if (!plan || uuvs_.empty()) return;
  for (std::size_t i = 0; i < uuvs_.size(); ++i) {
    if (!lead_.sensorActive(i)) continue;
    uuvs_[i]->setWaypoints(uuvWaypoints(config_, plan->waypoints[i]));
  }
}

void TrackingMission::doSample() {
  TrackingSample s;
  s.t_s = t_;
  s.truth = target_pos_ + target_vel_ * (t_ - grid_t_);
  const TrackerState e = lead_.tracker().state();
  s.estimate = e.position;
  s.error_m = lead_.sampleError(s.truth);
  s.pcrlb_m = pcrlb_.positionBoundM();
  s.est_speed_mps = e.speed_mps;
  s.est_heading_rad = e.heading_rad;
  s.fixes = e.num_updates + lead_.tracker().stats().reinits;
  if (time_first_fix_ < 0.0 && s.fixes > 0) time_first_fix_ = t_;
  s.sensors = pos_;
  samples_.push_back(std::move(s));
}

void TrackingMission::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("TrackingMission::step: dt_s must be finite and > 0");
  const double t_end = std::min(t_ + dt_s, duration_);
  while (t_ < t_end - kEps) {
    double t_event = std::min({next_ping_, lead_.nextPlanTime(), next_sample_});
    if (!in_flight_.empty()) t_event = std::min(t_event, in_flight_.front().delivered_time_s);
    const double t_next = std::max(std::min(t_end, t_event), t_);
    advanceWorld(t_next);
    t_ = t_next;
    applyLoss();
    // A bare step boundary is not an event: the lead only moves at event times so the
    // result (and the RNG stream) does not depend on the caller's step size.
    if (t_ < t_event - kEps) continue;
    while (!in_flight_.empty() && in_flight_.front().delivered_time_s <= t_ + kEps) {
      lead_.addReport(in_flight_.front(), t_);
      in_flight_.pop_front();
    }
    if (t_ >= next_ping_ - kEps) {
      doPings();
      next_ping_ += config_.ping_period_s;
    }
    lead_.advanceTo(t_);
    if (lead_.planDue()) doPlan();
    if (t_ >= next_sample_ - kEps) {
      next_sample_ += config_.sample_period_s;
      if (!samples_.empty() && samples_.back().t_s >= t_ - kEps) continue;
      doSample();
    }
  }
}

void TrackingMission::run() {
  while (!done()) step(1.0);
}

MissionSummary TrackingMission::summary() const {
  MissionSummary s;
  s.trial = config_.trial_id;
  s.solution = toString(config_.solution);
  s.planner = lead_.planner().name();
  s.seed = seed_;
  s.duration_s = t_;
  double sa = 0.0, sb = 0.0;
  for (const auto& x : samples_) {
    sa += x.error_m;
    sb += x.pcrlb_m * x.pcrlb_m;
  }
  const double n = std::max<std::size_t>(1, samples_.size());
  s.rmse_m = lead_.rmse();
  s.mean_error_m = sa / n;
  s.pcrlb_rmse_m = std::sqrt(sb / n);
  s.final_error_m = samples_.empty() ? 0.0 : samples_.back().error_m;
  s.time_first_fix_s = time_first_fix_;
  for (const auto& p : pings_) {
    ++s.pings;
    if (p.detected && !p.false_alarm) ++s.target_echoes;
    if (p.false_alarm) ++s.false_alarms;
    if (!p.detected) ++s.misses;
    if (p.delivered)
      ++s.delivered;
    else
      ++s.dropped;
  }
  s.tracker = lead_.tracker().stats();
  s.lead = lead_.counters();
  s.fault = lead_.fault();
  return s;
}

}  // namespace tracking_planner

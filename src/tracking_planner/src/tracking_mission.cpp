#include "tracking_planner/tracking_mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tracking_planner {
namespace {

std::uint64_t derive(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream)};
  std::uint32_t out[2];
  seq.generate(out, out + 2);
  return (static_cast<std::uint64_t>(out[0]) << 32) | out[1];
}

const MissionConfig& validated(const MissionConfig& c) {
  c.validate();
  return c;
}

std::shared_ptr<const DetectionModel> orDefault(std::shared_ptr<const DetectionModel> d,
                                                const MissionConfig& c) {
  return d ? d : makeInformationOptimalDetectionModel(c.detection_dof, c.detection_prior);
}

}  // namespace

TrackingMission::TrackingMission(const MissionConfig& config, std::uint64_t seed,
                                 std::shared_ptr<UuvMotionPolicy> policy,
                                 std::shared_ptr<const DetectionModel> detection)
    : config_(validated(config)),
      seed_(seed),
      policy_(policy ? std::move(policy) : std::make_shared<StationaryPolicy>()),
      channel_(config_.acoustics, config_.channel, orDefault(std::move(detection), config_)),
      target_(config_.trajectory, config_.target_speed_mps),
      tracker_(config_.tracker, derive(seed, 2)),
      pcrlb_(config_.pcrlb),
      channel_rng_(derive(seed, 1)),
      policy_rng_(derive(seed, 3)) {
  duration_ = std::min(config_.max_duration_s, target_.endTime());
  pos_ = config_.sensor_positions;
  heading_.assign(pos_.size(), 0.0);
  active_.assign(pos_.size(), true);
  plan_.assign(pos_.size(), {});
  next_ping_ = config_.first_ping_s;
  next_plan_ = 0.0;
  next_sample_ = 0.0;
  tracker_.reset(0.0);
  tracker_.setSensorModel(&channel_);
  policy_->reset(derive(seed, 4));
  applyLoss();
  doPlan();
  doSample();
}

std::vector<std::size_t> TrackingMission::activeSensors() const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < active_.size(); ++i)
    if (active_[i]) out.push_back(i);
  return out;
}

void TrackingMission::applyLoss() {
  if (loss_applied_ || config_.lost_sensor < 0 || t_ < config_.lost_at_s - 1e-9) return;
  loss_applied_ = true;
  const auto i = static_cast<std::size_t>(config_.lost_sensor);
  active_[i] = false;
  plan_[i].clear();
  // Reports the lost UUV had not yet delivered to the lead are lost with it.
  const int src = config_.lost_sensor;
  const double t_loss = config_.lost_at_s;
  in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(),
                                  [&](const RangeReport& r) {
                                    return r.source == src && r.delivered_time_s > t_loss;
                                  }),
                   in_flight_.end());
  for (auto& o : pings_) {
    if (o.source == src && o.delivered && o.delivered_time_s > t_loss) o.delivered = false;
  }
  tracker_.setExpectedReports(std::max(1, tracker_.config().expected_reports - 1));
}

void TrackingMission::advanceWorld(double t_next) {
  // A loss inside (t_, t_next] is applied exactly at lost_at_s: move up to it, then stop.
  if (!loss_applied_ && config_.lost_sensor >= 0 && t_next > config_.lost_at_s + 1e-9 &&
      t_ < config_.lost_at_s) {
    advanceWorld(config_.lost_at_s);
    applyLoss();
  }
  const double dt = t_next - t_;
  if (dt <= 0.0) return;
  if (config_.uuv_speed_mps > 0.0) {
    for (std::size_t i = 0; i < pos_.size(); ++i) {
      if (!active_[i]) continue;
      double budget = config_.uuv_speed_mps * dt;
      auto& q = plan_[i];
      while (budget > 0.0 && !q.empty()) {
        const Eigen::Vector2d d = q.front() - pos_[i];
        const double n = d.norm();
        if (n <= config_.waypoint_acceptance_m && q.size() > 1) {
          q.pop_front();
          continue;
        }
        if (n < 1e-9) {
          q.pop_front();
          continue;
        }
        heading_[i] = std::atan2(d.y(), d.x());
        const double s = std::min(budget, n);
        pos_[i] += d / n * s;
        budget -= s;
        if (s >= n) q.pop_front();
      }
    }
  }
  pcrlb_.predict(dt);
  t_ = t_next;
}

void TrackingMission::doPings() {
  TargetTruth truth;
  truth.position_at = [this](double t) { return target_.positionAt(t); };
  truth.heading_at = [this](double t) { return target_.headingAt(t); };
  const Eigen::Vector2d lead = pos_[config_.lead_index];
  std::vector<PcrlbRange> info;
  const Eigen::Vector2d pt = target_.positionAt(t_);
  const double ht = target_.headingAt(t_);
  for (std::size_t i = 0; i < pos_.size(); ++i) {
    if (!active_[i]) continue;
    const bool is_lead = static_cast<int>(i) == config_.lead_index;
    PingOutcome o = channel_.ping(static_cast<int>(i), pos_[i], t_, truth, lead, is_lead, channel_rng_);
    pings_.push_back(o);
    if (!o.delivered) continue;
    RangeReport r;
    r.cycle = cycle_;
    r.source = o.source;
    r.source_position = o.source_position;
    r.ping_time_s = o.ping_time_s;
    r.reply_time_s = o.reply_time_s;
    r.delivered_time_s = o.delivered_time_s;
    r.detected = o.detected;
    r.range_m = o.range_m;
    r.sigma_m = config_.channel.range_sigma_m;
    auto it = std::upper_bound(in_flight_.begin(), in_flight_.end(), r.delivered_time_s,
                               [](double t, const RangeReport& x) { return t < x.delivered_time_s; });
    in_flight_.insert(it, r);
    const double aspect = aspectAngleRad(pt.x(), pt.y(), ht, pos_[i].x(), pos_[i].y());
    info.push_back({pos_[i], channel_.targetDetectionProbability((pt - pos_[i]).norm(), aspect),
                    config_.channel.range_sigma_m});
  }
  pcrlb_.update(pt, info);
  ++cycle_;
}

void TrackingMission::doPlan() {
  const std::vector<std::size_t> act = activeSensors();
  PlanningContext ctx;
  ctx.t_s = t_;
  ctx.target = tracker_.state();
  ctx.filter = &tracker_.filter();
  for (std::size_t i : act) {
    ctx.uuv_positions.push_back(pos_[i]);
    ctx.uuv_headings_rad.push_back(heading_[i]);
  }
  ctx.uuv_speed_mps = config_.uuv_speed_mps;
  ctx.channel = &channel_;
  ctx.boundary = &config_.boundary;
  ctx.rng = &policy_rng_;
  auto p = policy_->plan(ctx);
  if (!p) return;
  if (p->waypoints.size() != act.size())
    throw std::invalid_argument("policy '" + policy_->name() + "' returned " +
                                std::to_string(p->waypoints.size()) + " waypoint lists for " +
                                std::to_string(act.size()) + " active UUVs");
  for (std::size_t j = 0; j < act.size(); ++j) {
    for (const auto& w : p->waypoints[j]) {
      if (!w.allFinite()) throw std::invalid_argument("policy '" + policy_->name() + "' returned a non-finite waypoint");
    }
    plan_[act[j]].assign(p->waypoints[j].begin(), p->waypoints[j].end());
  }
}

void TrackingMission::doSample() {
  MissionSample s;
  s.t_s = t_;
  s.truth = target_.positionAt(t_);
  const TrackerState e = tracker_.state();
  s.estimate = e.position;
  s.error_m = (s.estimate - s.truth).norm();
  s.pcrlb_m = pcrlb_.positionBoundM();
  s.est_speed_mps = e.speed_mps;
  s.est_heading_rad = e.heading_rad;
  const auto& st = tracker_.stats();
  s.fixes = e.num_updates + st.reinits;
  if (time_first_fix_ < 0.0 && s.fixes > 0) time_first_fix_ = t_;
  s.sensors = pos_;
  samples_.push_back(std::move(s));
}

void TrackingMission::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("TrackingMission::step: dt_s must be finite and > 0");
  const double t_end = std::min(t_ + dt_s, duration_);
  constexpr double kEps = 1e-9;
  while (t_ < t_end - kEps) {
    double t_event = std::min({next_ping_, next_plan_, next_sample_});
    if (!in_flight_.empty()) t_event = std::min(t_event, in_flight_.front().delivered_time_s);
    const double t_next = std::max(std::min(t_end, t_event), t_);
    advanceWorld(t_next);
    t_ = t_next;
    applyLoss();
    // A bare step boundary is not an event: the tracker only moves at event times so the
    // result (and the RNG stream) does not depend on the caller's step size.
    if (t_ < t_event - kEps) continue;
    while (!in_flight_.empty() && in_flight_.front().delivered_time_s <= t_ + kEps) {
      tracker_.addReport(in_flight_.front());
      in_flight_.pop_front();
    }
    if (t_ >= next_ping_ - kEps) {
      doPings();
      next_ping_ += config_.ping_period_s;
    }
    tracker_.advanceTo(t_);
    if (t_ >= next_plan_ - kEps) {
      doPlan();
      next_plan_ += config_.planning_period_s;
    }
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
  s.policy = policy_->name();
  s.seed = seed_;
  s.duration_s = t_;
  double se = 0.0, sa = 0.0, sb = 0.0;
  for (const auto& x : samples_) {
    se += x.error_m * x.error_m;
    sa += x.error_m;
    sb += x.pcrlb_m * x.pcrlb_m;
  }
  const double n = std::max<std::size_t>(1, samples_.size());
  s.rmse_m = std::sqrt(se / n);
  s.mean_error_m = sa / n;
  s.pcrlb_rmse_m = std::sqrt(sb / n);
  s.final_error_m = samples_.empty() ? 0.0 : samples_.back().error_m;
  s.time_first_fix_s = time_first_fix_;
  for (const auto& p : pings_) {
    ++s.pings;
    if (p.detected && !p.false_alarm) ++s.target_echoes;
    if (p.false_alarm) ++s.false_alarms;
    if (!p.detected) ++s.misses;
    if (p.delivered) ++s.delivered; else ++s.dropped;
  }
  s.tracker = tracker_.stats();
  return s;
}

}  // namespace tracking_planner

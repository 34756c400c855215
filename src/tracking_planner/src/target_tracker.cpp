#include "tracking_planner/target_tracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tracking_planner {

MeasurementMode measurementModeFromString(const std::string& s) {
  if (s == "trilateration") return MeasurementMode::kTrilateration;
  if (s == "ranges") return MeasurementMode::kRangeLikelihood;
  throw std::invalid_argument("tracker: unknown measurement mode '" + s + "' (expected trilateration | ranges)");
}

std::string toString(MeasurementMode m) { return m == MeasurementMode::kTrilateration ? "trilateration" : "ranges"; }

void TrackerConfig::validate() const {
  if (expected_reports < 1) throw std::invalid_argument("tracker: expected_reports must be >= 1");
  if (!(cycle_timeout_s > 0.0)) throw std::invalid_argument("tracker: cycle_timeout_s must be > 0");
  if (!(max_residual_sigma > 0.0)) throw std::invalid_argument("tracker: max_residual_sigma must be > 0");
  if (!(reinit_gate_sigma > 0.0)) throw std::invalid_argument("tracker: reinit_gate_sigma must be > 0");
  if (pair_confirmations < 2) throw std::invalid_argument("tracker: pair_confirmations must be >= 2");
  if (!prior_position.allFinite()) throw std::invalid_argument("tracker: prior_position not finite");
  if (!(prior_sigma_m > 0.0)) throw std::invalid_argument("tracker: prior_sigma_m must be > 0");
  trilateration.validate();
  filter.validate();
}

TargetTracker::TargetTracker(const TrackerConfig& config, std::uint64_t seed)
    : config_(config), filter_(config.filter, seed) {
  config_.validate();
  reset(0.0);
}

void TargetTracker::reset(double t0_s) {
  filter_.initialize(config_.prior_position, config_.prior_sigma_m, t0_s);
  filter_.resetVelocity();
  have_fix_ = false;
  has_pending_reinit_ = false;
  pending_pairs_.clear();
  pending_.clear();
  stats_ = TrackerStats();
}

void TargetTracker::setExpectedReports(int n) {
  if (n < 1) throw std::invalid_argument("tracker: expected_reports must be >= 1, got " + std::to_string(n));
  config_.expected_reports = n;
}

void TargetTracker::addReport(const RangeReport& r) {
  // 1e7 m (10,000 km) bounds every position and range far beyond any acoustic link, so that
  // squares and sums of them stay finite in the filter
  constexpr double kMaxDistanceM = 1e7;
  if (!r.source_position.allFinite() || !std::isfinite(r.range_m) || !(r.sigma_m > 0.0) || !std::isfinite(r.sigma_m) ||
      !std::isfinite(r.ping_time_s) || !std::isfinite(r.reply_time_s) || !std::isfinite(r.delivered_time_s))
    throw std::invalid_argument("tracker: report with a non-finite position, range, sigma or time, or sigma <= 0");
  if (r.source_position.cwiseAbs().maxCoeff() > kMaxDistanceM || std::abs(r.range_m) > kMaxDistanceM ||
      r.sigma_m > kMaxDistanceM)
    throw std::invalid_argument("tracker: report position, range or sigma beyond 1e7 m");
  if (r.detected && r.range_m < 0.0) throw std::invalid_argument("tracker: a detection with a negative range");
  ++stats_.reports;
  if (r.detected) ++stats_.detections;
  pending_[r.cycle].push_back(r);
}

void TargetTracker::advanceTo(double t_s) {
  // Fuse cycles in ping order once complete; a complete cycle is fused at its completion time.
  while (!pending_.empty()) {
    auto it = pending_.begin();
    const auto& reps = it->second;
    double last_delivery = 0.0;
    for (const auto& r : reps) last_delivery = std::max(last_delivery, r.delivered_time_s);
    const double timeout = reps.front().ping_time_s + config_.cycle_timeout_s;
    double t_fuse;
    if (static_cast<int>(reps.size()) >= config_.expected_reports) {
      t_fuse = last_delivery;
    } else if (t_s >= timeout) {
      t_fuse = std::max(timeout, last_delivery);
    } else {
      break;
    }
    if (t_fuse > t_s) break;
    const int cycle = it->first;
    fuseCycle(cycle, std::max(t_fuse, filter_.time()));
    pending_.erase(cycle);
  }
  if (t_s > filter_.time()) filter_.predictTo(t_s);
}

void TargetTracker::fuseCycle(int cycle, double t_fuse) {
  ++stats_.cycles;
  const auto& reps = pending_.at(cycle);
  filter_.predictTo(t_fuse);
  CycleRanges r;
  for (const auto& rep : reps) {
    if (!rep.detected) continue;
    r.anchors.push_back(rep.source_position);
    r.ranges.push_back(rep.range_m);
    r.obs.push_back({rep.source_position, rep.range_m, rep.sigma_m});
    r.t_meas += 0.5 * (rep.ping_time_s + rep.reply_time_s);  // reflection time
  }
  const bool sensor_model =
      config_.mode == MeasurementMode::kRangeLikelihood && config_.use_sensor_model && sensor_ != nullptr;
  if (r.anchors.empty() && !sensor_model) return;
  if (!r.anchors.empty()) r.t_meas /= static_cast<double>(r.anchors.size());
  const TrackerState s = filter_.state();
  const Eigen::Vector2d shift = config_.compensate_delay
                                    ? Eigen::Vector2d(s.velocity * std::max(0.0, t_fuse - r.t_meas))
                                    : Eigen::Vector2d::Zero();

  TrilaterationResult fix;
  bool fix_ok = threeRangeFix(r, shift, fix);
  const bool consistent_fix = fix_ok;  // a three-range fix passed the residual test
  if (fix_ok) {
    const FixVerdict v = placeFix(fix, t_fuse);
    if (v == FixVerdict::kReinitialized || v == FixVerdict::kDropped) return;
    fix_ok = v == FixVerdict::kUse;
  }

  // Ranges mode, two or more ranges but no consistent three-range fix: their rings' pairwise
  // intersections place the cloud as a fix would.
  if (config_.mode == MeasurementMode::kRangeLikelihood && config_.range_pair_fixes && !consistent_fix &&
      r.anchors.size() >= 2 && pairFix(reps, shift, s.heading_rad, t_fuse))
    return;
  // ... and until a first fix (three ranges, or a confirmed pair) the estimate is the prior, as
  // in the trilateration mode: 1 m rings against a 300 m cloud of 1000 particles leave a few
  // particles that happen to lie near one ring, often hundreds of metres from the target.
  if (config_.mode == MeasurementMode::kRangeLikelihood && config_.range_pair_fixes && !have_fix_ &&
      config_.reinit_on_first_fix)
    return;
  updateFilter(reps, r, shift, s.heading_rad, fix, fix_ok, sensor_model);
}

bool TargetTracker::threeRangeFix(const CycleRanges& r, const Eigen::Vector2d& shift, TrilaterationResult& fix) {
  if (r.anchors.size() < 3) return false;
  fix = trilaterate(r.anchors, r.ranges, config_.trilateration);
  if (!fix.ok()) {
    ++stats_.degenerate;
    return false;
  }
  if (fix.residual_rms_m > config_.max_residual_sigma * config_.trilateration.sigma_m) {
    ++stats_.rejected;  // inconsistent ranges (a false alarm among them)
    return false;
  }
  fix.position += shift;
  return true;
}

TargetTracker::FixVerdict TargetTracker::placeFix(const TrilaterationResult& fix, double t_fuse) {
  // The gates below look at the cloud itself (nearest particle): draw the motion since the
  // last update first, as an update would (the draw depends on the event sequence only).
  filter_.applyMotion();
  const bool first = !have_fix_ && config_.reinit_on_first_fix;
  const double m2 = filter_.mahalanobis2(fix.position, fix.covariance);
  // "Far": outside the Gaussian gate of the cloud, or no particle can explain the fix (a
  // sparse cloud tail: the update would leave every weight at the clutter level).
  const double fix_sigma = std::sqrt(fix.covariance.eigenvalues().real().maxCoeff() +
                                     config_.filter.init_sigma_m * config_.filter.init_sigma_m);
  const bool far = m2 > config_.reinit_gate_sigma * config_.reinit_gate_sigma ||
                   filter_.nearestParticleDistance(fix.position) > config_.reinit_gate_sigma * fix_sigma;
  if (!(first || far)) {
    has_pending_reinit_ = false;
    pending_pairs_.clear();
    have_fix_ = true;
    return FixVerdict::kUse;
  }
  // A fix far outside the cloud re-initialises only when confirmed by a second one that
  // is consistent with it (reachable at max speed): one false-alarm fix must not move
  // the track (2-of-2 confirmation; the very first fix re-initialises directly).
  const double reach = config_.filter.max_speed_mps * (t_fuse - pending_reinit_t_) +
                       config_.reinit_gate_sigma * config_.trilateration.sigma_m;
  const bool confirmed = (has_pending_reinit_ && (fix.position - pending_reinit_).norm() <= reach) ||
                         pendingSupport(fix.position, t_fuse) > 0;
  if (first || confirmed) {
    filter_.reinitialize(fix.position, config_.filter.init_sigma_m, t_fuse);
    ++stats_.reinits;
    have_fix_ = true;
    has_pending_reinit_ = false;
    pending_pairs_.clear();
    ++stats_.fixes;
    return FixVerdict::kReinitialized;
  }
  has_pending_reinit_ = true;
  pending_reinit_ = fix.position;
  pending_reinit_t_ = t_fuse;
  ++stats_.rejected;
  if (config_.mode == MeasurementMode::kTrilateration) return FixVerdict::kDropped;
  have_fix_ = true;
  return FixVerdict::kRangesOnly;  // ranges mode: still fuse the ranges, but not as a fix for v-hat
}

void TargetTracker::updateFilter(const std::vector<RangeReport>& reps, CycleRanges& r, const Eigen::Vector2d& shift,
                                 double heading_rad, const TrilaterationResult& fix, bool fix_ok, bool sensor_model) {
  if (config_.mode == MeasurementMode::kTrilateration) {
    if (!fix_ok) return;
    filter_.updatePosition(fix.position, fix.covariance);
    ++stats_.fixes;
  } else if (sensor_model) {
    filter_.applyMotion();  // the cloud at t_fuse, before its likelihoods are computed
    const Eigen::ArrayXd& px = filter_.particlesX();
    const Eigen::ArrayXd& py = filter_.particlesY();
    std::vector<double> log_lik(static_cast<std::size_t>(px.size()), 0.0);
    for (std::size_t i = 0; i < log_lik.size(); ++i) {
      const Eigen::Index k = static_cast<Eigen::Index>(i);
      log_lik[i] = cycleLogLikelihood(reps, shift, heading_rad, px[k], py[k]);
    }
    // v-hat only from cycles with a consistent 3-range fix: range-only and miss-only updates
    // move a multimodal cloud, which the running average would mistake for target motion.
    filter_.updateLogLikelihood(log_lik, fix_ok);
    ++stats_.range_updates;
    if (fix_ok) ++stats_.fixes;
  } else {
    for (auto& o : r.obs) o.source += shift;  // equivalent to shifting the target by v-hat dt
    filter_.updateRanges(r.obs);
    ++stats_.range_updates;
    if (fix_ok) ++stats_.fixes;
  }
}

double TargetTracker::cycleLogLikelihood(const std::vector<RangeReport>& reps, const Eigen::Vector2d& shift,
                                         double heading_rad, double x, double y) const {
  constexpr double kTwoPi = 6.283185307179586;
  double ll = 0.0;
  if (boundary_ != nullptr && boundary_->vertices.size() >= 3 && !boundary_->contains(Eigen::Vector2d(x, y)))
    ll = std::log(1e-12);  // on land
  if (!(config_.use_sensor_model && sensor_ != nullptr)) {
    // The Gaussian + uniform clutter mixture of ParticleFilter::updateRanges (detections only).
    const double eps = config_.filter.outlier_probability;
    for (const auto& r : reps) {
      if (!r.detected) continue;
      const Eigen::Vector2d src = r.source_position + shift;
      const double e = (std::hypot(x - src.x(), y - src.y()) - r.range_m) / r.sigma_m;
      ll += std::log((1.0 - eps) / (std::sqrt(kTwoPi) * r.sigma_m) * std::exp(-0.5 * e * e) +
                     eps / config_.filter.outlier_extent_m + 1e-300);
    }
    return ll;
  }
  const double max_r = sensor_->config().max_range_m;
  for (const auto& r : reps) {
    const Eigen::Vector2d src = r.source_position + shift;
    const double norm = 1.0 / (std::sqrt(kTwoPi) * r.sigma_m);
    const double d = std::hypot(x - src.x(), y - src.y());
    const double aspect = aspectAngleRad(x, y, heading_rad, src.x(), src.y());
    const DetectionOperatingPoint op = sensor_->detection().operatingPoint(sensor_->acoustics().activeSnrDb(d, aspect));
    const double p_t = std::max(0.0, op.p_d - op.p_f);
    double lik;
    if (r.detected) {
      const double e = (d - r.range_m) / r.sigma_m;
      lik = p_t * norm * std::exp(-0.5 * e * e) + op.p_f / max_r;
    } else {
      lik = 1.0 - p_t - op.p_f;
    }
    ll += std::log(std::max(lik, 1e-12));
  }
  return ll;
}

int TargetTracker::pendingSupport(const Eigen::Vector2d& p, double t_fuse, long sources) const {
  const double dt = t_fuse - pending_pairs_t_;
  if (pending_pairs_.empty() || dt > 3.0 * config_.cycle_timeout_s) return 0;
  const double reach = config_.filter.max_speed_mps * dt + config_.reinit_gate_sigma * config_.trilateration.sigma_m;
  int best = 0;
  for (const auto& q : pending_pairs_)
    if ((sources < 0 || q.sources == sources) && (p - q.position).norm() <= reach) best = std::max(best, q.support);
  return best;
}

struct TargetTracker::PairCandidate {
  Eigen::Vector2d position;
  Eigen::Matrix2d covariance;
  double log_mass = 0.0;
  std::size_t pair = 0;  ///< which pair of rings (its two solutions are mirror images)
  long sources = 0;      ///< which pair of sensors (a * 2^20 + b)
};

double TargetTracker::candidateSigma(const PairCandidate& c) const {
  const double init_var = config_.filter.init_sigma_m * config_.filter.init_sigma_m;
  return std::sqrt(c.covariance.eigenvalues().real().maxCoeff() + init_var);
}

bool TargetTracker::pairFix(const std::vector<RangeReport>& reps, const Eigen::Vector2d& shift, double heading_rad,
                            double t_fuse) {
  std::vector<PairCandidate> cands = pairCandidates(reps, shift);
  if (cands.empty()) return false;
  // The gates below look at the cloud itself, as for a three-range fix.
  filter_.applyMotion();
  if (!confirmPairCandidates(cands, t_fuse)) return false;
  reinitializeFromPairs(cands, reps, shift, heading_rad, t_fuse);
  return true;
}

std::vector<TargetTracker::PairCandidate> TargetTracker::pairCandidates(const std::vector<RangeReport>& reps,
                                                                        const Eigen::Vector2d& shift) const {
  std::vector<const RangeReport*> det;
  for (const auto& r : reps)
    if (r.detected) det.push_back(&r);
  std::vector<PairCandidate> cands;
  std::size_t pair = 0;
  for (std::size_t a = 0; a < det.size(); ++a) {
    for (std::size_t b = a + 1; b < det.size(); ++b, ++pair) {
      for (const auto& p : ringIntersections(det[a]->source_position + shift, det[a]->range_m,
                                             det[b]->source_position + shift, det[b]->range_m, config_.trilateration))
        if (boundary_ == nullptr || boundary_->vertices.size() < 3 || boundary_->contains(p.position))
          cands.push_back({p.position, p.covariance, 0.0, pair,
                           static_cast<long>(det[a]->source) * (1L << 20) + det[b]->source});  // not on land
    }
  }
  return cands;
}

bool TargetTracker::confirmPairCandidates(std::vector<PairCandidate>& cands, double t_fuse) {
  const double gate = config_.reinit_gate_sigma;
  // Before the first fix the cloud is the prior: a pair's candidates start it once the next
  // cycle's confirm them (2-of-2, as a far three-range fix); later, a chain of
  // pair_confirmations far cycles re-draws it (one false-alarm ring per cycle crosses a true
  // ring somewhere, so a lone far pair is weak evidence).
  const bool first = !have_fix_ && config_.reinit_on_first_fix;
  const int needed = first ? 2 : config_.pair_confirmations;
  // Explained: some candidate inside the cloud's Gaussian gate with a particle near it.
  for (const auto& c : cands) {
    if (first) break;
    if (filter_.mahalanobis2(c.position, c.covariance) <= gate * gate &&
        filter_.nearestParticleDistance(c.position) <= gate * candidateSigma(c)) {
      pending_pairs_.clear();
      has_pending_reinit_ = false;
      return false;
    }
  }
  // Every candidate is far from the cloud: a false alarm among the ranges, or a lost cloud.
  // Re-draw only when a chain of far cycles (or a far three-range fix) confirms some.
  std::vector<PairCandidate> confirmed;
  std::vector<PendingCandidate> next;
  const double reach_fix =
      config_.filter.max_speed_mps * (t_fuse - pending_reinit_t_) + gate * config_.trilateration.sigma_m;
  for (const auto& c : cands) {
    // A chain links the same two sensors' rings: false-alarm rings crossing one true ring
    // (every far cycle's candidates lie on it) would otherwise chain by chance.
    int support = 1 + pendingSupport(c.position, t_fuse, c.sources);
    if (has_pending_reinit_ && t_fuse - pending_reinit_t_ <= 3.0 * config_.cycle_timeout_s &&
        (c.position - pending_reinit_).norm() <= reach_fix)
      support = std::max(support, needed);
    if (support >= needed) confirmed.push_back(c);
    next.push_back({c.position, support, c.sources});
  }
  if (confirmed.empty()) {
    pending_pairs_.swap(next);
    pending_pairs_t_ = t_fuse;
    return false;
  }
  cands.swap(confirmed);
  return true;
}

void TargetTracker::reinitializeFromPairs(std::vector<PairCandidate>& cands, const std::vector<RangeReport>& reps,
                                          const Eigen::Vector2d& shift, double heading_rad, double t_fuse) {
  const double gate = config_.reinit_gate_sigma;
  const double init_var = config_.filter.init_sigma_m * config_.filter.init_sigma_m;
  // Posterior mass of each candidate (Laplace): the cycle's likelihood at it x the cloud's
  // Gaussian prior predictive there x sqrt(det) of its covariance.
  const TrackerState s = filter_.state();
  for (auto& c : cands) {
    const Eigen::Matrix2d p = s.position_covariance + c.covariance + init_var * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d d = c.position - s.position;
    const Eigen::LDLT<Eigen::Matrix2d> ldlt(p);
    c.log_mass = cycleLogLikelihood(reps, shift, heading_rad, c.position.x(), c.position.y()) -
                 0.5 * d.dot(ldlt.solve(d)) - 0.5 * std::log(p.determinant()) +
                 0.5 * std::log(c.covariance.determinant());
  }
  std::stable_sort(cands.begin(), cands.end(),
                   [](const PairCandidate& a, const PairCandidate& b) { return a.log_mass > b.log_mass; });
  // The same point from several pairs (three consistent rings of a degenerate geometry): once.
  // A pair's own two solutions are both kept however close (near-collinear sources): which
  // one is the target is for the later cycles to tell.
  std::vector<Eigen::Vector2d> means;
  std::vector<double> log_w;
  std::vector<std::size_t> pairs;
  for (const auto& c : cands) {
    bool dup = false;
    for (std::size_t k = 0; k < means.size(); ++k)
      dup = dup || (pairs[k] != c.pair && (c.position - means[k]).norm() <= gate * candidateSigma(c));
    if (dup) continue;
    means.push_back(c.position);
    log_w.push_back(c.log_mass);
    pairs.push_back(c.pair);
  }
  // Components below one particle's share are dropped (they would get 0 or 1 particle).
  std::vector<double> w;
  std::vector<Eigen::Vector2d> kept;
  double total = 0.0;
  for (double l : log_w) total += std::exp(l - log_w.front());
  for (std::size_t k = 0; k < means.size(); ++k) {
    const double wk = std::exp(log_w[k] - log_w.front()) / total;
    if (k == 0 || wk >= 1.0 / config_.filter.num_particles) {
      kept.push_back(means[k]);
      w.push_back(wk);
    }
  }
  filter_.reinitializeMixture(kept, w, config_.filter.init_sigma_m, t_fuse);
  ++stats_.reinits;
  ++stats_.pair_reinits;
  have_fix_ = true;
  has_pending_reinit_ = false;
  pending_pairs_.clear();
}

}  // namespace tracking_planner

#include "tracking_planner/particle_filter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include "vehicle_sims/angles.h"

namespace tracking_planner {
namespace {
using vehicle_sims::kPi;

void require(bool ok, const char* field, double value, const char* what) {
  if (!ok) {
    std::ostringstream os;
    os << "particle_filter: '" << field << "' " << what << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

MotionModel motionModelFromString(const std::string& s) {
  if (s == "running_average") return MotionModel::kRunningAverage;
  if (s == "constant_velocity") return MotionModel::kConstantVelocity;
  throw std::invalid_argument("particle_filter: 'motion_model' must be running_average or constant_velocity, got '" +
                              s + "'");
}

std::string toString(MotionModel m) {
  return m == MotionModel::kConstantVelocity ? "constant_velocity" : "running_average";
}

void ParticleFilterConfig::validate() const {
  require(num_particles >= 1, "num_particles", num_particles, "must be >= 1");
  require(init_sigma_m > 0.0 && std::isfinite(init_sigma_m), "init_sigma_m", init_sigma_m, "must be > 0");
  require(position_diffusion_m_per_sqrt_s >= 0.0 && std::isfinite(position_diffusion_m_per_sqrt_s),
          "position_diffusion_m_per_sqrt_s", position_diffusion_m_per_sqrt_s, "must be >= 0");
  require(velocity_sigma_mps >= 0.0, "velocity_sigma_mps", velocity_sigma_mps, "must be >= 0");
  require(unknown_velocity_sigma_mps >= 0.0, "unknown_velocity_sigma_mps", unknown_velocity_sigma_mps, "must be >= 0");
  require(velocity_window_s > 0.0, "velocity_window_s", velocity_window_s, "must be > 0");
  require(min_velocity_baseline_s > 0.0 && min_velocity_baseline_s <= velocity_window_s, "min_velocity_baseline_s",
          min_velocity_baseline_s, "must be in (0, velocity_window_s]");
  require(max_speed_mps > 0.0, "max_speed_mps", max_speed_mps, "must be > 0");
  require(resample_ess_fraction >= 0.0 && resample_ess_fraction <= 1.0, "resample_ess_fraction", resample_ess_fraction,
          "must be in [0, 1]");
  require(outlier_probability >= 0.0 && outlier_probability < 1.0, "outlier_probability", outlier_probability,
          "must be in [0, 1)");
  require(outlier_extent_m > 0.0, "outlier_extent_m", outlier_extent_m, "must be > 0");
  if (motion_model != MotionModel::kRunningAverage && motion_model != MotionModel::kConstantVelocity)
    throw std::invalid_argument("particle_filter: 'motion_model' is not a known motion model");
  require(cv_accel_psd_m2_s3 >= 0.0 && std::isfinite(cv_accel_psd_m2_s3), "cv_accel_psd_m2_s3", cv_accel_psd_m2_s3,
          "must be finite and >= 0");
  require(cv_initial_velocity_sigma_mps >= 0.0 && std::isfinite(cv_initial_velocity_sigma_mps),
          "cv_initial_velocity_sigma_mps", cv_initial_velocity_sigma_mps, "must be finite and >= 0");
}

ParticleFilter::ParticleFilter(const ParticleFilterConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {
  config_.validate();
  const Eigen::Index n = config_.num_particles;
  x_.setZero(n);
  y_.setZero(n);
  w_.setConstant(n, 1.0 / static_cast<double>(n));
  ll_.setZero(n);
  nx_.setZero(n);
  ny_.setZero(n);
  if (constantVelocity()) {
    vx_.setZero(n);
    vy_.setZero(n);
    nvx_.setZero(n);
    nvy_.setZero(n);
  }
  // The velocity window holds one entry per update; reserve for a dense (1 s) update rate.
  history_.reserve(static_cast<std::size_t>(config_.velocity_window_s) + 16);
}

void ParticleFilter::drawStandardNormals() {
  boost::random::normal_distribution<double> n01(0.0, 1.0);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    nx_[i] = n01(rng_);
    ny_[i] = n01(rng_);
  }
}

void ParticleFilter::drawVelocities(const Eigen::Vector2d& mean, double sigma) {
  boost::random::normal_distribution<double> n01(0.0, 1.0);
  for (Eigen::Index i = 0; i < vx_.size(); ++i) {
    nvx_[i] = n01(rng_);
    nvy_[i] = n01(rng_);
  }
  vx_ = mean.x() + sigma * nvx_;
  vy_ = mean.y() + sigma * nvy_;
}

void ParticleFilter::initialize(const Eigen::Vector2d& mean, double sigma_m, double t_s) {
  if (!mean.allFinite()) throw std::invalid_argument("particle_filter: initialize mean is not finite");
  require(sigma_m > 0.0 && std::isfinite(sigma_m), "sigma_m", sigma_m, "must be > 0");
  require(std::isfinite(t_s), "t_s", t_s, "must be finite");
  // constant_velocity: the replaced cloud's weighted velocity, taken before it is redrawn
  const Eigen::Vector2d v0 = constantVelocity() && velocity_known_ ? velocityEstimate() : Eigen::Vector2d::Zero();
  drawStandardNormals();
  x_ = mean.x() + sigma_m * nx_;
  y_ = mean.y() + sigma_m * ny_;
  if (constantVelocity()) drawVelocities(v0, config_.cv_initial_velocity_sigma_mps);
  w_.setConstant(1.0 / static_cast<double>(x_.size()));
  weights_uniform_ = true;
  t_s_ = t_s;
  t_applied_ = t_s;
  initialized_ = true;
  drawJitter();
}

void ParticleFilter::reinitialize(const Eigen::Vector2d& mean, double sigma_m, double t_s) {
  initialize(mean, sigma_m, t_s);
  if (constantVelocity()) return;  // no history; velocities drawn by initialize()
  history_.clear();
  velocity_.setZero();
  velocity_known_ = false;
  force_record_ = true;
  recordEstimate();
  force_record_ = false;
  drawJitter();
}

void ParticleFilter::reinitializeMixture(const std::vector<Eigen::Vector2d>& means, const std::vector<double>& weights,
                                         double sigma_m, double t_s) {
  if (means.empty() || means.size() != weights.size())
    throw std::invalid_argument("particle_filter: reinitializeMixture needs one weight per mean (and >= 1 mean)");
  double total = 0.0;
  for (std::size_t k = 0; k < means.size(); ++k) {
    if (!means[k].allFinite()) throw std::invalid_argument("particle_filter: reinitializeMixture mean is not finite");
    require(std::isfinite(weights[k]) && weights[k] >= 0.0, "weights", weights[k], "must be finite and >= 0");
    total += weights[k];
  }
  require(total > 0.0 && std::isfinite(total), "weights (sum)", total, "must be > 0");
  require(sigma_m > 0.0 && std::isfinite(sigma_m), "sigma_m", sigma_m, "must be > 0");
  require(std::isfinite(t_s), "t_s", t_s, "must be finite");
  const int n = config_.num_particles;
  const Eigen::Vector2d v0 = constantVelocity() && velocity_known_ ? velocityEstimate() : Eigen::Vector2d::Zero();
  drawStandardNormals();
  // Systematic allotment: particle i goes to the component whose cumulative weight first
  // exceeds u0 + i / N.
  std::uniform_real_distribution<double> u01(0.0, 1.0 / n);
  const double u0 = u01(rng_);
  std::size_t k = 0;
  double cum = weights[0] / total;
  std::size_t used = 0, last = means.size();
  for (int i = 0; i < n; ++i) {
    const double u = u0 + static_cast<double>(i) / n;
    while (u > cum && k + 1 < means.size()) cum += weights[++k] / total;
    if (k != last) {
      ++used;
      last = k;
    }
    x_[i] = means[k].x() + sigma_m * nx_[i];
    y_[i] = means[k].y() + sigma_m * ny_[i];
  }
  if (constantVelocity()) drawVelocities(v0, config_.cv_initial_velocity_sigma_mps);
  w_.setConstant(1.0 / static_cast<double>(n));
  weights_uniform_ = true;
  t_s_ = t_s;
  t_applied_ = t_s;
  initialized_ = true;
  if (constantVelocity()) return;  // no history (see reinitialize())
  history_.clear();
  velocity_.setZero();
  velocity_known_ = false;
  if (used == 1) {
    force_record_ = true;
    recordEstimate();
    force_record_ = false;
  }
  drawJitter();
}

void ParticleFilter::resetVelocity() {
  applyMotion();  // the interval so far moved with the old v-hat and jitter
  if (constantVelocity()) {
    drawVelocities(Eigen::Vector2d::Zero(), config_.cv_initial_velocity_sigma_mps);
    velocity_known_ = false;
    cv_has_first_update_ = false;
    return;
  }
  history_.clear();
  velocity_.setZero();
  velocity_known_ = false;
  drawJitter();
}

void ParticleFilter::drawJitter() {
  // The jitter itself is drawn with the diffusion when the interval's motion is applied.
  jitter_sigma_ = velocity_known_ ? config_.velocity_sigma_mps : config_.unknown_velocity_sigma_mps;
}

void ParticleFilter::predictTo(double t_s) {
  require(std::isfinite(t_s), "t_s", t_s, "must be finite");
  if (t_s < t_s_ - 1e-9) {
    std::ostringstream os;
    os << "particle_filter: predictTo(" << t_s << ") is before the filter time " << t_s_;
    throw std::invalid_argument(os.str());
  }
  t_s_ = std::max(t_s, t_s_);
}

Eigen::Vector2d ParticleFilter::pendingDrift() const {
  // constant_velocity: the weighted mean of the particles' drifts v_i dt (weights are fixed
  // between updates)
  if (constantVelocity()) return velocityEstimate() * (t_s_ - t_applied_);
  return velocity_ * (t_s_ - t_applied_);  // Eqs. 5.1-5.2: v-hat ts (cos h-hat, sin h-hat)
}

double ParticleFilter::pendingVariance() const {
  const double dt = t_s_ - t_applied_;
  const double q = config_.position_diffusion_m_per_sqrt_s;
  if (constantVelocity()) return config_.cv_accel_psd_m2_s3 * dt * dt * dt / 3.0 + q * q * dt;
  return jitter_sigma_ * jitter_sigma_ * dt * dt + q * q * dt;
}

Eigen::Vector2d ParticleFilter::velocityEstimate() const {
  if (constantVelocity()) return Eigen::Vector2d((w_ * vx_).sum(), (w_ * vy_).sum());
  return velocity_;
}

void ParticleFilter::applyConstantVelocityMotion(double dt) {
  // Cholesky factor of the per-axis (p, v) noise covariance
  // [[q dt^3/3 + d^2 dt, q dt^2/2], [q dt^2/2, q dt]]
  const double q = config_.cv_accel_psd_m2_s3;
  const double d = config_.position_diffusion_m_per_sqrt_s;
  const double ppp = q * dt * dt * dt / 3.0 + d * d * dt;
  const double l11 = std::sqrt(ppp);
  const double l21 = l11 > 0.0 ? q * dt * dt / 2.0 / l11 : 0.0;
  const double l22 = std::sqrt(std::max(q * dt - l21 * l21, 0.0));
  boost::random::normal_distribution<double> n01(0.0, 1.0);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    nx_[i] = n01(rng_);
    ny_[i] = n01(rng_);
    nvx_[i] = n01(rng_);
    nvy_[i] = n01(rng_);
  }
  x_ += vx_ * dt + l11 * nx_;
  y_ += vy_ * dt + l11 * ny_;
  vx_ += l21 * nx_ + l22 * nvx_;
  vy_ += l21 * ny_ + l22 * nvy_;
}

void ParticleFilter::applyMotion() {
  if (!(t_s_ > t_applied_)) return;
  if (constantVelocity()) {
    applyConstantVelocityMotion(t_s_ - t_applied_);
    t_applied_ = t_s_;
    return;
  }
  const Eigen::Vector2d drift = pendingDrift();
  const double var = pendingVariance();
  if (var > 0.0) {
    const double s = std::sqrt(var);
    drawStandardNormals();
    x_ += drift.x() + s * nx_;
    y_ += drift.y() + s * ny_;
  } else {
    x_ += drift.x();
    y_ += drift.y();
  }
  t_applied_ = t_s_;
}

void ParticleFilter::updatePosition(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) {
  if (!z.allFinite() || !cov.allFinite())
    throw std::invalid_argument("particle_filter: updatePosition z/cov not finite");
  Eigen::LLT<Eigen::Matrix2d> llt(cov);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("particle_filter: updatePosition cov is not positive definite");
  applyMotion();
  const Eigen::Matrix2d inv = cov.inverse();
  const double norm = 1.0 / (2.0 * kPi * std::sqrt(cov.determinant()));
  const double eps = config_.outlier_probability;
  const double clutter = eps / (config_.outlier_extent_m * config_.outlier_extent_m);
  // Mahalanobis^2 d' inv d with d = particle - z, then the Gaussian-plus-clutter mixture.
  nx_ = x_ - z.x();
  ny_ = y_ - z.y();
  ll_ = nx_ * (inv(0, 0) * nx_ + inv(0, 1) * ny_) + ny_ * (inv(1, 0) * nx_ + inv(1, 1) * ny_);
  ll_ = (1.0 - eps) * norm * (-0.5 * ll_).exp() + (clutter + 1e-300);
  finishUpdateLikelihood();
}

void ParticleFilter::updateRanges(const std::vector<RangeObservation>& ranges) {
  if (ranges.empty()) return;
  for (const auto& r : ranges) {
    if (!r.source.allFinite() || !std::isfinite(r.range_m) || !(r.sigma_m > 0.0))
      throw std::invalid_argument("particle_filter: updateRanges observation not finite / sigma <= 0");
  }
  const double eps = config_.outlier_probability;
  const double clutter = eps / config_.outlier_extent_m;
  applyMotion();
  ll_.setZero();
  for (const auto& r : ranges) {
    const double norm = 1.0 / (std::sqrt(2.0 * kPi) * r.sigma_m);
    const double inv_var = 1.0 / (r.sigma_m * r.sigma_m);
    // range error e = |particle - source| - r
    nx_ = ((x_ - r.source.x()).square() + (y_ - r.source.y()).square()).sqrt() - r.range_m;
    ll_ += ((1.0 - eps) * norm * (-0.5 * inv_var * nx_.square()).exp() + (clutter + 1e-300)).log();
  }
  finishUpdate();
}

void ParticleFilter::updateLogLikelihood(const std::vector<double>& log_lik, bool record_velocity) {
  if (log_lik.size() != static_cast<std::size_t>(x_.size()))
    throw std::invalid_argument("particle_filter: updateLogLikelihood needs one value per particle");
  for (double l : log_lik) {
    if (std::isnan(l)) throw std::invalid_argument("particle_filter: updateLogLikelihood got NaN");
  }
  applyMotion();  // a no-op when the caller applied it before computing log_lik
  ll_ = Eigen::Map<const Eigen::ArrayXd>(log_lik.data(), x_.size());
  finishUpdate(record_velocity);
}

void ParticleFilter::finishUpdateLikelihood() {
  // ll_ holds likelihoods (> 0, floored by the clutter term): after resampling (equal
  // weights) the posterior weights are l_i / sum l; otherwise go through the logarithm.
  if (weights_uniform_) {
    w_ = ll_ / ll_.sum();
    finishWeights(true);
  } else {
    ll_ = ll_.log();
    finishUpdate(true);
  }
}

void ParticleFilter::finishUpdate(bool record_velocity) {
  // log w_i + log l_i, normalised by its maximum.
  if (weights_uniform_) {
    ll_ += std::log(std::max(w_[0], 1e-300));
  } else {
    ll_ += w_.max(1e-300).log();
  }
  const double max_lw = ll_.maxCoeff();
  w_ = (ll_ - max_lw).exp();
  w_ /= w_.sum();
  finishWeights(record_velocity);
}

void ParticleFilter::finishWeights(bool record_velocity) {
  weights_uniform_ = false;
  ++num_updates_;
  if (record_velocity) recordEstimate();
  if (effectiveSampleSize() < config_.resample_ess_fraction * config_.num_particles + 1e-9) {
    systematicResample();
  }
  drawJitter();
}

void ParticleFilter::systematicResample() {
  const int n = config_.num_particles;
  std::uniform_real_distribution<double> u01(0.0, 1.0 / n);
  const double u0 = u01(rng_);
  double cum = w_[0];
  int j = 0;
  for (int i = 0; i < n; ++i) {
    const double u = u0 + static_cast<double>(i) / n;
    while (u > cum && j < n - 1) cum += w_[++j];
    nx_[i] = x_[j];
    ny_[i] = y_[j];
    if (constantVelocity()) {
      nvx_[i] = vx_[j];
      nvy_[i] = vy_[j];
    }
  }
  x_.swap(nx_);
  y_.swap(ny_);
  if (constantVelocity()) {
    vx_.swap(nvx_);
    vy_.swap(nvy_);
  }
  w_.setConstant(1.0 / n);
  weights_uniform_ = true;
}

void ParticleFilter::recordConstantVelocityUpdate() {
  // The weighted velocity counts as known once fixes span min_velocity_baseline_s.
  if (!cv_has_first_update_) {
    cv_has_first_update_ = true;
    cv_first_update_t_ = t_s_;
  }
  if (t_s_ - cv_first_update_t_ >= config_.min_velocity_baseline_s) velocity_known_ = true;
}

void ParticleFilter::recordEstimate() {
  if (constantVelocity()) {
    recordConstantVelocityUpdate();
    return;
  }
  const Eigen::Vector2d m = mean();
  // An estimate implying a speed above max_speed since the last recorded one is a jump of a
  // multimodal posterior (e.g. onto a false-alarm range), not target motion: keep it out of
  // the running average (re-initialisations bypass this, see reinitialize()).
  if (!history_.empty() && !force_record_) {
    const double dt = t_s_ - history_.back().first;
    if (dt > 0.0 && (m - history_.back().second).norm() > config_.max_speed_mps * dt) return;
  }
  history_.emplace_back(t_s_, m);
  std::size_t drop = 0;
  while (history_.size() - drop > 2 && history_[drop].first < t_s_ - config_.velocity_window_s) ++drop;
  if (drop > 0) history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(drop));
  updateVelocity();
}

void ParticleFilter::updateVelocity() {
  // Running average of the estimate's velocity over the window: the least-squares slope of
  // the estimate history (equal to the time-weighted mean of the per-update velocities for
  // two points, less sensitive to one noisy estimate for more).
  if (history_.size() < 2) return;
  const double span = history_.back().first - history_.front().first;
  if (span < config_.min_velocity_baseline_s) return;
  double tm = 0.0;
  Eigen::Vector2d pm = Eigen::Vector2d::Zero();
  for (const auto& h : history_) {
    tm += h.first;
    pm += h.second;
  }
  tm /= history_.size();
  pm /= history_.size();
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& h : history_) {
    stt += (h.first - tm) * (h.first - tm);
    stp += (h.first - tm) * (h.second - pm);
  }
  if (!(stt > 0.0)) return;
  Eigen::Vector2d v = stp / stt;
  const double speed = v.norm();
  if (speed > config_.max_speed_mps) v *= config_.max_speed_mps / speed;
  velocity_ = v;
  velocity_known_ = true;
}

double ParticleFilter::effectiveSampleSize() const {
  const double s = w_.square().sum();
  return s > 0.0 ? 1.0 / s : 0.0;
}

Eigen::Vector2d ParticleFilter::mean() const {
  return Eigen::Vector2d((w_ * x_).sum(), (w_ * y_).sum()) + pendingDrift();
}

double ParticleFilter::mahalanobis2(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) const {
  const TrackerState s = state();
  const Eigen::Matrix2d c = s.position_covariance + cov;
  const Eigen::Vector2d d = z - s.position;
  return d.dot(c.ldlt().solve(d));
}

double ParticleFilter::nearestParticleDistance(const Eigen::Vector2d& z) const {
  if (constantVelocity()) {
    const double dt = t_s_ - t_applied_;
    return std::sqrt(((x_ + vx_ * dt - z.x()).square() + (y_ + vy_ * dt - z.y()).square()).minCoeff());
  }
  const Eigen::Vector2d d = pendingDrift();
  const double best = ((x_ + (d.x() - z.x())).square() + (y_ + (d.y() - z.y())).square()).minCoeff();
  return std::sqrt(best);
}

Eigen::Vector2d ParticleFilter::particle(int i) const {
  if (constantVelocity()) return Eigen::Vector2d(x_[i], y_[i]) + Eigen::Vector2d(vx_[i], vy_[i]) * (t_s_ - t_applied_);
  return Eigen::Vector2d(x_[i], y_[i]) + pendingDrift();
}

std::vector<Eigen::Vector2d> ParticleFilter::particles() const {
  if (constantVelocity()) {
    std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(x_.size()));
    for (Eigen::Index i = 0; i < x_.size(); ++i) out[static_cast<std::size_t>(i)] = particle(static_cast<int>(i));
    return out;
  }
  const Eigen::Vector2d d = pendingDrift();
  std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(x_.size()));
  for (Eigen::Index i = 0; i < x_.size(); ++i) out[static_cast<std::size_t>(i)] = Eigen::Vector2d(x_[i], y_[i]) + d;
  return out;
}

TrackerState ParticleFilter::state() const {
  TrackerState s;
  s.t_s = t_s_;
  s.initialized = initialized_;
  s.num_updates = num_updates_;
  s.position = mean();
  if (constantVelocity()) {
    s.position_covariance = constantVelocityCovariance(s.position);
    s.position_covariance.diagonal().array() += pendingVariance();
    s.velocity = velocityEstimate();
    s.speed_mps = s.velocity.norm();
    s.heading_rad = s.speed_mps > 0.0 ? std::atan2(s.velocity.y(), s.velocity.x()) : 0.0;
    return s;
  }
  // weighted covariance of the cloud about its mean (a lazy expression: no temporaries),
  // plus the spread of the motion still pending (see predictTo)
  const Eigen::Vector2d c = s.position - pendingDrift();
  const auto dx = x_ - c.x();
  const auto dy = y_ - c.y();
  const double cxy = (w_ * dx * dy).sum();
  const double pending = pendingVariance();
  s.position_covariance << (w_ * dx.square()).sum() + pending, cxy, cxy, (w_ * dy.square()).sum() + pending;
  s.velocity = velocity_;
  s.speed_mps = velocity_.norm();
  s.heading_rad = s.speed_mps > 0.0 ? std::atan2(velocity_.y(), velocity_.x()) : 0.0;
  return s;
}

Eigen::Matrix2d ParticleFilter::constantVelocityCovariance(const Eigen::Vector2d& mean) const {
  const double dt = t_s_ - t_applied_;
  const auto dx = x_ + vx_ * dt - mean.x();
  const auto dy = y_ + vy_ * dt - mean.y();
  const double cxy = (w_ * dx * dy).sum();
  Eigen::Matrix2d c;
  c << (w_ * dx.square()).sum(), cxy, cxy, (w_ * dy.square()).sum();
  return c;
}

Eigen::Vector2d ParticleFilter::predictMean(double horizon_s) const {
  if (constantVelocity()) return mean() + velocityEstimate() * horizon_s;
  return mean() + velocity_ * horizon_s;
}

std::vector<Eigen::Vector2d> ParticleFilter::predictParticles(double horizon_s) const {
  if (constantVelocity()) {
    const double dt = t_s_ - t_applied_ + horizon_s;
    std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(x_.size()));
    for (Eigen::Index i = 0; i < x_.size(); ++i)
      out[static_cast<std::size_t>(i)] = Eigen::Vector2d(x_[i] + vx_[i] * dt, y_[i] + vy_[i] * dt);
    return out;
  }
  std::vector<Eigen::Vector2d> out = particles();
  for (auto& p : out) p += velocity_ * horizon_s;
  return out;
}

}  // namespace tracking_planner

#include "tracking_planner/particle_filter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tracking_planner {
namespace {
constexpr double kPi = 3.14159265358979323846;

void require(bool ok, const char* field, double value, const char* what) {
  if (!ok) {
    std::ostringstream os;
    os << "particle_filter: '" << field << "' " << what << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

void ParticleFilterConfig::validate() const {
  require(num_particles >= 1, "num_particles", num_particles, "must be >= 1");
  require(init_sigma_m > 0.0 && std::isfinite(init_sigma_m), "init_sigma_m", init_sigma_m, "must be > 0");
  require(position_diffusion_m_per_sqrt_s >= 0.0 && std::isfinite(position_diffusion_m_per_sqrt_s),
          "position_diffusion_m_per_sqrt_s", position_diffusion_m_per_sqrt_s, "must be >= 0");
  require(velocity_sigma_mps >= 0.0, "velocity_sigma_mps", velocity_sigma_mps, "must be >= 0");
  require(unknown_velocity_sigma_mps >= 0.0, "unknown_velocity_sigma_mps",
          unknown_velocity_sigma_mps, "must be >= 0");
  require(velocity_window_s > 0.0, "velocity_window_s", velocity_window_s, "must be > 0");
  require(min_velocity_baseline_s > 0.0 && min_velocity_baseline_s <= velocity_window_s,
          "min_velocity_baseline_s", min_velocity_baseline_s, "must be in (0, velocity_window_s]");
  require(max_speed_mps > 0.0, "max_speed_mps", max_speed_mps, "must be > 0");
  require(resample_ess_fraction >= 0.0 && resample_ess_fraction <= 1.0, "resample_ess_fraction",
          resample_ess_fraction, "must be in [0, 1]");
  require(outlier_probability >= 0.0 && outlier_probability < 1.0, "outlier_probability",
          outlier_probability, "must be in [0, 1)");
  require(outlier_extent_m > 0.0, "outlier_extent_m", outlier_extent_m, "must be > 0");
}

ParticleFilter::ParticleFilter(const ParticleFilterConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed) {
  config_.validate();
  particles_.assign(config_.num_particles, Eigen::Vector2d::Zero());
  scratch_.resize(config_.num_particles);
  jitter_.assign(config_.num_particles, Eigen::Vector2d::Zero());
  weights_.assign(config_.num_particles, 1.0 / config_.num_particles);
}

void ParticleFilter::initialize(const Eigen::Vector2d& mean, double sigma_m, double t_s) {
  if (!mean.allFinite()) throw std::invalid_argument("particle_filter: initialize mean is not finite");
  require(sigma_m > 0.0 && std::isfinite(sigma_m), "sigma_m", sigma_m, "must be > 0");
  require(std::isfinite(t_s), "t_s", t_s, "must be finite");
  std::normal_distribution<double> n01(0.0, 1.0);
  for (auto& p : particles_) p = mean + sigma_m * Eigen::Vector2d(n01(rng_), n01(rng_));
  std::fill(weights_.begin(), weights_.end(), 1.0 / config_.num_particles);
  t_s_ = t_s;
  initialized_ = true;
  drawJitter();
}

void ParticleFilter::reinitialize(const Eigen::Vector2d& mean, double sigma_m, double t_s) {
  initialize(mean, sigma_m, t_s);
  history_.clear();
  velocity_.setZero();
  velocity_known_ = false;
  force_record_ = true;
  recordEstimate();
  force_record_ = false;
  drawJitter();
}

void ParticleFilter::resetVelocity() {
  history_.clear();
  velocity_.setZero();
  velocity_known_ = false;
  drawJitter();
}

void ParticleFilter::drawJitter() {
  const double s = velocity_known_ ? config_.velocity_sigma_mps : config_.unknown_velocity_sigma_mps;
  if (s <= 0.0) {
    std::fill(jitter_.begin(), jitter_.end(), Eigen::Vector2d::Zero());
    return;
  }
  std::normal_distribution<double> n01(0.0, 1.0);
  for (auto& j : jitter_) j = s * Eigen::Vector2d(n01(rng_), n01(rng_));
}

void ParticleFilter::predictTo(double t_s) {
  require(std::isfinite(t_s), "t_s", t_s, "must be finite");
  if (t_s < t_s_ - 1e-9) {
    std::ostringstream os;
    os << "particle_filter: predictTo(" << t_s << ") is before the filter time " << t_s_;
    throw std::invalid_argument(os.str());
  }
  const double dt = std::max(0.0, t_s - t_s_);
  t_s_ = std::max(t_s, t_s_);
  if (dt <= 0.0) return;
  const Eigen::Vector2d drift = velocity_ * dt;  // Eqs. 5.1-5.2: v-hat ts (cos h-hat, sin h-hat)
  const double s = config_.position_diffusion_m_per_sqrt_s * std::sqrt(dt);
  const std::size_t n = particles_.size();
  if (s > 0.0) {
    std::normal_distribution<double> n01(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      particles_[i] += drift + jitter_[i] * dt + s * Eigen::Vector2d(n01(rng_), n01(rng_));
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) particles_[i] += drift + jitter_[i] * dt;
  }
}

void ParticleFilter::updatePosition(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) {
  if (!z.allFinite() || !cov.allFinite())
    throw std::invalid_argument("particle_filter: updatePosition z/cov not finite");
  Eigen::LLT<Eigen::Matrix2d> llt(cov);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("particle_filter: updatePosition cov is not positive definite");
  const Eigen::Matrix2d inv = cov.inverse();
  const double norm = 1.0 / (2.0 * kPi * std::sqrt(cov.determinant()));
  const double eps = config_.outlier_probability;
  const double clutter = eps / (config_.outlier_extent_m * config_.outlier_extent_m);
  std::vector<double> log_lik(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Eigen::Vector2d d = particles_[i] - z;
    const double g = norm * std::exp(-0.5 * d.dot(inv * d));
    log_lik[i] = std::log((1.0 - eps) * g + clutter + 1e-300);
  }
  finishUpdate(log_lik);
}

void ParticleFilter::updateRanges(const std::vector<RangeObservation>& ranges) {
  if (ranges.empty()) return;
  for (const auto& r : ranges) {
    if (!r.source.allFinite() || !std::isfinite(r.range_m) || !(r.sigma_m > 0.0))
      throw std::invalid_argument("particle_filter: updateRanges observation not finite / sigma <= 0");
  }
  const double eps = config_.outlier_probability;
  const double clutter = eps / config_.outlier_extent_m;
  std::vector<double> log_lik(particles_.size(), 0.0);
  for (const auto& r : ranges) {
    const double norm = 1.0 / (std::sqrt(2.0 * kPi) * r.sigma_m);
    const double inv_var = 1.0 / (r.sigma_m * r.sigma_m);
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const double e = (particles_[i] - r.source).norm() - r.range_m;
      const double g = norm * std::exp(-0.5 * e * e * inv_var);
      log_lik[i] += std::log((1.0 - eps) * g + clutter + 1e-300);
    }
  }
  finishUpdate(log_lik);
}

void ParticleFilter::updateLogLikelihood(const std::vector<double>& log_lik, bool record_velocity) {
  if (log_lik.size() != particles_.size())
    throw std::invalid_argument("particle_filter: updateLogLikelihood needs one value per particle");
  for (double l : log_lik) {
    if (std::isnan(l)) throw std::invalid_argument("particle_filter: updateLogLikelihood got NaN");
  }
  finishUpdate(log_lik, record_velocity);
}

void ParticleFilter::finishUpdate(const std::vector<double>& log_lik, bool record_velocity) {
  double max_lw = -std::numeric_limits<double>::infinity();
  std::vector<double> lw(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    lw[i] = std::log(std::max(weights_[i], 1e-300)) + log_lik[i];
    max_lw = std::max(max_lw, lw[i]);
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    weights_[i] = std::exp(lw[i] - max_lw);
    sum += weights_[i];
  }
  for (auto& w : weights_) w /= sum;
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
  double cum = weights_[0];
  int j = 0;
  for (int i = 0; i < n; ++i) {
    const double u = u0 + static_cast<double>(i) / n;
    while (u > cum && j < n - 1) cum += weights_[++j];
    scratch_[i] = particles_[j];
  }
  particles_.swap(scratch_);
  std::fill(weights_.begin(), weights_.end(), 1.0 / n);
}

void ParticleFilter::recordEstimate() {
  const Eigen::Vector2d m = mean();
  // An estimate implying a speed above max_speed since the last recorded one is a jump of a
  // multimodal posterior (e.g. onto a false-alarm range), not target motion: keep it out of
  // the running average (re-initialisations bypass this, see reinitialize()).
  if (!history_.empty() && !force_record_) {
    const double dt = t_s_ - history_.back().first;
    if (dt > 0.0 && (m - history_.back().second).norm() > config_.max_speed_mps * dt) return;
  }
  history_.emplace_back(t_s_, m);
  while (history_.size() > 2 && history_.front().first < t_s_ - config_.velocity_window_s) {
    history_.pop_front();
  }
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
  double s = 0.0;
  for (double w : weights_) s += w * w;
  return s > 0.0 ? 1.0 / s : 0.0;
}

Eigen::Vector2d ParticleFilter::mean() const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i) m += weights_[i] * particles_[i];
  return m;
}

double ParticleFilter::mahalanobis2(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) const {
  const TrackerState s = state();
  const Eigen::Matrix2d c = s.position_covariance + cov;
  const Eigen::Vector2d d = z - s.position;
  return d.dot(c.ldlt().solve(d));
}

double ParticleFilter::nearestParticleDistance(const Eigen::Vector2d& z) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : particles_) best = std::min(best, (p - z).squaredNorm());
  return std::sqrt(best);
}

TrackerState ParticleFilter::state() const {
  TrackerState s;
  s.t_s = t_s_;
  s.initialized = initialized_;
  s.num_updates = num_updates_;
  s.position = mean();
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Eigen::Vector2d d = particles_[i] - s.position;
    c += weights_[i] * d * d.transpose();
  }
  s.position_covariance = c;
  s.velocity = velocity_;
  s.speed_mps = velocity_.norm();
  s.heading_rad = s.speed_mps > 0.0 ? std::atan2(velocity_.y(), velocity_.x()) : 0.0;
  return s;
}

Eigen::Vector2d ParticleFilter::predictMean(double horizon_s) const {
  return mean() + velocity_ * horizon_s;
}

std::vector<Eigen::Vector2d> ParticleFilter::predictParticles(double horizon_s) const {
  std::vector<Eigen::Vector2d> out(particles_);
  for (auto& p : out) p += velocity_ * horizon_s;
  return out;
}

}  // namespace tracking_planner

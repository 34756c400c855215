#pragma once
/**
 * @file particle_filter.h
 * @brief Planar target particle filter (thesis Sec. 5.1.1): motion model of Eqs. 5.1-5.2 with
 *        running-average speed and heading (default) or a per-particle nearly-constant-velocity
 *        state (a variant beyond the thesis), weighted-mean estimate, systematic resampling.
 *
 * Time is double seconds; positions [m] in the `map` ENU plane; headings [rad] ENU
 * (0 = +x, counter-clockwise positive).
 *
 * Layout: structure of arrays (x, y, velocity jitter, weights as Eigen arrays) with every
 * per-update buffer allocated once in the constructor, so predict/update run as vectorised
 * array expressions and allocate nothing. Gaussian draws: Boost's ziggurat normal on the
 * filter's std::mt19937_64 (one engine call per draw, no logarithm), drawn per particle in the
 * order x then y (constant_velocity: x, y, vx, vy per particle in a motion step; velocities
 * are drawn after the positions, vx then vy per particle, when a cloud is (re)drawn).
 */

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace tracking_planner {

/** How the particles move between updates. */
enum class MotionModel {
  /** Thesis Eqs. 5.1-5.2: every particle drifts with the running-average velocity of the
   *  estimate over velocity_window_s plus a per-particle jitter (default). */
  kRunningAverage,
  /** Beyond the thesis: each particle carries its own velocity (x, y, vx, vy), moved by the
   *  nearly-constant-velocity (white-noise acceleration) model of spectral density
   *  cv_accel_psd_m2_s3; v-hat is the weighted particle velocity. */
  kConstantVelocity,
};
/** "running_average" | "constant_velocity"; @throws std::invalid_argument naming the value. */
MotionModel motionModelFromString(const std::string& s);
std::string toString(MotionModel m);

struct ParticleFilterConfig {
  int num_particles = 1000;                      ///< thesis: 1000
  double init_sigma_m = 10.0;                    ///< spread of particles drawn around a fix [m]
  double position_diffusion_m_per_sqrt_s = 1.0;  ///< random-walk noise added in predict [m/sqrt(s)]
  /** Per-particle velocity jitter around the running average [m/s], redrawn after every
   *  update and held until the next (so the spread does not depend on how often predictTo is
   *  called): the uncertainty of v-hat / h-hat in Eqs. 5.1-5.2. */
  double velocity_sigma_mps = 0.3;
  /** The same while no running-average velocity exists yet [m/s] (running_average only). */
  double unknown_velocity_sigma_mps = 1.5;
  double velocity_window_s = 120.0;      ///< running-average window for speed/heading [s]
  double min_velocity_baseline_s = 5.0;  ///< need this much estimate history for a velocity [s]
  double max_speed_mps = 5.0;            ///< clamp of the running-average speed [m/s]
  double resample_ess_fraction = 1.0;    ///< resample if ESS < fraction * N (1 = every update)
  double outlier_probability = 0.05;     ///< weight of the uniform (clutter) component
  double outlier_extent_m = 5000.0;      ///< support of the uniform component [m]
  MotionModel motion_model = MotionModel::kRunningAverage;
  /** constant_velocity: white-noise acceleration spectral density q [m^2/s^3] per axis; over
   *  dt the state (p, v) of an axis gains noise of covariance q [[dt^3/3, dt^2/2], [dt^2/2, dt]]
   *  (plus the position diffusion). Default: docs/fidelity/tracking_planner.md. */
  double cv_accel_psd_m2_s3 = 2.0e-3;
  /** constant_velocity: per-axis sigma of the particle velocities drawn while no velocity is
   *  known (zero mean) and around the last weighted velocity on re-initialisation [m/s]. */
  double cv_initial_velocity_sigma_mps = 1.5;
  /** Throws std::invalid_argument naming the bad field. */
  void validate() const;
};

/** Range from a known source, for the range-likelihood update. */
struct RangeObservation {
  Eigen::Vector2d source = Eigen::Vector2d::Zero();  ///< source position [m]
  double range_m = 0.0;                              ///< measured range [m]
  double sigma_m = 1.0;                              ///< 1-sigma noise [m]
};

/** Snapshot of the estimate (what the planner and the ROS node consume). */
struct TrackerState {
  double t_s = 0.0;                                    ///< time of the estimate [s]
  bool initialized = false;                            ///< false until a prior or a fix initialised the filter
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< weighted mean [m]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< v-hat: running-average / weighted particle velocity [m/s]
  double speed_mps = 0.0;                              ///< |velocity| [m/s] (Eqs. 5.1-5.2 v-hat)
  double heading_rad = 0.0;                            ///< atan2(vy, vx) [rad] (Eqs. 5.1-5.2 h-hat)
  Eigen::Matrix2d position_covariance = Eigen::Matrix2d::Zero();  ///< weighted particle cov [m^2]
  int num_updates = 0;                                            ///< measurement updates fused so far
};

class ParticleFilter {
 public:
  /** @throws std::invalid_argument for an invalid config. */
  ParticleFilter(const ParticleFilterConfig& config, std::uint64_t seed);

  /** Draw all particles from N(mean, sigma^2 I) at time `t_s`, equal weights; keeps velocity
   *  (constant_velocity: the particle velocities are redrawn from
   *  N(v, cv_initial_velocity_sigma_mps^2 I), v the cloud's weighted velocity if known, else 0). */
  void initialize(const Eigen::Vector2d& mean, double sigma_m, double t_s);
  /**
   * Re-draw the cloud around `mean` at `t_s` (a fix far outside the cloud) and restart the
   * velocity history from it: v-hat is unknown (zero, wide jitter) until the next fixes; the
   * jump itself is never taken as motion (it would be, at up to max_speed, after a wrong fix).
   * constant_velocity: no history; the new particles' velocities are drawn as in initialize()
   * (around the replaced cloud's weighted velocity if it was known, with the wide initial sigma,
   * since a re-initialisation means the cloud was wrong), and whether it is known carries over.
   */
  void reinitialize(const Eigen::Vector2d& mean, double sigma_m, double t_s);
  /**
   * Re-draw the cloud from a mixture of isotropic Gaussians N(means[k], sigma_m^2 I) with
   * weights `weights` (normalised here) at `t_s`, e.g. the two mirror solutions of a pair of
   * ranges: the particles are allotted to the components by systematic sampling on the weights
   * (so a component of weight w gets w N particles, +-1), then drawn around them; equal
   * weights. The velocity history restarts as in reinitialize(); the new estimate enters it
   * only when a single component is drawn (the mean of several is no position of the target).
   * @throws std::invalid_argument for empty or mismatched lists, a non-finite mean, a negative
   *         or non-finite weight, weights summing to 0, or sigma_m <= 0
   */
  void reinitializeMixture(const std::vector<Eigen::Vector2d>& means, const std::vector<double>& weights,
                           double sigma_m, double t_s);
  /** Clear the velocity history (running averages restart from zero speed); constant_velocity:
   *  redraw the particle velocities from N(0, cv_initial_velocity_sigma_mps^2 I), unknown. */
  void resetVelocity();
  bool initialized() const { return initialized_; }

  /**
   * Propagate the cloud to `t_s` (>= time()) with Eqs. 5.1-5.2:
   * x += (v-hat cos(h-hat) + dv_x,i) dt + w, y += (v-hat sin(h-hat) + dv_y,i) dt + w,
   * w ~ N(0, q^2 dt), dv_i ~ N(0, sigma_v^2) the particle's velocity jitter, drawn afresh after
   * every update and held until the next (see velocity_sigma_mps).
   *
   * Deferred: predictTo only advances the clock. The motion since the last update is drawn
   * once, when the cloud is next needed (an update, applyMotion()), as
   * x += v-hat dt + N(0, (sigma_v^2 dt^2 + q^2 dt) I): for a jitter held over the interval
   * and independent diffusion steps this is the same distribution as any sequence of smaller
   * steps, so the random stream and the result do not depend on how often the caller
   * predicts (a ROS timer or a batch step). The const views (mean(), state(), particles())
   * show the expected cloud at time(): the drift applied, the pending spread added to the
   * covariance only.
   *
   * constant_velocity: per particle and axis p += v dt + e_p, v += e_v with (e_p, e_v) ~
   * N(0, q [[dt^3/3, dt^2/2], [dt^2/2, dt]] + diag(d^2 dt, 0)), q = cv_accel_psd_m2_s3, d the
   * position diffusion: the exact discretisation, so deferring is again exact.
   * @throws std::invalid_argument if t_s is before time() or not finite.
   */
  void predictTo(double t_s);

  /** Draw the motion pending since the last update (see predictTo); updates do this
   *  themselves. Call it before computing external log-likelihoods from particlesX/Y. */
  void applyMotion();

  /**
   * Bayes update with a position fix `z` [m] of covariance `cov` [m^2] (the trilateration
   * measurement), with a uniform outlier component; then estimate, velocity history, resample.
   */
  void updatePosition(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov);

  /** Bayes update with the range likelihoods (one or more ranges, same time). */
  void updateRanges(const std::vector<RangeObservation>& ranges);

  /**
   * Bayes update with externally computed per-particle log-likelihoods (size num_particles),
   * e.g. a sensor model with detection probabilities (TargetTracker, ranges mode).
   * `record_velocity` = false keeps the estimate out of the running-average history (an
   * update that carried only negative information, i.e. misses, must not create a velocity).
   * @throws std::invalid_argument on a size mismatch or a NaN entry.
   */
  void updateLogLikelihood(const std::vector<double>& log_lik, bool record_velocity = true);

  /** Current estimate (weighted mean) and v-hat (running-average or weighted particle velocity). */
  TrackerState state() const;
  /** v-hat [m/s] (Eqs. 5.1-5.2): the running-average velocity, or constant_velocity's weighted
   *  particle velocity. */
  Eigen::Vector2d velocityEstimate() const;
  /** Weighted mean [m]. */
  Eigen::Vector2d mean() const;
  /** Estimate propagated `horizon_s` ahead with v-hat (no noise). */
  Eigen::Vector2d predictMean(double horizon_s) const;
  /** Particles propagated `horizon_s` ahead with v-hat (constant_velocity: each with its own
   *  velocity; no noise). */
  std::vector<Eigen::Vector2d> predictParticles(double horizon_s) const;

  double time() const { return t_s_; }
  int size() const { return static_cast<int>(x_.size()); }
  /** Particle x / y coordinates [m] (structure of arrays) as of the last update or
   *  applyMotion() (appliedTime()); equal to the cloud at time() right after applyMotion(). */
  const Eigen::ArrayXd& particlesX() const { return x_; }
  const Eigen::ArrayXd& particlesY() const { return y_; }
  /** constant_velocity: particle velocities [m/s] as of appliedTime() (empty otherwise). */
  const Eigen::ArrayXd& particlesVx() const { return vx_; }
  const Eigen::ArrayXd& particlesVy() const { return vy_; }
  double appliedTime() const { return t_applied_; }
  /** Particle i at time() [m], with the drift since appliedTime() (no pending noise). */
  Eigen::Vector2d particle(int i) const;
  /** A copy of the cloud at time() as points [m], as particle(i) (visualisation; allocates). */
  std::vector<Eigen::Vector2d> particles() const;
  /** Normalised weights. */
  const Eigen::ArrayXd& weights() const { return w_; }
  /** Effective sample size 1 / sum w^2. */
  double effectiveSampleSize() const;
  /** Mahalanobis^2 distance of `z` from the particle cloud, with the extra covariance `cov`. */
  double mahalanobis2(const Eigen::Vector2d& z, const Eigen::Matrix2d& cov) const;
  /** Distance [m] from `z` to the nearest particle. */
  double nearestParticleDistance(const Eigen::Vector2d& z) const;
  const ParticleFilterConfig& config() const { return config_; }

 private:
  /** Weights with the log-likelihoods in ll_ (one per particle), then finishWeights(). */
  void finishUpdate(bool record_velocity = true);
  /** The same with likelihoods (> 0) in ll_. */
  void finishUpdateLikelihood();
  /** Counts the update, records the estimate, resamples, sets the next interval's jitter. */
  void finishWeights(bool record_velocity);
  void systematicResample();
  void recordEstimate();
  void updateVelocity();
  void drawJitter();
  /** Drift v-hat (t_s_ - t_applied_) not yet applied to the arrays [m]. */
  Eigen::Vector2d pendingDrift() const;
  /** Variance per axis of the motion noise not yet applied [m^2]. */
  double pendingVariance() const;
  /** Fills nx_, ny_ with N(0, 1) draws (x then y per particle). */
  void drawStandardNormals();
  bool constantVelocity() const { return config_.motion_model == MotionModel::kConstantVelocity; }
  /** constant_velocity: vx_, vy_ from N(mean, sigma^2 I) (vx then vy per particle). */
  void drawVelocities(const Eigen::Vector2d& mean, double sigma);
  /** constant_velocity: the exact nearly-constant-velocity step over the pending interval. */
  void applyConstantVelocityMotion(double dt);
  /** constant_velocity: counts a recorded update towards a known velocity. */
  void recordConstantVelocityUpdate();
  /** constant_velocity: weighted covariance of the cloud at time() about `mean`, no noise. */
  Eigen::Matrix2d constantVelocityCovariance(const Eigen::Vector2d& mean) const;

  ParticleFilterConfig config_;
  std::mt19937_64 rng_;
  Eigen::ArrayXd x_, y_;    ///< particle positions [m]
  Eigen::ArrayXd w_;        ///< normalised weights
  Eigen::ArrayXd ll_;       ///< per-update log-likelihood buffer
  Eigen::ArrayXd nx_, ny_;  ///< per-update normal draws; also the resampling scratch
  /** constant_velocity: particle velocities [m/s] and their draw / resampling scratch (size
   *  num_particles; empty for running_average). */
  Eigen::ArrayXd vx_, vy_, nvx_, nvy_;
  double cv_first_update_t_ = 0.0;  ///< constant_velocity: first recorded update since unknown [s]
  bool cv_has_first_update_ = false;
  bool weights_uniform_ = true;  ///< all weights 1/N (after init or resampling)
  bool velocity_known_ = false;
  bool force_record_ = false;
  bool initialized_ = false;
  double t_s_ = 0.0;           ///< filter time [s]
  double t_applied_ = 0.0;     ///< time the arrays x_, y_ represent [s] (<= t_s_)
  double jitter_sigma_ = 0.0;  ///< velocity jitter in effect since the last update [m/s]
  int num_updates_ = 0;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  /** (t, estimate after update), oldest first; a vector reused in place (no steady-state
   *  allocation) holding the velocity window. */
  std::vector<std::pair<double, Eigen::Vector2d>> history_;
};

}  // namespace tracking_planner

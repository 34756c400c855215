// The particle filter's constant_velocity motion model (per-particle vx, vy, white-noise
// acceleration) against the running-average default: a 4 kn target with noisy fixes every 20 s,
// straight and through T3's 34 deg turn; determinism, resampling, re-initialisation, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "tracking_planner/config_paths.h"
#include "tracking_planner/particle_filter.h"
#include "tracking_planner/trial_config.h"

using namespace tracking_planner;
using Eigen::Vector2d;

namespace {

constexpr double kKnot = 0.514444;  // [m/s]
constexpr double kDeg = 3.14159265358979323846 / 180.0;

ParticleFilterConfig config(MotionModel m) {
  ParticleFilterConfig c;
  c.motion_model = m;
  return c;
}

/** Errors of the estimate, sampled each second between the fixes (the prediction the planner
 *  uses), for a 4 kn target heading 9 deg that turns by `turn_deg` at t = 1000 s. */
struct TrackErrors {
  double along_bias_m = 0.0;        ///< mean along-track error (truth - estimate) on 400 <= t < 1000 [m]
  double peak_after_turn_m = 0.0;   ///< max |error| on 1000 <= t < 1400 [m]
  double along_after_turn_m = 0.0;  ///< mean along-track error on 1000 <= t < 1200 [m]
};

Vector2d heading(double t, double turn_deg) {
  const double h = 9.0 * kDeg + (t < 1000.0 ? 0.0 : turn_deg * kDeg);
  return Vector2d(std::cos(h), std::sin(h));
}

Vector2d truth(double t, double turn_deg) {
  const double v = 4.0 * kKnot;
  if (t < 1000.0) return v * t * heading(0.0, 0.0);
  return v * 1000.0 * heading(0.0, 0.0) + v * (t - 1000.0) * heading(t, turn_deg);
}

TrackErrors track(MotionModel m, std::uint64_t seed, double turn_deg) {
  ParticleFilter pf(config(m), seed);
  std::mt19937_64 rng(seed + 1000);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double period = 20.0, sigma = 3.0;
  TrackErrors out;
  int n_bias = 0, n_turn = 0;
  for (int k = 0; k * period <= 2000.0; ++k) {
    const double t = k * period;
    const Vector2d z = truth(t, turn_deg) + sigma * Vector2d(n01(rng), n01(rng));
    if (k == 0) {
      pf.initialize(z, 10.0, t);
    } else {
      pf.predictTo(t);
      pf.updatePosition(z, sigma * sigma * Eigen::Matrix2d::Identity());
    }
    for (int s = 1; s < period; ++s) {
      const double ts = t + s;
      pf.predictTo(ts);
      const Vector2d e = truth(ts, turn_deg) - pf.state().position;
      if (ts >= 400.0 && ts < 1000.0) {
        out.along_bias_m += e.dot(heading(ts, turn_deg));
        ++n_bias;
      }
      if (ts >= 1000.0 && ts < 1400.0) out.peak_after_turn_m = std::max(out.peak_after_turn_m, e.norm());
      if (ts >= 1000.0 && ts < 1200.0) {
        out.along_after_turn_m += e.dot(heading(ts, turn_deg));
        ++n_turn;
      }
    }
  }
  out.along_bias_m /= n_bias;
  out.along_after_turn_m /= n_turn;
  return out;
}

/** The mean of track() over seeds 1..10. */
TrackErrors meanOverSeeds(MotionModel m, double turn_deg) {
  TrackErrors sum;
  const int n = 10;
  for (int s = 1; s <= n; ++s) {
    const TrackErrors e = track(m, static_cast<std::uint64_t>(s), turn_deg);
    sum.along_bias_m += e.along_bias_m / n;
    sum.peak_after_turn_m += e.peak_after_turn_m / n;
    sum.along_after_turn_m += e.along_after_turn_m / n;
  }
  return sum;
}

}  // namespace

TEST(ParticleFilterConstantVelocity, NeitherModelLagsAStraightFourKnotTrack) {
  // After convergence neither velocity estimate lags a straight 4 kn track: the mean
  // along-track error is far below one fix interval's travel (41 m) and the fix noise (3 m).
  for (MotionModel m : {MotionModel::kRunningAverage, MotionModel::kConstantVelocity}) {
    const TrackErrors e = meanOverSeeds(m, 0.0);
    EXPECT_LT(std::abs(e.along_bias_m), 0.5) << toString(m);
  }
}

TEST(ParticleFilterConstantVelocity, FollowsA34DegreeTurnWithLessError) {
  // T3's 34 deg turn at 4 kn: the running average keeps the old heading for part of its 120 s
  // window, the per-particle velocities turn within a few fixes.
  const TrackErrors ra = meanOverSeeds(MotionModel::kRunningAverage, -34.0);
  const TrackErrors cv = meanOverSeeds(MotionModel::kConstantVelocity, -34.0);
  EXPECT_LT(cv.peak_after_turn_m, 0.95 * ra.peak_after_turn_m)
      << cv.peak_after_turn_m << " vs " << ra.peak_after_turn_m;
  EXPECT_LT(cv.along_after_turn_m, 0.7 * ra.along_after_turn_m)
      << cv.along_after_turn_m << " vs " << ra.along_after_turn_m;
  EXPECT_GT(ra.along_after_turn_m, 0.5);  // the turn does make the running average lag
}

TEST(ParticleFilterConstantVelocity, ReportsTheWeightedParticleVelocity) {
  ParticleFilter pf(config(MotionModel::kConstantVelocity), 5);
  const Vector2d v(1.5, -0.8);
  pf.initialize(Vector2d(0, 0), 10.0, 0.0);
  for (int k = 1; k <= 60; ++k) {
    pf.predictTo(10.0 * k);
    pf.updatePosition(v * 10.0 * k, 4.0 * Eigen::Matrix2d::Identity());
  }
  pf.predictTo(605.0);  // motion pending: the views extrapolate each particle with its velocity
  const Eigen::ArrayXd& w = pf.weights();
  const Vector2d vbar((w * pf.particlesVx()).sum(), (w * pf.particlesVy()).sum());
  const TrackerState s = pf.state();
  EXPECT_NEAR((s.velocity - v).norm(), 0.0, 0.1);
  EXPECT_NEAR((s.velocity - vbar).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.speed_mps, vbar.norm(), 1e-9);
  EXPECT_NEAR(s.heading_rad, std::atan2(vbar.y(), vbar.x()), 1e-9);
  EXPECT_NEAR((pf.predictMean(100.0) - (s.position + 100.0 * vbar)).norm(), 0.0, 1e-6);
  Vector2d mean_pred = Vector2d::Zero();
  const auto pred = pf.predictParticles(100.0);
  for (int i = 0; i < pf.size(); ++i) {
    mean_pred += w[i] * pred[static_cast<std::size_t>(i)];
    const Vector2d vi(pf.particlesVx()[i], pf.particlesVy()[i]);
    EXPECT_NEAR((pred[static_cast<std::size_t>(i)] - (pf.particle(i) + 100.0 * vi)).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((mean_pred - pf.predictMean(100.0)).norm(), 0.0, 1e-6);
}

TEST(ParticleFilterConstantVelocity, SameSeedSameParticlesOtherSeedOthers) {
  auto run = [](std::uint64_t seed) {
    ParticleFilter pf(config(MotionModel::kConstantVelocity), seed);
    pf.initialize(Vector2d(100, 200), 10.0, 0.0);
    for (int k = 1; k <= 20; ++k) {
      pf.predictTo(10.0 * k);
      pf.updatePosition(Vector2d(100 + 15.0 * k, 200 + 5.0 * k), 4.0 * Eigen::Matrix2d::Identity());
    }
    pf.predictTo(207.0);
    pf.applyMotion();
    return pf;
  };
  const ParticleFilter a = run(7), b = run(7), c = run(8);
  EXPECT_TRUE((a.particlesX() == b.particlesX()).all());
  EXPECT_TRUE((a.particlesY() == b.particlesY()).all());
  EXPECT_TRUE((a.particlesVx() == b.particlesVx()).all());
  EXPECT_TRUE((a.particlesVy() == b.particlesVy()).all());
  EXPECT_FALSE((a.particlesVx() == c.particlesVx()).all());
}

TEST(ParticleFilterConstantVelocity, MotionStepHasTheWhiteNoiseAccelerationCovariance) {
  // From a point cloud at rest: over dt the position variance is q dt^3/3 + d^2 dt, the
  // velocity variance q dt, their covariance q dt^2/2 (per axis).
  ParticleFilterConfig cfg = config(MotionModel::kConstantVelocity);
  cfg.num_particles = 40000;
  cfg.cv_initial_velocity_sigma_mps = 0.0;
  cfg.cv_accel_psd_m2_s3 = 0.01;
  ParticleFilter pf(cfg, 9);
  pf.initialize(Vector2d(0, 0), 1e-9, 0.0);
  const double dt = 30.0, q = cfg.cv_accel_psd_m2_s3, d = cfg.position_diffusion_m_per_sqrt_s;
  pf.predictTo(dt);
  const double pending = pf.state().position_covariance(0, 0);
  pf.applyMotion();
  const Eigen::ArrayXd& x = pf.particlesX();
  const Eigen::ArrayXd& vx = pf.particlesVx();
  const double n = static_cast<double>(x.size());
  const double pp = q * dt * dt * dt / 3.0 + d * d * dt, vv = q * dt, pv = q * dt * dt / 2.0;
  EXPECT_NEAR(pending, pp, 1e-6 * pp);
  EXPECT_NEAR((x - x.mean()).square().sum() / n, pp, 0.03 * pp);
  EXPECT_NEAR((vx - vx.mean()).square().sum() / n, vv, 0.03 * vv);
  EXPECT_NEAR(((x - x.mean()) * (vx - vx.mean())).sum() / n, pv, 0.04 * pv);
  EXPECT_NEAR(pf.state().position_covariance(1, 1), pp, 0.03 * pp);
}

TEST(ParticleFilterConstantVelocity, ResamplingCarriesEachParticlesVelocity) {
  ParticleFilter pf(config(MotionModel::kConstantVelocity), 3);
  pf.initialize(Vector2d(0, 0), 10.0, 0.0);
  std::set<std::pair<double, double>> before;
  for (int i = 0; i < pf.size(); ++i) before.insert({pf.particlesX()[i], pf.particlesVx()[i]});
  pf.updatePosition(Vector2d(5, 0), 4.0 * Eigen::Matrix2d::Identity());  // no motion: t = 0
  std::set<double> distinct;
  for (int i = 0; i < pf.size(); ++i) {
    EXPECT_EQ(before.count({pf.particlesX()[i], pf.particlesVx()[i]}), 1u) << "particle " << i;
    distinct.insert(pf.particlesX()[i]);
  }
  EXPECT_LT(distinct.size(), 900u);  // the update did resample (duplicates)
}

TEST(ParticleFilterConstantVelocity, ReinitialisationDrawsVelocitiesAroundTheLastEstimate) {
  ParticleFilterConfig cfg = config(MotionModel::kConstantVelocity);
  cfg.num_particles = 4000;
  ParticleFilter pf(cfg, 21);
  const Vector2d v(1.8, 0.6);
  pf.initialize(Vector2d(0, 0), 10.0, 0.0);
  auto spread = [&pf] {
    const Eigen::ArrayXd& vx = pf.particlesVx();
    return std::sqrt((vx - vx.mean()).square().mean());
  };
  EXPECT_NEAR(spread(), cfg.cv_initial_velocity_sigma_mps, 0.1);  // unknown: zero mean, wide
  EXPECT_NEAR(pf.particlesVx().mean(), 0.0, 0.1);
  for (int k = 1; k <= 40; ++k) {
    pf.predictTo(10.0 * k);
    pf.updatePosition(v * 10.0 * k, 4.0 * Eigen::Matrix2d::Identity());
  }
  const Vector2d known = pf.state().velocity;
  ASSERT_NEAR((known - v).norm(), 0.0, 0.15);
  pf.reinitialize(Vector2d(3000, 500), 20.0, 400.0);
  EXPECT_NEAR(pf.particlesVx().mean(), known.x(), 0.1);
  EXPECT_NEAR(pf.particlesVy().mean(), known.y(), 0.1);
  EXPECT_NEAR(spread(), cfg.cv_initial_velocity_sigma_mps, 0.1);
  pf.reinitializeMixture({Vector2d(0, 0), Vector2d(500, 0)}, {1.0, 1.0}, 20.0, 400.0);
  EXPECT_NEAR(pf.particlesVx().mean(), known.x(), 0.1);  // still known: the mean carries over
  pf.resetVelocity();
  EXPECT_NEAR(pf.particlesVx().mean(), 0.0, 0.1);
  EXPECT_NEAR(pf.particlesVy().mean(), 0.0, 0.1);
  pf.reinitialize(Vector2d(3000, 500), 20.0, 400.0);  // after the reset: unknown again
  EXPECT_NEAR(pf.particlesVx().mean(), 0.0, 0.1);
}

TEST(ParticleFilterConstantVelocity, ValidateRejectsBadParametersNamingTheKey) {
  auto rejects = [](ParticleFilterConfig c, const std::string& key) {
    try {
      c.validate();
      ADD_FAILURE() << "accepted bad " << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  ParticleFilterConfig c = config(MotionModel::kConstantVelocity);
  EXPECT_NO_THROW(c.validate());
  c.cv_accel_psd_m2_s3 = -1e-3;
  rejects(c, "cv_accel_psd_m2_s3");
  c.cv_accel_psd_m2_s3 = std::numeric_limits<double>::quiet_NaN();
  rejects(c, "cv_accel_psd_m2_s3");
  c = config(MotionModel::kConstantVelocity);
  c.cv_initial_velocity_sigma_mps = -0.5;
  rejects(c, "cv_initial_velocity_sigma_mps");
  c.cv_initial_velocity_sigma_mps = std::numeric_limits<double>::infinity();
  rejects(c, "cv_initial_velocity_sigma_mps");
  EXPECT_THROW(ParticleFilter(c, 1), std::invalid_argument);
  EXPECT_EQ(motionModelFromString("constant_velocity"), MotionModel::kConstantVelocity);
  EXPECT_EQ(motionModelFromString("running_average"), MotionModel::kRunningAverage);
  EXPECT_THROW(motionModelFromString("constant-velocity"), std::invalid_argument);
}

TEST(ParticleFilterConstantVelocity, TrialsFileKeysReachTheFilterAndBadValuesNameTheField) {
  const TrialSet set = loadTrials(defaultConfigDir() + "/variants/constant_velocity.yaml");
  const ParticleFilterConfig& f = set.byId(8).base.tracker.filter;
  EXPECT_EQ(f.motion_model, MotionModel::kConstantVelocity);
  EXPECT_DOUBLE_EQ(f.cv_accel_psd_m2_s3, 2.0e-3);
  EXPECT_DOUBLE_EQ(f.cv_initial_velocity_sigma_mps, 1.5);
  const TrialSet def = loadTrials(defaultConfigDir() + "/trials.yaml");
  EXPECT_EQ(def.byId(8).base.tracker.filter.motion_model, MotionModel::kRunningAverage);
  const std::string dump = dumpMissionConfig(set.byId(8).forSolution(Solution::kUuv));
  EXPECT_NE(dump.find("motion_model: \"constant_velocity\""), std::string::npos) << dump;
  EXPECT_NE(dump.find("cv_accel_psd_m2_s3: 0.002"), std::string::npos) << dump;
  EXPECT_NE(dump.find("cv_initial_velocity_sigma_mps: 1.5"), std::string::npos) << dump;
  auto rejects = [](const std::string& filter, const std::string& word) {
    const std::string path = ::testing::TempDir() + "tp_cv_bad.yaml";
    std::ofstream(path) << "base: " << defaultConfigDir() << "/trials.yaml\noverrides:\n  tracker: {filter: {" << filter
                        << "}}\n";
    try {
      loadTrials(path);
      ADD_FAILURE() << "accepted " << filter;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  rejects("motion_model: constant", "tracker.filter.motion_model");
  rejects("motion_model: [1, 2]", "tracker.filter.motion_model");
  rejects("cv_accel_psd_m2_s3: fast", "tracker.filter.cv_accel_psd_m2_s3");
  rejects("cv_accel_psd_m2_s3: -1.0", "cv_accel_psd_m2_s3");
  rejects("cv_accel_psd_m2_s3: .nan", "tracker.filter.cv_accel_psd_m2_s3");
  rejects("cv_initial_velocity_sigma_mps: -1.0", "cv_initial_velocity_sigma_mps");
  rejects("cv_velocity: 1.0", "cv_velocity");
}

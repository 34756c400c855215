#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "tracking_planner/particle_filter.h"
#include "tracking_planner/trilateration.h"
#include "vehicle_sims/angles.h"

using namespace tracking_planner;
using Eigen::Vector2d;

// Counts heap allocations while g_count_allocations is set: this binary's malloc wraps glibc's
// (operator new and Eigen's aligned allocator both end in malloc).
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace
// AddressSanitizer owns malloc: under it the count is not taken (the test is skipped there and
// runs in the Release tier).
#if defined(__SANITIZE_ADDRESS__)
#define MROBOT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MROBOT_TEST_ASAN 1
#endif
#endif
#ifndef MROBOT_TEST_ASAN
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  return __libc_malloc(size);
}
#endif

namespace {

/** Track a constant-velocity target from 3 noisy ranges every `period` s; returns final error. */
double runConstantVelocity(bool use_ranges, std::uint64_t seed, double* speed_err = nullptr,
                           double* heading_err = nullptr) {
  const std::vector<Vector2d> anchors{{0, 0}, {0, 2000}, {1500, 1000}};
  const Vector2d v(1.2, 0.5);
  const Vector2d p0(200, 800);
  ParticleFilterConfig cfg;
  ParticleFilter pf(cfg, seed);
  std::mt19937_64 rng(seed + 100);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double period = 5.0;
  for (int k = 1; k <= 120; ++k) {
    const double t = k * period;
    const Vector2d truth = p0 + v * t;
    std::vector<double> r;
    std::vector<RangeObservation> obs;
    for (const auto& a : anchors) {
      r.push_back((truth - a).norm() + n01(rng));
      obs.push_back({a, r.back(), 1.0});
    }
    if (!pf.initialized()) {
      const auto fix = trilaterate(anchors, r);
      pf.initialize(fix.position, cfg.init_sigma_m, t);
      continue;
    }
    pf.predictTo(t);
    if (use_ranges) {
      pf.updateRanges(obs);
    } else {
      const auto fix = trilaterate(anchors, r);
      EXPECT_TRUE(fix.ok());
      pf.updatePosition(fix.position, fix.covariance);
    }
  }
  const TrackerState s = pf.state();
  if (speed_err) *speed_err = std::abs(s.speed_mps - v.norm());
  if (heading_err) *heading_err = std::abs(s.heading_rad - std::atan2(v.y(), v.x()));
  return (s.position - (p0 + v * 600.0)).norm();
}

}  // namespace

TEST(ParticleFilter, ConvergesOnConstantVelocityTargetTrilateration) {
  double se = 0, he = 0;
  const double e = runConstantVelocity(false, 1, &se, &he);
  EXPECT_LT(e, 5.0);
  EXPECT_LT(se, 0.1);
  EXPECT_LT(he, 0.1);
}

TEST(ParticleFilter, ConvergesOnConstantVelocityTargetRangeLikelihood) {
  double se = 0, he = 0;
  const double e = runConstantVelocity(true, 2, &se, &he);
  EXPECT_LT(e, 5.0);
  EXPECT_LT(se, 0.1);
  EXPECT_LT(he, 0.1);
}

TEST(ParticleFilter, SameSeedSameRun) {
  EXPECT_EQ(runConstantVelocity(true, 7), runConstantVelocity(true, 7));
  EXPECT_NE(runConstantVelocity(true, 7), runConstantVelocity(true, 8));
}

TEST(ParticleFilter, PredictionFollowsRunningAverageVelocity) {
  ParticleFilterConfig cfg;
  ParticleFilter pf(cfg, 5);
  pf.initialize(Vector2d(0, 0), 1.0, 0.0);
  // Fixes moving at 2 m/s along +y: the running average must pick up v = (0, 2).
  for (int k = 1; k <= 20; ++k) {
    pf.predictTo(k * 5.0);
    pf.updatePosition(Vector2d(0, 2.0 * 5.0 * k), Eigen::Matrix2d::Identity());
  }
  const TrackerState s = pf.state();
  EXPECT_NEAR(s.speed_mps, 2.0, 0.2);
  EXPECT_NEAR(s.heading_rad, vehicle_sims::kPi / 2, 0.05);
  const Vector2d m = pf.mean();
  const Vector2d p = pf.predictMean(10.0);
  EXPECT_NEAR((p - m - s.velocity * 10.0).norm(), 0.0, 1e-9);
  // Eqs. 5.1-5.2: the cloud moves by v-hat dt; zero-mean diffusion (1 m/sqrt(s), N = 1000)
  // moves the mean by only ~0.06 m (1 sigma) beyond that.
  pf.predictTo(pf.time() + 3.0);
  EXPECT_NEAR((pf.mean() - m - s.velocity * 3.0).norm(), 0.0, 0.3);
  const auto pp = pf.predictParticles(4.0);
  for (std::size_t i = 0; i < pp.size(); ++i) {
    EXPECT_NEAR((pp[i] - pf.particle(static_cast<int>(i)) - s.velocity * 4.0).norm(), 0.0, 1e-9);
  }
}

TEST(ParticleFilter, WeightedMeanAndSystematicResampling) {
  ParticleFilterConfig cfg;
  cfg.num_particles = 2000;
  cfg.outlier_probability = 0.0;
  ParticleFilter pf(cfg, 9);
  pf.initialize(Vector2d(0, 0), 50.0, 0.0);
  // Gaussian prior N(0, 50^2) x Gaussian fix N(z, 10^2): posterior mean z * 2500 / 2600.
  const Vector2d z(30, -20);
  pf.updatePosition(z, 100.0 * Eigen::Matrix2d::Identity());
  const Vector2d expect = z * 2500.0 / 2600.0;
  EXPECT_NEAR((pf.mean() - expect).norm(), 0.0, 1.5);
  // Resampled (ess fraction 1): equal weights afterwards.
  for (double w : pf.weights()) EXPECT_DOUBLE_EQ(w, 1.0 / 2000);
  EXPECT_NEAR(pf.state().position_covariance(0, 0), 2500.0 * 100.0 / 2600.0, 15.0);
}

TEST(ParticleFilter, RejectsBadInput) {
  ParticleFilterConfig bad;
  bad.num_particles = 0;
  EXPECT_THROW(ParticleFilter(bad, 1), std::invalid_argument);
  ParticleFilter pf(ParticleFilterConfig(), 1);
  pf.initialize(Vector2d(0, 0), 1.0, 10.0);
  EXPECT_THROW(pf.predictTo(5.0), std::invalid_argument);
  EXPECT_THROW(pf.updatePosition(Vector2d(0, 0), -Eigen::Matrix2d::Identity()), std::invalid_argument);
}

namespace {
/** Steady-state update cycles of a filter with `cfg` allocate nothing; a cloud copy does. */
void expectUpdatesAllocateNothing(const ParticleFilterConfig& cfg) {
  ParticleFilter pf(cfg, 3);
  pf.initialize(Vector2d(1000, 1000), 10.0, 0.0);
  const std::vector<RangeObservation> obs{{{700, 700}, 424.0, 1.0}, {{700, 2700}, 1720.0, 1.0}};
  std::vector<double> log_lik(1000, -1.0);
  Vector2d z(1000, 1000);
  double t = 0.0;
  auto cycle = [&] {
    for (int k = 0; k < 10; ++k) {
      t += 1.0;
      pf.predictTo(t);
    }
    z += Vector2d(10.0, 2.0);
    pf.updatePosition(z, 2.0 * Eigen::Matrix2d::Identity());
    pf.updateRanges(obs);
    pf.applyMotion();
    pf.updateLogLikelihood(log_lik);
    EXPECT_TRUE(pf.state().position.allFinite());
  };
  for (int k = 0; k < 50; ++k) cycle();  // fills the velocity window (reused in place)
  g_allocations = 0;
  g_count_allocations = true;
  for (int k = 0; k < 50; ++k) cycle();
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  // the counter counts: a copy of the cloud allocates
  g_count_allocations = true;
  const auto copy = pf.particles();
  g_count_allocations = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(copy.size(), 1000u);
}
}  // namespace

TEST(ParticleFilter, UpdatesAllocateNothing) {
#ifdef MROBOT_TEST_ASAN
  GTEST_SKIP() << "malloc belongs to AddressSanitizer in this build";
#endif
  expectUpdatesAllocateNothing(ParticleFilterConfig());
}

TEST(ParticleFilter, ConstantVelocityUpdatesAllocateNothing) {
#ifdef MROBOT_TEST_ASAN
  GTEST_SKIP() << "malloc belongs to AddressSanitizer in this build";
#endif
  ParticleFilterConfig cfg;
  cfg.motion_model = MotionModel::kConstantVelocity;
  expectUpdatesAllocateNothing(cfg);
}

/** The same 30 fixes of a straight track, predicting every `step` seconds in between. */
class PredictCadence : public ::testing::TestWithParam<MotionModel> {};

TEST_P(PredictCadence, ResultDoesNotDependOnHowOftenItPredicts) {
  // The motion between updates is drawn once per interval (running average) or by the exact
  // discretisation (constant velocity): predicting every 0.5 s or only at the update gives the
  // same random stream and the same cloud, bit for bit.
  auto run = [](double step) {
    ParticleFilterConfig cfg;
    cfg.motion_model = GetParam();
    ParticleFilter pf(cfg, 11);
    pf.initialize(Vector2d(0, 0), 5.0, 0.0);
    double t = 0.0;
    for (int k = 1; k <= 30; ++k) {
      while (t + step < 10.0 * k - 1e-9) {
        t += step;
        pf.predictTo(t);
        (void)pf.state();
      }
      t = 10.0 * k;
      pf.predictTo(t);
      pf.updatePosition(Vector2d(15.0 * k, 5.0 * k), 4.0 * Eigen::Matrix2d::Identity());
    }
    pf.predictTo(t + 7.0);
    return pf.state();
  };
  const TrackerState a = run(0.5), b = run(10.0);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.position_covariance, b.position_covariance);
  EXPECT_NEAR(a.speed_mps, 1.58, 0.2);  // (15, 5) m per 10 s
}

INSTANTIATE_TEST_SUITE_P(MotionModels, PredictCadence,
                         ::testing::Values(MotionModel::kRunningAverage, MotionModel::kConstantVelocity),
                         [](const ::testing::TestParamInfo<MotionModel>& info) {
                           return std::string(info.param == MotionModel::kRunningAverage ? "RunningAverage"
                                                                                         : "ConstantVelocity");
                         });

TEST(ParticleFilter, PendingMotionSpreadsTheCovariance) {
  // Between updates the covariance grows by sigma_v^2 dt^2 + q^2 dt per axis (Eqs. 5.1-5.2
  // with the held jitter); drawing the motion keeps that spread in expectation.
  ParticleFilterConfig cfg;
  cfg.num_particles = 20000;
  ParticleFilter pf(cfg, 4);
  pf.initialize(Vector2d(0, 0), 2.0, 0.0);
  const double s2 = cfg.unknown_velocity_sigma_mps * cfg.unknown_velocity_sigma_mps * 100.0 + 10.0 + 4.0;
  pf.predictTo(10.0);
  const TrackerState before = pf.state();
  pf.applyMotion();
  const TrackerState after = pf.state();
  EXPECT_NEAR(before.position_covariance(0, 0), s2, 0.05 * s2);
  EXPECT_NEAR(after.position_covariance(0, 0), s2, 0.05 * s2);
  EXPECT_NEAR(after.position_covariance(1, 1), s2, 0.05 * s2);
  EXPECT_NEAR(after.position.norm(), 0.0, 0.5);
}

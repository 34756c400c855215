// Dead-reckoning drift growth and range-fix correction of the UUV estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "vehicle_sims/world.h"

using namespace vehicle_sims;

namespace {

class DrTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg.dead_reckoning.drift_fraction = 0.03;
    cfg.dead_reckoning.direction_walk_rad_per_sqrt_m = 0.0;
  }
  /** Drive straight east for `dist` metres of true travel. */
  static void driveEast(Uuv& u, double dist) {
    u.setWaypoints({Waypoint{u.truePose().x + dist + 1000.0, u.truePose().y, u.truePose().z, 1.0, 0, 0, false}});
    const double start = u.distanceTravelled();
    while (u.distanceTravelled() - start < dist) u.step(0.1);
  }
  /** Square loop of side `side` on the estimate. */
  static void driveSquare(Uuv& u, double side) {
    const Pose p = u.truePose();
    std::vector<Waypoint> w;
    const double xs[] = {side, side, 0, 0}, ys[] = {0, side, side, 0};
    for (int k = 0; k < 4; ++k) w.push_back(Waypoint{p.x + xs[k], p.y + ys[k], p.z, 2.0, 0, 0, false});
    u.setWaypoints(w);
    for (int i = 0; i < 100000 && u.hasActiveWaypoint(); ++i) u.step(0.1);
  }
  UuvConfig cfg;
};

}  // namespace

TEST_F(DrTest, ErrorIsDriftFractionTimesDistanceOnAStraightLine) {
  Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(42));
  driveEast(u, 2000.0);
  const double d = u.distanceTravelled();
  // Straight, constant speed, no direction walk: |error| = f * d exactly (up to the ramp-up).
  EXPECT_NEAR(u.estimateError(), 0.03 * d, 1e-6 * d);
  EXPECT_NEAR(u.estimateSigma(), 0.03 * d, 1e-6 * d);  // sigma grows at the same rate
  // Depth and yaw are measured directly.
  EXPECT_DOUBLE_EQ(u.estimatedPose().z, u.truePose().z);
  EXPECT_DOUBLE_EQ(u.estimatedPose().yaw, u.truePose().yaw);
}

TEST_F(DrTest, ErrorGrowsWithDistanceNotDisplacement) {
  // A closed loop returns to the start but the error keeps the distance-travelled scale
  // (a pure heading-bias model would cancel to ~0 here).
  cfg.dead_reckoning.direction_walk_rad_per_sqrt_m = 0.01;
  double sum_ratio = 0.0;
  const int seeds = 8;
  for (int s = 0; s < seeds; ++s) {
    Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(100 + s));
    driveSquare(u, 300.0);
    const double ratio = u.estimateError() / (0.03 * u.distanceTravelled());
    EXPECT_LE(ratio, 1.0 + 1e-9);
    EXPECT_GT(ratio, 0.5);
    sum_ratio += ratio;
  }
  EXPECT_GT(sum_ratio / seeds, 0.8);
}

TEST_F(DrTest, SameSeedSameDriftDifferentSeedDifferentDrift) {
  cfg.dead_reckoning.direction_walk_rad_per_sqrt_m = 0.01;
  Uuv a("a", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(7));
  Uuv b("b", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(7));
  Uuv c("c", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(8));
  driveSquare(a, 200.0);
  driveSquare(b, 200.0);
  driveSquare(c, 200.0);
  EXPECT_EQ(a.estimatedPose().x, b.estimatedPose().x);
  EXPECT_EQ(a.estimatedPose().y, b.estimatedPose().y);
  EXPECT_NE(a.estimatedPose().x, c.estimatedPose().x);
}

TEST_F(DrTest, DisabledMeansPerfectNavigation) {
  cfg.dead_reckoning.enabled = false;
  Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(1));
  driveEast(u, 500.0);
  EXPECT_NEAR(u.estimateError(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(u.estimateSigma(), 0.0);
}

TEST_F(DrTest, SingleRangeFixMatchesScalarKalmanAlongBeaconLine) {
  DeadReckoningConfig dc;
  dc.initial_sigma_m = 10.0;
  DeadReckoning dr(dc, std::mt19937_64(1));
  dr.reset(100.0, 0.0);
  const Eigen::Vector2d beacon(0.0, 0.0);
  const double sr = 5.0, r = 80.0;  // measured range 80 m, predicted 100 m
  const double innov = dr.applyRangeFix(beacon, r, sr);
  EXPECT_NEAR(innov, -20.0, 1e-12);
  const double k = 100.0 / (100.0 + 25.0);
  EXPECT_NEAR(dr.estimate().x(), 100.0 - k * 20.0, 1e-9);  // moved along the beacon->estimate line
  EXPECT_NEAR(dr.estimate().y(), 0.0, 1e-12);
  EXPECT_NEAR(dr.covariance()(0, 0), 100.0 * 25.0 / 125.0, 1e-9);  // radial shrinks
  EXPECT_NEAR(dr.covariance()(1, 1), 100.0, 1e-9);                 // tangential unchanged
  EXPECT_NEAR(dr.sigma(), 10.0, 1e-9);
}

TEST_F(DrTest, RangeFixesReduceTheError) {
  cfg.dead_reckoning.direction_walk_rad_per_sqrt_m = 0.01;
  Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(5));
  driveEast(u, 1500.0);
  const double err0 = u.estimateError();
  const double sigma0 = u.estimateSigma();
  ASSERT_GT(err0, 30.0);
  std::mt19937_64 noise(9);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector2d beacons[] = {{0.0, 0.0}, {1500.0, 1000.0}, {700.0, -1200.0}};
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector2d b = beacons[k % 3];
    const double r = std::hypot(u.truePose().x - b.x(), u.truePose().y - b.y()) + n(noise);
    u.applyRangeFix(b, r, 1.0);
  }
  EXPECT_LT(u.estimateError(), 0.1 * err0);
  EXPECT_LT(u.estimateError(), 5.0);
  EXPECT_LT(u.estimateSigma(), 0.1 * sigma0);
  // Covariance stays symmetric positive definite.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(u.estimateCovariance());
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST_F(DrTest, SlantRangeFromBeaconAtDepth) {
  cfg.dead_reckoning.initial_sigma_m = 20.0;
  cfg.dead_reckoning.drift_fraction = 0.0;
  Uuv u("uuv1", cfg, Pose{0, 0, -30, 0}, std::mt19937_64(5));
  // Estimate == truth (0,0); beacon on the surface 40 m east: slant = hypot(40, 30) = 50.
  const double innov = u.applyRangeFix3d(Eigen::Vector3d(40, 0, 0), 50.0, 0.5);
  EXPECT_NEAR(innov, 0.0, 1e-9);
  EXPECT_NEAR(u.estimateError(), 0.0, 1e-9);
}

TEST_F(DrTest, BadRangeFixRejected) {
  Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(5));
  EXPECT_THROW(u.applyRangeFix(Eigen::Vector2d(std::nan(""), 0), 10, 1), std::invalid_argument);
  EXPECT_THROW(u.applyRangeFix(Eigen::Vector2d(1, 0), -1, 1), std::invalid_argument);
  EXPECT_THROW(u.applyRangeFix(Eigen::Vector2d(1, 0), 10, 0), std::invalid_argument);
  EXPECT_THROW(u.applyRangeFix(Eigen::Vector2d(1, 0), std::nan(""), 1), std::invalid_argument);
  try {
    u.applyRangeFix(Eigen::Vector2d(1, 0), 10, -2);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma_m"), std::string::npos);
  }
}

TEST_F(DrTest, WaypointAcceptanceUsesTheEstimate) {
  cfg.dead_reckoning.drift_fraction = 0.05;
  Uuv u("uuv1", cfg, Pose{0, 0, -5, 0}, std::mt19937_64(11));
  const Waypoint w{1000, 0, -5, 3.0, 0, 0, false};
  u.setWaypoints({w});
  for (int i = 0; i < 20000 && u.hasActiveWaypoint(); ++i) u.step(0.1);
  auto ev = u.takeReachedEvents();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_LE(std::hypot(ev[0].estimated_pose.x - w.x, ev[0].estimated_pose.y - w.y), 3.0);
  // The truth is off by roughly the DR error (~5 % of ~1000 m).
  EXPECT_GT(std::hypot(ev[0].true_pose.x - w.x, ev[0].true_pose.y - w.y), 20.0);
}

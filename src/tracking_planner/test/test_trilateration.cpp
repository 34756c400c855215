#include <gtest/gtest.h>

#include <random>

#include "tracking_planner/trilateration.h"

using namespace tracking_planner;
using Eigen::Vector2d;

TEST(Trilateration, ExactForNoiseFreeRanges) {
  const std::vector<Vector2d> anchors{{700, 700}, {700, 2700}, {2000, 2000}};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-500, 6000), uy(-500, 4000);
  for (int k = 0; k < 200; ++k) {
    const Vector2d t(ux(rng), uy(rng));
    std::vector<double> r;
    for (const auto& a : anchors) r.push_back((t - a).norm());
    TrilaterationOptions o;
    o.max_gdop = 1e9;
    const auto res = trilaterate(anchors, r, o);
    ASSERT_EQ(res.status, TrilaterationStatus::kOk) << res.message;
    EXPECT_NEAR((res.position - t).norm(), 0.0, 1e-5) << t.transpose();
    EXPECT_NEAR(res.residual_rms_m, 0.0, 1e-6);
  }
}

TEST(Trilateration, CovarianceMatchesMonteCarlo) {
  const std::vector<Vector2d> anchors{{0, 0}, {2000, 0}, {1000, 1800}};
  const Vector2d t(900, 700);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  TrilaterationResult last;
  const int kN = 4000;
  for (int k = 0; k < kN; ++k) {
    std::vector<double> r;
    for (const auto& a : anchors) r.push_back((t - a).norm() + n(rng));
    last = trilaterate(anchors, r);
    ASSERT_TRUE(last.ok());
    const Vector2d e = last.position - t;
    c += e * e.transpose() / kN;
  }
  EXPECT_NEAR(c.trace(), last.covariance.trace(), 0.1 * last.covariance.trace());
}

TEST(Trilateration, ReportsCollinearAnchors) {
  const std::vector<Vector2d> anchors{{0, 0}, {1000, 0}, {2500, 0}};
  const Vector2d t(800, 600);
  std::vector<double> r;
  for (const auto& a : anchors) r.push_back((t - a).norm());
  const auto res = trilaterate(anchors, r);
  EXPECT_EQ(res.status, TrilaterationStatus::kDegenerate);
  EXPECT_FALSE(res.message.empty());
}

TEST(Trilateration, ReportsCoincidentAnchorsAndHighGdop) {
  const std::vector<Vector2d> same{{5, 5}, {5, 5}, {5, 5}};
  EXPECT_EQ(trilaterate(same, {10, 10, 10}).status, TrilaterationStatus::kDegenerate);
  // Nearly collinear from far away: a target 20 km from a 1 km baseline triangle.
  const std::vector<Vector2d> small{{0, 0}, {1000, 0}, {500, 800}};
  const Vector2d t(30000, 300);
  std::vector<double> r;
  for (const auto& a : small) r.push_back((t - a).norm());
  const auto res = trilaterate(small, r);
  EXPECT_EQ(res.status, TrilaterationStatus::kDegenerate);
  EXPECT_GT(res.gdop, 20.0);
}

TEST(Trilateration, InsufficientAndBadInput) {
  EXPECT_EQ(trilaterate({{0, 0}, {1, 0}}, {1, 1}).status, TrilaterationStatus::kInsufficientData);
  EXPECT_THROW(trilaterate({{0, 0}, {1, 0}, {0, 1}}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(trilaterate({{0, 0}, {1, 0}, {0, 1}}, {1, -1, 1}), std::invalid_argument);
  EXPECT_THROW(trilaterate({{0, 0}, {1, 0}, {0, 1}}, {1, std::nan(""), 1}), std::invalid_argument);
}

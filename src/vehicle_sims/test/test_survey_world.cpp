// The survey's world in vehicle_sims' core: footprint geometry, environment checks, the nadir
// camera model and the target renderer.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/core.hpp>

#include "vehicle_sims/camera_model.h"
#include "vehicle_sims/floating_target.h"
#include "vehicle_sims/footprint.h"
#include "vehicle_sims/target_renderer.h"
#include "footprint_compare.h"

using namespace vehicle_sims;

using vehicle_sims::test::cornerError;

TEST(Footprint, FromCornersGivesPoseAndSize) {
  const Footprint f = Footprint::fromCorners(Vec2(0, 0), Vec2(2.4, 0), Vec2(2.4, 1.4));
  EXPECT_NEAR(f.length(), 2.4, 1e-12);
  EXPECT_NEAR(f.width(), 1.4, 1e-12);
  EXPECT_NEAR(f.centre().x(), 1.2, 1e-12);
  EXPECT_NEAR(f.centre().y(), 0.7, 1e-12);
  EXPECT_NEAR(f.yaw(), 0.0, 1e-12);
  EXPECT_TRUE(f.contains(Vec2(1.0, 1.0)));
  EXPECT_NEAR(f.distanceTo(Vec2(3.4, 0.7)), 1.0, 1e-12);
  EXPECT_NEAR(f.distanceTo(Vec2(2.4 + 3.0, 1.4 + 4.0)), 5.0, 1e-12);
}

TEST(Footprint, RoundTripThroughCorners) {
  const Footprint f = Footprint::fromPose(Vec2(1.0, -2.0), 0.7, 3.0, 1.0);
  const auto c = f.threeCorners();
  const Footprint g = Footprint::fromCorners(c[0], c[1], c[2]);
  EXPECT_LT(cornerError(f, g), 1e-9);
}

TEST(Footprint, DegenerateCornersRejected) {
  // Collinear points: the degenerate footprint.
  try {
    Footprint::fromCorners(Vec2(0, 0), Vec2(1, 1), Vec2(2, 2));
    FAIL() << "collinear corners accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Footprint::fromCorners(Vec2(0, 0), Vec2(0, 0), Vec2(1, 0)), std::invalid_argument);
  EXPECT_THROW(Footprint::fromCorners(Vec2(0, 0), Vec2(2, 0), Vec2(3, 1)), std::invalid_argument);  // 45 deg skew
  EXPECT_THROW(Footprint::fromCorners(Vec2(0, 0), Vec2(NAN, 0), Vec2(1, 1)), std::invalid_argument);
  EXPECT_THROW(Footprint::fromPose(Vec2(0, 0), 0.0, -1.0, 1.0), std::invalid_argument);
}

TEST(Environment, TargetLargerThanTankRejected) {
  Environment tank;  // Aquatron: 7.5 m radius, 1 m wall margin
  const Footprint big = Footprint::fromPose(Vec2(0, 0), 0.0, 14.0, 3.0);
  try {
    tank.checkTargetFits(big, 0.5);
    FAIL() << "a 14 m target fits a 15 m tank with 1 m margin?";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(tank.checkTargetFits(Footprint::fromPose(Vec2(0, 0), 0.0, 2.4, 1.4), 0.2));
  EXPECT_THROW(tank.checkTargetFits(Footprint::fromPose(Vec2(0, 0), 0.0, 2.4, 1.4), 5.0), std::invalid_argument);
  Environment sea;
  sea.bounded = false;
  sea.water_depth_m = 30.0;
  EXPECT_NO_THROW(sea.checkTargetFits(big, 0.5));
}

TEST(CameraModel, ProjectUnprojectRoundTrip) {
  const CameraModel cam = CameraModel::fromFov(640, 480, 1.6);
  Pose3 pose;
  pose.position = Vec3(1.0, 2.0, 5.0);
  pose.yaw_rad = 0.8;
  for (const Vec3& p : {Vec3(1.5, 2.5, 0.2), Vec3(0.0, 1.0, 0.0), Vec3(3.0, 2.0, 0.2)}) {
    Eigen::Vector2d uv;
    ASSERT_TRUE(cam.project(pose, p, &uv));
    const Vec3 q = cam.unproject(pose, uv, p.z());
    EXPECT_LT((q - p).norm(), 1e-9);
  }
  // Forward (body +x) appears towards the top of the image.
  Pose3 p0;
  p0.position = Vec3(0, 0, 5);
  Eigen::Vector2d uv;
  ASSERT_TRUE(cam.project(p0, Vec3(1, 0, 0), &uv));
  EXPECT_LT(uv.y(), cam.cy);
  EXPECT_NEAR(uv.x(), cam.cx, 1e-9);
  EXPECT_FALSE(cam.project(p0, Vec3(0, 0, 6), &uv));
}

// The water is rendered in one pass: the same pixels as water -> 16 bits, + noise, -> 8 bits
// saturated (the image the survey results were produced with).
TEST(Renderer, WaterNoiseAsThreePasses) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 1.6);
  TargetModel far_away;
  far_away.pose.position = Vec2(1e4, 1e4);  // out of view: only water
  Pose3 uav;
  uav.position = Vec3(0.0, 0.0, 3.0);
  for (const double sigma : {6.0, 60.0}) {  // 60: many pixels saturate at 0 or 255
    RenderConfig cfg;
    cfg.noise_sigma = sigma;
    for (std::uint64_t seed : {1u, 7u, 12345u}) {
      std::mt19937_64 a(seed), b(seed);
      const cv::Mat img = renderNadirImage(cam, uav, far_away, a, cfg);
      cv::RNG cvrng(b());
      cv::Mat noise(cam.height_px, cam.width_px, CV_16SC3), water16;
      cvrng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(cfg.noise_sigma));
      cv::Mat(cam.height_px, cam.width_px, CV_8UC3, cfg.water_bgr).convertTo(water16, CV_16SC3);
      water16 += noise;
      cv::Mat expected;
      water16.convertTo(expected, CV_8UC3);
      EXPECT_EQ(cv::norm(img, expected, cv::NORM_INF), 0.0) << "sigma " << sigma << ", seed " << seed;
    }
  }
}

TEST(Renderer, SameSeedSameImage) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 1.6);
  TargetModel barge;
  Pose3 uav;
  uav.position = Vec3(0.0, 0.0, 3.0);
  std::mt19937_64 a(9), b(9);
  const cv::Mat ia = renderNadirImage(cam, uav, barge, a), ib = renderNadirImage(cam, uav, barge, b);
  EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0);
}

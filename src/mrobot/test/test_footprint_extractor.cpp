// OpenCV footprint extraction from synthetic nadir images (within 5 cm on the barge); the
// footprint, camera model and renderer themselves: vehicle_sims/test/test_survey_world.cpp.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "mrobot/world_model.h"
#include "mrobot/footprint_extractor.h"
#include "vehicle_sims/target_renderer.h"
#include "footprint_compare.h"

using namespace mrobot;

using vehicle_sims::test::cornerError;

class Extraction : public ::testing::TestWithParam<std::tuple<double, double, double, double>> {};

TEST_P(Extraction, BargeFootprintWithin5cm) {
  const auto [tx, ty, tyaw, uav_yaw] = GetParam();
  const CameraModel cam = CameraModel::fromFov(640, 480, 1.6);
  TargetModel barge;  // 2.4 x 1.4, freeboard 0.2, draft 0.2
  barge.pose.position = Vec2(tx, ty);
  barge.pose.yaw_rad = tyaw;
  Pose3 uav;  // over the *reported* position (origin), not the true one
  uav.position = Vec3(0.0, 0.0, 3.3);
  uav.yaw_rad = uav_yaw;
  std::mt19937_64 rng(42);
  const cv::Mat img = renderNadirImage(cam, uav, barge, rng);
  const Footprint fp = FootprintExtractor().extract(img, cam, uav, barge.height_m);
  EXPECT_LT(cornerError(fp, barge.footprint()), 0.05);
  EXPECT_NEAR(fp.length(), 2.4, 0.05);
  EXPECT_NEAR(fp.width(), 1.4, 0.05);
  EXPECT_GE(fp.length(), fp.width());
}

INSTANTIATE_TEST_SUITE_P(Poses, Extraction,
                         ::testing::Values(std::make_tuple(0.0, 0.0, 0.0, 0.0), std::make_tuple(0.3, 0.2, 0.35, 0.0),
                                           std::make_tuple(-0.4, 0.3, 1.2, 2.0), std::make_tuple(0.2, -0.5, -0.8, -1.0),
                                           std::make_tuple(0.5, 0.4, 1.5708, 0.5)));

TEST(ExtractionMore, CatamaranPartsGiveOverallFootprint) {
  const CameraModel cam = CameraModel::fromFov(640, 480, 1.6);
  TargetModel cat;
  cat.length_m = 1.8;
  cat.width_m = 1.2;
  cat.height_m = 0.45;
  cat.pose.position = Vec2(0.1, 0.2);
  cat.pose.yaw_rad = -0.6;
  HullPart p1, p2, frame;
  p1.centre = Vec2(0.0, 0.45);
  p1.length_m = 1.8;
  p1.width_m = 0.3;
  p1.z_min_m = -0.2;
  p1.z_max_m = 0.15;
  p2 = p1;
  p2.centre = Vec2(0.0, -0.45);
  frame.length_m = 0.9;
  frame.width_m = 1.2;
  frame.z_min_m = 0.3;
  frame.z_max_m = 0.45;
  cat.parts = {p1, p2, frame};
  Pose3 uav;
  uav.position = Vec3(0.0, 0.0, 3.5);
  std::mt19937_64 rng(3);
  const cv::Mat img = renderNadirImage(cam, uav, cat, rng);
  // Mapped onto the 0.45 m top plane, the lower pontoon tops (0.15 m) appear slightly
  // smaller: allow 10 cm.
  const Footprint fp = FootprintExtractor().extract(img, cam, uav, cat.height_m);
  EXPECT_LT(cornerError(fp, cat.footprint()), 0.10);
}

TEST(ExtractionMore, NoTargetOrCutOffTargetRejected) {
  const CameraModel cam = CameraModel::fromFov(640, 480, 1.6);
  TargetModel barge;
  std::mt19937_64 rng(1);
  Pose3 uav;
  uav.position = Vec3(20.0, 0.0, 3.3);  // looking at water only
  EXPECT_THROW(FootprintExtractor().extract(renderNadirImage(cam, uav, barge, rng), cam, uav, 0.2), std::runtime_error);
  uav.position = Vec3(1.8, 0.0, 2.0);  // barge cut by the image border
  EXPECT_THROW(FootprintExtractor().extract(renderNadirImage(cam, uav, barge, rng), cam, uav, 0.2), std::runtime_error);
  cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(FootprintExtractor().extract(gray, cam, uav, 0.2), std::invalid_argument);
}

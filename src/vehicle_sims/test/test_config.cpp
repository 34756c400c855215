// Validation of the config structs: every error names the bad field.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "vehicle_sims/world.h"

using namespace vehicle_sims;

namespace {
/** The message of the std::invalid_argument thrown by f(), or "" if none. */
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

class ConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg.name = "uuv1";
    cfg.type = VehicleType::Uuv;
    cfg.initial_pose = Pose{0, 0, -5, 0};
  }
  VehicleConfig cfg;
};
}  // namespace

TEST_F(ConfigTest, DefaultsAreValidForEveryType) {
  for (VehicleType t : {VehicleType::Uuv, VehicleType::Usv, VehicleType::Uav, VehicleType::Target}) {
    cfg.type = t;
    cfg.initial_pose.z = 0.0;
    EXPECT_NO_THROW(cfg.validate()) << toString(t);
    EXPECT_NO_THROW(makeVehicle(cfg)) << toString(t);
  }
}

TEST_F(ConfigTest, MissingNameRejected) {
  cfg.name = "";
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("name"), std::string::npos);
  cfg.name = "1uuv";
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("name"), std::string::npos);
  cfg.name = "uuv/1";
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("name"), std::string::npos);
}

TEST_F(ConfigTest, NegativeSpeedRejectedByName) {
  cfg.uuv.cruise_speed_mps = -1.0;
  const std::string e = errorOf([&] { cfg.validate(); });
  EXPECT_NE(e.find("uuv.cruise_speed_mps"), std::string::npos) << e;
  cfg.uuv.cruise_speed_mps = 1.0;
  cfg.uuv.min_speed_mps = -0.1;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("uuv.min_speed_mps"), std::string::npos);
}

TEST_F(ConfigTest, CruiseAboveMaxRejected) {
  cfg.type = VehicleType::Usv;
  cfg.usv.cruise_speed_mps = 3.0;
  cfg.usv.max_speed_mps = 2.0;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("usv.cruise_speed_mps"), std::string::npos);
}

TEST_F(ConfigTest, NanRejectedByName) {
  cfg.initial_pose.x = std::nan("");
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("initial_pose.x"), std::string::npos);
  cfg.initial_pose.x = 0.0;
  cfg.uuv.max_turn_rate_rad_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("uuv.max_turn_rate_rad_s"), std::string::npos);
  cfg.uuv.max_turn_rate_rad_s = 0.2;
  cfg.uuv.dead_reckoning.drift_fraction = std::nan("");
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("uuv.dead_reckoning.drift_fraction"), std::string::npos);
}

TEST_F(ConfigTest, AcceptanceRadiusMustBePositive) {
  cfg.uuv.acceptance_radius_m = 0.0;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("uuv.acceptance_radius_m"), std::string::npos);
  cfg.type = VehicleType::Uav;
  cfg.initial_pose.z = 0.0;
  cfg.uav.acceptance_radius_m = -1.0;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("uav.acceptance_radius_m"), std::string::npos);
}

TEST_F(ConfigTest, OnlyTheSelectedSectionIsValidated) {
  cfg.usv.cruise_speed_mps = -1.0;  // ignored for a UUV
  EXPECT_NO_THROW(cfg.validate());
}

TEST_F(ConfigTest, EnvelopeOfInitialPose) {
  cfg.initial_pose.z = 3.0;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("initial_pose.z"), std::string::npos);
  cfg.type = VehicleType::Uav;
  cfg.initial_pose.z = -1.0;
  EXPECT_NE(errorOf([&] { cfg.validate(); }).find("initial_pose.z"), std::string::npos);
}

TEST(ConfigStrings, UnknownTypeNamed) {
  EXPECT_EQ(vehicleTypeFromString("usv"), VehicleType::Usv);
  const std::string e = errorOf([] { vehicleTypeFromString("submarine"); });
  EXPECT_NE(e.find("type"), std::string::npos);
  EXPECT_NE(e.find("submarine"), std::string::npos);
  EXPECT_NE(errorOf([] { targetTriggerFromString("z_ge", "target.legs[0].trigger"); }).find("target.legs[0].trigger"),
            std::string::npos);
  EXPECT_NE(errorOf([] { targetModeFromString("drifting", "target.mode"); }).find("target.mode"), std::string::npos);
}

TEST(ConfigTarget, WaypointModeNeedsWaypoints) {
  TargetConfig t;
  t.mode = TargetConfig::Mode::Waypoints;
  EXPECT_NE(errorOf([&] { t.validate(); }).find("target.waypoints"), std::string::npos);
  t.waypoints.push_back(Waypoint{std::nan(""), 0, 0, 0, 0, 0, false});
  EXPECT_NE(errorOf([&] { t.validate(); }).find("target.waypoints[0].x"), std::string::npos);
}

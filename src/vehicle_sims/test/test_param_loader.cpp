// Parameter-server (XmlRpc) parsing of vehicle_sim_node's configuration. No master needed.
#include <gtest/gtest.h>

#include <string>

#include "ros/param_loader.h"
#include "vehicle_sims/angles.h"

using namespace vehicle_sims;
using XmlRpc::XmlRpcValue;

namespace {

XmlRpcValue goodUuv(bool with_name = true, bool with_type = true) {
  XmlRpcValue p;
  if (with_name) p["name"] = std::string("uuv1");
  if (with_type) p["type"] = std::string("uuv");
  p["seed"] = 7;
  p["step_s"] = 0.05;
  p["initial_pose"]["x"] = 700;
  p["initial_pose"]["y"] = 700.5;
  p["initial_pose"]["z"] = -10.0;
  p["uuv"]["cruise_speed_mps"] = 1.2;
  p["uuv"]["dead_reckoning"]["drift_fraction"] = 0.02;
  return p;
}

std::string errorOf(const XmlRpcValue& p) {
  try {
    parseNodeConfig(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParamLoader, GoodUuvAccepted) {
  const NodeConfig c = parseNodeConfig(goodUuv());
  EXPECT_EQ(c.vehicle.name, "uuv1");
  EXPECT_EQ(c.vehicle.type, VehicleType::Uuv);
  EXPECT_EQ(c.vehicle.seed, 7u);
  EXPECT_DOUBLE_EQ(c.step_s, 0.05);
  EXPECT_DOUBLE_EQ(c.vehicle.initial_pose.x, 700.0);  // int accepted as a number
  EXPECT_DOUBLE_EQ(c.vehicle.initial_pose.y, 700.5);
  EXPECT_DOUBLE_EQ(c.vehicle.uuv.cruise_speed_mps, 1.2);
  EXPECT_DOUBLE_EQ(c.vehicle.uuv.dead_reckoning.drift_fraction, 0.02);
  EXPECT_DOUBLE_EQ(c.vehicle.uuv.max_speed_mps, UuvConfig{}.max_speed_mps);  // default kept
}

TEST(ParamLoader, MissingFieldsNamed) {
  XmlRpcValue p = goodUuv(false, true);
  EXPECT_NE(errorOf(p).find("parameters: missing key 'name'"), std::string::npos) << errorOf(p);
  p = goodUuv(true, false);
  EXPECT_NE(errorOf(p).find("missing key 'type'"), std::string::npos);
}

TEST(ParamLoader, NegativeSpeedNamed) {
  XmlRpcValue p = goodUuv();
  p["uuv"]["cruise_speed_mps"] = -1.0;
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("uuv.cruise_speed_mps"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
}

TEST(ParamLoader, UnknownTypeAndKeysNamed) {
  XmlRpcValue p = goodUuv();
  p["type"] = std::string("submarine");
  EXPECT_NE(errorOf(p).find("unknown vehicle type 'submarine'"), std::string::npos);
  p = goodUuv();
  p["uuv"]["crusie_speed_mps"] = 1.0;
  EXPECT_NE(errorOf(p).find("uuv: unknown key 'crusie_speed_mps'"), std::string::npos) << errorOf(p);
  p = goodUuv();
  p["uuv"]["max_speed_mps"] = std::string("fast");
  EXPECT_NE(errorOf(p).find("uuv.max_speed_mps: expected a finite number"), std::string::npos);
  p = goodUuv();
  p["step_s"] = 0.0;
  EXPECT_NE(errorOf(p).find("step_s"), std::string::npos);
}

XmlRpcValue target() {
  XmlRpcValue p;
  p["name"] = std::string("target");
  p["type"] = std::string("target");
  p["target"]["speed_kn"] = 4;
  p["target"]["legs"][0]["trigger"] = std::string("x_ge");
  p["target"]["legs"][0]["value"] = 4000;
  p["target"]["legs"][0]["heading_change_deg"] = 17.0;
  return p;
}

TEST(ParamLoader, TargetLegsInDegrees) {
  XmlRpcValue p = target();
  const NodeConfig c = parseNodeConfig(p);
  ASSERT_EQ(c.vehicle.target.legs.size(), 1u);
  EXPECT_TRUE(c.vehicle.target.legs[0].relative);
  EXPECT_NEAR(c.vehicle.target.legs[0].heading_rad, 17.0 * vehicle_sims::kPi / 180.0, 1e-12);
  EXPECT_NEAR(c.vehicle.target.speed_mps, 4 * 0.5144, 1e-12);
  p["target"]["legs"][0]["heading_deg"] = 3.0;  // two heading keys
  EXPECT_NE(errorOf(p).find("target.legs[0]: exactly one of"), std::string::npos) << errorOf(p);
  p = target();
  p["target"]["legs"][0]["trigger"] = std::string("z_ge");
  EXPECT_NE(errorOf(p).find("target.legs[0].trigger"), std::string::npos);
}

// Lockstep World harness and the factory.
#include <gtest/gtest.h>

#include "vehicle_sims/world.h"

using namespace vehicle_sims;

namespace {
VehicleConfig cfgOf(const std::string& name, VehicleType t) {
  VehicleConfig c;
  c.name = name;
  c.type = t;
  c.initial_pose.z = t == VehicleType::Uuv ? -5.0 : (t == VehicleType::Uav ? 10.0 : 0.0);
  return c;
}
}  // namespace

TEST(World, StepsAllVehiclesInLockstep) {
  World w;
  w.add(cfgOf("uuv1", VehicleType::Uuv));
  w.add(cfgOf("usv", VehicleType::Usv));
  w.add(cfgOf("uav", VehicleType::Uav));
  w.add(cfgOf("target", VehicleType::Target));
  EXPECT_EQ(w.size(), 4u);
  w.as<Usv>("usv").setHeadingCommand(0.0, 1.0);
  w.run(10.05, 0.1);
  EXPECT_NEAR(w.time(), 10.05, 1e-9);
  for (const auto& v : w.vehicles()) EXPECT_NEAR(v->time(), 10.05, 1e-9) << v->name();
  EXPECT_GT(w.vehicle("target").truePose().x, 10.0);  // default target drives east at 2 kn
  EXPECT_GT(w.vehicle("usv").truePose().x, 1.0);
}

TEST(World, LookupAndDuplicates) {
  World w;
  w.add(cfgOf("a", VehicleType::Uuv));
  EXPECT_THROW(w.add(cfgOf("a", VehicleType::Usv)), std::invalid_argument);
  EXPECT_THROW(w.vehicle("nope"), std::out_of_range);
  EXPECT_EQ(w.find("nope"), nullptr);
  EXPECT_THROW(w.as<Usv>("a"), std::invalid_argument);
  EXPECT_NO_THROW(w.as<Uuv>("a"));
  EXPECT_THROW(w.step(-1.0), std::invalid_argument);
  EXPECT_THROW(w.add(std::unique_ptr<Vehicle>()), std::invalid_argument);
  VehicleConfig bad = cfgOf("b", VehicleType::Uuv);
  bad.uuv.max_speed_mps = -2;
  EXPECT_THROW(w.add(bad), std::invalid_argument);
}

TEST(World, SameSeedSameResult) {
  auto run = [](std::uint64_t seed) {
    World w;
    VehicleConfig c = cfgOf("uuv1", VehicleType::Uuv);
    c.seed = seed;
    w.add(c).setWaypoints({Waypoint{300, 300, -10, 2, 0, 0, false}, Waypoint{0, 300, -10, 2, 0, 1, false}});
    w.run(600, 0.1);
    return w.vehicle("uuv1").estimatedPose();
  };
  const Pose a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_NE(a.x, c.x);
}

// The survey mission engine end to end in the lockstep harness (vehicle_sims models,
// simulated camera, OpenCV footprint, CNA), plus its state machine and bad input.
#include <gtest/gtest.h>

#include <map>

#include "mrobot/survey_batch.h"
#include "mrobot/survey_config.h"

using namespace mrobot;

namespace {
BatchConfig barge() { return loadBatchConfig(MROBOT_CONFIG_DIR, "barge"); }

void expectInOrder(const BatchResult& r, const SurveyMission* = nullptr) {
  std::map<std::string, int> next;  // (vehicle/phase) -> next expected index
  for (const auto& e : r.acquired) {
    const std::string key = e.vehicle + "/" + e.phase;
    EXPECT_EQ(static_cast<int>(e.index), next[key]) << key;
    next[key] = static_cast<int>(e.index) + 1;
  }
}
}  // namespace

TEST(SurveyBatch, BargeMissionCompletes) {
  const BatchConfig cfg = barge();
  const BatchResult r = runSurveyBatch(cfg);
  ASSERT_TRUE(r.complete) << r.final_state << ": " << r.message;
  expectInOrder(r);
  int initial = 0, uav = 0, uuv = 0, rv_usv = 0, rv_uav = 0, rv_uuv = 0;
  for (const auto& e : r.acquired) {
    initial += e.phase == "initial";
    uav += e.vehicle == "uav" && e.phase == "survey";
    uuv += e.vehicle == "uuv" && e.phase == "survey";
    rv_usv += e.vehicle == "usv" && e.phase == "rendezvous";
    rv_uav += e.vehicle == "uav" && e.phase == "rendezvous";
    rv_uuv += e.vehicle == "uuv" && e.phase == "rendezvous";
  }
  EXPECT_EQ(initial, 1);
  EXPECT_EQ(uav, 24);  // 3 layers x 8
  EXPECT_EQ(uuv, 6);   // 3 lanes x 2 ends
  EXPECT_GE(rv_usv, 1);
  EXPECT_EQ(rv_uav, 1);
  EXPECT_EQ(rv_uuv, 2);
  EXPECT_LT(r.footprint_error_m, 0.05);
  EXPECT_GE(r.usv_min_standoff_m, cfg.mission.cna.min_standoff_m);
  EXPECT_LE(r.usv_max_ship_m, cfg.mission.cna.comms_range_m);
  EXPECT_GT(r.range_fixes, 0);
}

TEST(SurveyBatch, SameSeedSameResult) {
  BatchConfig cfg = barge();
  cfg.max_time_s = 120.0;  // a prefix is enough
  const BatchResult a = runSurveyBatch(cfg), b = runSurveyBatch(cfg);
  ASSERT_EQ(a.usv_track.size(), b.usv_track.size());
  for (std::size_t i = 0; i < a.usv_track.size(); ++i) EXPECT_EQ(a.usv_track[i], b.usv_track[i]);
  EXPECT_EQ(a.uuv_err_rms_m, b.uuv_err_rms_m);
}

class MissionFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = barge().mission;
    obs_.uav.valid = obs_.usv.valid = obs_.uuv.valid = true;
    obs_.uav.pose.position = Vec3(-4, 2.5, 0.3);
    obs_.usv.pose.position = Vec3(-4.5, -2.5, 0);
    obs_.uuv.pose.position = Vec3(-3.5, 3.5, -0.5);
  }
  /** Drive the mission to the footprint state by teleporting the UAV onto its waypoint. */
  void toFootprint(SurveyMission& m) {
    MissionCommands c = m.step(0.0, obs_);
    ASSERT_EQ(m.state(), SurveyState::kUavInitialSurvey);
    ASSERT_EQ(c.waypoints.size(), 1u);
    EXPECT_EQ(c.waypoints[0].vehicle, "uav");
    EXPECT_TRUE(c.waypoints[0].photo);
    obs_.uav.pose.position = c.waypoints[0].position;
    c = m.step(0.1, obs_);
    ASSERT_EQ(m.state(), SurveyState::kFootprint);
    EXPECT_TRUE(c.footprint_needed);
    EXPECT_EQ(c.photos.size(), 1u);
  }
  SurveyMissionConfig cfg_;
  TeamObs obs_;
};

TEST_F(MissionFixture, WaitsForTheWholeTeam) {
  SurveyMission m(cfg_);
  TeamObs o = obs_;
  o.uuv.valid = false;
  EXPECT_TRUE(m.step(0.0, o).waypoints.empty());
  EXPECT_EQ(m.state(), SurveyState::kWaitForTeam);
}

TEST_F(MissionFixture, DispatchesOneWaypointAtATimeAndResends) {
  SurveyMission m(cfg_);
  toFootprint(m);
  std::string err;
  ASSERT_TRUE(m.submitFootprint(Footprint::fromPose(Vec2(0.6, 0.4), 0.35, 2.4, 1.4), &err)) << err;
  MissionCommands c = m.step(0.2, obs_);
  ASSERT_EQ(m.state(), SurveyState::kSurvey);
  std::map<std::string, int> n;
  for (const auto& w : c.waypoints) ++n[w.vehicle];
  EXPECT_EQ(n["uav"], 1);
  EXPECT_EQ(n["uuv"], 1);
  // Not acquired yet: nothing new until the resend period (simulator restarts).
  c = m.step(0.3, obs_);
  EXPECT_TRUE(
      std::none_of(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uuv"; }));
  m.requestResend("uuv");
  c = m.step(0.4, obs_);
  ASSERT_EQ(std::count_if(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uuv"; }),
            1);
  const Waypoint uuv0 =
      *std::find_if(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uuv"; });
  EXPECT_EQ(uuv0.index, 0u);
  c = m.step(0.4 + cfg_.resend_period_s, obs_);
  EXPECT_TRUE(
      std::any_of(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uav"; }));
  // Acquire UUV waypoint 0 (within the acceptance diameter): waypoint 1 is sent.
  obs_.uuv.pose.position = uuv0.position + Vec3(0.1, 0.0, 0.0);
  c = m.step(6.0, obs_);
  const auto it =
      std::find_if(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uuv"; });
  ASSERT_NE(it, c.waypoints.end());
  EXPECT_EQ(it->index, 1u);
  // The simulator's waypoint_reached echo also acquires.
  m.notifyWaypointReached("uuv", 1);
  c = m.step(6.1, obs_);
  EXPECT_EQ(m.currentWaypoint("uuv")->index, 2u);
}

TEST_F(MissionFixture, BadFootprintsRejectedAndMissionStaysSafe) {
  SurveyMission m(cfg_);
  toFootprint(m);
  std::string err;
  // Degenerate (collinear corners) cannot even be built.
  EXPECT_THROW(Footprint::fromCorners(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)), std::invalid_argument);
  // Larger than the tank.
  EXPECT_FALSE(m.submitFootprint(Footprint::fromPose(Vec2(0.3, 0.2), 0.0, 14.0, 3.0), &err));
  EXPECT_NE(err.find("larger than"), std::string::npos) << err;
  // Far from the report (another object).
  EXPECT_FALSE(m.submitFootprint(Footprint::fromPose(Vec2(4.0, 0.0), 0.0, 2.4, 1.4), &err));
  EXPECT_NE(err.find("reported position"), std::string::npos) << err;
  EXPECT_EQ(m.state(), SurveyState::kFootprint);
  EXPECT_EQ(m.footprintRejections(), 2u);
  const MissionCommands c = m.step(0.5, obs_);
  EXPECT_TRUE(
      std::none_of(c.waypoints.begin(), c.waypoints.end(), [](const Waypoint& w) { return w.vehicle == "uuv"; }));
  EXPECT_TRUE(c.footprint_needed);
  EXPECT_FALSE(m.currentWaypoint("uuv").has_value());
  // A good one still works afterwards.
  EXPECT_TRUE(m.submitFootprint(Footprint::fromPose(Vec2(0.6, 0.4), 0.35, 2.4, 1.4), &err)) << err;
}

TEST_F(MissionFixture, BadConfigRejectedWithNamedParameter) {
  SurveyMissionConfig c = cfg_;
  c.uuv.swath_width_m = -1.0;
  try {
    SurveyMission m(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("swath_width_m"), std::string::npos) << e.what();
  }
  c = cfg_;
  c.reported_length_m = 16.0;  // larger than the 15 m tank
  try {
    SurveyMission m(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
  c = cfg_;
  c.initial_survey_altitude_m = 1.0;
  EXPECT_THROW(SurveyMission{c}, std::invalid_argument);
  ParamSource p;
  p.addString("uuv_boustrophedon: {swath_width_m: fast}");
  EXPECT_THROW(loadSurveyMissionConfig(p), std::invalid_argument);
  EXPECT_THROW(loadBatchConfig(MROBOT_CONFIG_DIR, "iceberg"), std::invalid_argument);
  // the world's datum (origin of ENU map, WGS 84): shipped, and range-checked
  const BatchConfig tank = loadBatchConfig(MROBOT_CONFIG_DIR, "barge");
  EXPECT_NEAR(tank.mission.environment.datum_latitude_deg, 44.64, 0.01);
  EXPECT_NEAR(tank.mission.environment.datum_longitude_deg, -63.59, 0.01);
  ParamSource bad;
  bad.addString("environment: {datum: {latitude_deg: 123.0}}");
  try {
    SurveyMission m(loadSurveyMissionConfig(bad));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("datum.latitude_deg"), std::string::npos) << e.what();
  }
}

TEST(SurveyConfigs, AllShippedTargetsLoadAndPlan) {
  for (const char* t : {"barge", "usv", "planing_craft"}) {
    const BatchConfig b = loadBatchConfig(MROBOT_CONFIG_DIR, t);
    SurveyMission m(b.mission);
    TeamObs o;
    o.uav.valid = o.usv.valid = o.uuv.valid = true;
    o.uav.pose.position = b.uav.start;
    o.usv.pose.position = b.usv.start;
    o.uuv.pose.position = b.uuv.start;
    MissionCommands c = m.step(0.0, o);
    ASSERT_EQ(c.waypoints.size(), 1u) << t;
    o.uav.pose.position = c.waypoints[0].position;
    m.step(0.1, o);
    std::string err;
    EXPECT_TRUE(m.submitFootprint(b.target.footprint(), &err)) << t << ": " << err;
  }
}

TEST_F(MissionFixture, RendezvousRouteKeepsTheStandoff) {
  SurveyMission m(cfg_);
  toFootprint(m);
  std::string err;
  const Footprint fp = Footprint::fromPose(Vec2(0.6, 0.4), 0.35, 2.4, 1.4);
  ASSERT_TRUE(m.submitFootprint(fp, &err)) << err;
  // The USV waits east of the target (heading north, as the CNA leaves it); the rendezvous is
  // to the west, straight through the target.
  obs_.usv.pose.position = Vec3(3.6, 0.9, 0.0);
  obs_.usv.pose.yaw_rad = kPi / 2;
  double t = 1.0;
  MissionCommands c;
  for (int k = 0; k < 200 && m.state() == SurveyState::kSurvey; ++k) {
    if (auto w = m.currentWaypoint("uav")) obs_.uav.pose.position = w->position;
    if (auto w = m.currentWaypoint("uuv")) obs_.uuv.pose.position = w->position;
    c = m.step(t += 0.5, obs_);
  }
  ASSERT_EQ(m.state(), SurveyState::kRendezvous);
  // Mini simulation of the USV: unicycle at the CNA speed and turn rate obeying the heading
  // commands, then straight to its waypoint once handed over.
  const double v = cfg_.cna.speed_mps, w = cfg_.cna.vehicle_turn_rate_rad_s, dt = 0.1;
  double heading = obs_.usv.pose.yaw_rad;
  bool waypoint_mode = false;
  Vec3 target_wp = Vec3::Zero();
  double closest = 1e18;
  for (int k = 0; k < 3000 && m.state() == SurveyState::kRendezvous; ++k) {
    for (const auto& wp : c.waypoints) {
      if (wp.vehicle == "usv") {
        waypoint_mode = true;
        target_wp = wp.position;
      }
    }
    if (c.usv_heading_rad) {
      EXPECT_FALSE(waypoint_mode) << "heading command after the waypoint hand-over";
      heading = *c.usv_heading_rad;
    }
    Pose3& u = obs_.usv.pose;
    const Vec2 to = target_wp.head<2>() - u.position.head<2>();
    const double want = waypoint_mode ? std::atan2(to.y(), to.x()) : heading;
    u.yaw_rad = wrapAngle(u.yaw_rad + std::clamp(wrapAngle(want - u.yaw_rad), -w * dt, w * dt));
    const double speed = waypoint_mode ? std::min(v, to.norm() / dt) : v;
    u.position += speed * dt * Vec3(std::cos(u.yaw_rad), std::sin(u.yaw_rad), 0.0);
    closest = std::min(closest, fp.distanceTo(u.position.head<2>()));
    for (const char* name : {"uav", "uuv"})
      if (auto wp = m.currentWaypoint(name))
        (std::string(name) == "uav" ? obs_.uav : obs_.uuv).pose.position = wp->position;
    c = m.step(t += dt, obs_);
  }
  EXPECT_EQ(m.state(), SurveyState::kComplete);
  EXPECT_TRUE(waypoint_mode);
  EXPECT_GE(closest, cfg_.cna.min_standoff_m);
  EXPECT_EQ(m.acquiredCount(), m.totalCount());
  EXPECT_DOUBLE_EQ(m.progress(), 1.0);
}

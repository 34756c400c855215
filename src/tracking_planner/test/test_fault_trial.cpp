// Fault trial ("beyond the thesis"): one UUV lost mid-mission, the team goes on with two.
// TrackingMissionConfig::lost_sensor / lost_at_s, trials 38 (loss) and 39 (same trial, no loss) of
// config/tracking/trials.yaml.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <fstream>
#include <memory>
#include <string>

#include "tracking_planner/planners.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"
#include "trial_fixture.h"

#include <yaml-cpp/yaml.h>

using namespace tracking_planner;
using Eigen::Vector2d;

namespace {

using FaultTrial = test::TrialFixture;
using test::writeTemp;

void expectThrowMentioning(const std::string& yaml, const std::string& word) {
  const std::string path = writeTemp("tp_fault_bad.yaml", yaml);
  try {
    loadTrials(path);
    ADD_FAILURE() << "no throw for\n" << yaml;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

}  // namespace

TEST_F(FaultTrial, Trials38And39AreTrial1InRangesModeWithAndWithoutTheLoss) {
  const TrialSpec& t1 = set_->byId(1);
  const TrialSpec& f = set_->byId(38);
  const TrialSpec& ref = set_->byId(39);
  for (const TrialSpec* t : {&f, &ref}) {
    EXPECT_EQ(t->base.tracker.mode, MeasurementMode::kRangeLikelihood);
    EXPECT_EQ(t->trajectory_name, t1.trajectory_name);
    EXPECT_EQ(t->environment_name, t1.environment_name);
    EXPECT_EQ(t->base.sensor_positions, t1.base.sensor_positions);
    EXPECT_DOUBLE_EQ(t->base.target_speed_mps, t1.base.target_speed_mps);
    EXPECT_DOUBLE_EQ(t->base.uuv_speed_mps, t1.base.uuv_speed_mps);
    EXPECT_EQ(t->forSolution(Solution::kUuv).planner, "qlearning");
  }
  EXPECT_EQ(f.base.lost_sensor, 2);  // UUV 3
  EXPECT_DOUBLE_EQ(f.base.lost_at_s, 2000.0);
  EXPECT_EQ(ref.base.lost_sensor, -1);
  EXPECT_EQ(t1.base.lost_sensor, -1);
}

TEST_F(FaultTrial, BadLossSettingsThrowNamingTheField) {
  const std::string head =
      "world: " + defaultConfigDir() +
      "/bedford_basin.yaml\ntrials:\n"
      "  - {id: 1, configuration: \"1\", trajectory: T1, environment: spherical_55, target_speed_kn: 2,"
      " uuv_speed_kn: 2, overrides: {";
  expectThrowMentioning(head + "tracker: {mode: ranges}, mission: {lost_sensor: 0, lost_at_s: 10}}}\n", "lead");
  expectThrowMentioning(head + "tracker: {mode: ranges}, mission: {lost_sensor: 3, lost_at_s: 10}}}\n", "lost_sensor");
  expectThrowMentioning(head + "tracker: {mode: ranges}, mission: {lost_sensor: -2, lost_at_s: 10}}}\n", "lost_sensor");
  expectThrowMentioning(head + "tracker: {mode: ranges}, mission: {lost_sensor: 1, lost_at_s: -5}}}\n", "lost_at_s");
  // Trilateration needs 3 ranges per cycle: a 3-UUV team that loses one can never fix.
  expectThrowMentioning(head + "mission: {lost_sensor: 1, lost_at_s: 10}}}\n", "mode");
  TrackingMissionConfig c = set_->byId(38).forSolution(Solution::kUuv);
  c.lost_sensor = 7;
  EXPECT_THROW(TrackingMission(c, 1, nullptr, det_), std::invalid_argument);
}

TEST_F(FaultTrial, LostUuvStopsMovingAndReportingTheOthersGoOnAndTheMissionCompletes) {
  const TrackingMissionConfig cfg = set_->byId(38).forSolution(Solution::kUuv);
  const double t_loss = cfg.lost_at_s;
  TrackingMission m(cfg, 1, makePlanner(cfg.planner, cfg), det_);
  m.step(t_loss - 1.0);
  EXPECT_TRUE(m.sensorActive(2));
  EXPECT_EQ(m.activeSensors().size(), 3u);
  EXPECT_EQ(m.tracker().config().expected_reports, 3);
  m.step(1.0);  // t = lost_at_s
  EXPECT_FALSE(m.sensorActive(2));
  EXPECT_EQ(m.activeSensors(), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(m.tracker().config().expected_reports, 2);
  const Vector2d frozen = m.sensorPositions()[2];
  EXPECT_GT((frozen - cfg.sensor_positions[2]).norm(), 100.0) << "UUV 3 moved before its loss";
  m.run();
  ASSERT_TRUE(m.done());
  EXPECT_NEAR(m.time(), m.duration(), 1e-6);
  EXPECT_NEAR(m.samples().back().t_s, m.duration(), 1.0 + 1e-9);

  // Position of the lost UUV is constant from lost_at_s on; the two others keep moving.
  double moved0 = 0.0, moved1 = 0.0;
  Vector2d at_loss0(0, 0), at_loss1(0, 0);
  bool seen = false;
  for (const auto& s : m.samples()) {
    if (s.t_s < t_loss - 1e-9) continue;
    ASSERT_EQ(s.sensors.size(), 3u);
    EXPECT_EQ(s.sensors[2], frozen) << "t " << s.t_s;
    if (!seen) {
      at_loss0 = s.sensors[0];
      at_loss1 = s.sensors[1];
      seen = true;
    }
    moved0 = std::max(moved0, (s.sensors[0] - at_loss0).norm());
    moved1 = std::max(moved1, (s.sensors[1] - at_loss1).norm());
  }
  ASSERT_TRUE(seen);
  EXPECT_GT(moved0, 500.0);
  EXPECT_GT(moved1, 500.0);

  // No ping from UUV 3 at or after the loss, and none of its reports reaches the lead after it.
  int before = 0, delivered_total = 0;
  for (const auto& p : m.pings()) {
    if (p.source == 2) {
      EXPECT_LT(p.ping_time_s, t_loss) << "ping from the lost UUV";
      if (p.delivered) {
        EXPECT_LE(p.delivered_time_s, t_loss + 1e-9);
      }
      ++before;
    }
    if (p.delivered && p.delivered_time_s <= m.time() + 1e-9) ++delivered_total;
  }
  EXPECT_GT(before, 100);
  // Every report the tracker received is a delivered ping: the dropped in-flight reports of the
  // lost UUV did not reach it.
  EXPECT_EQ(m.tracker().stats().reports, delivered_total);
  // Tracking goes on with two UUVs (range updates after the loss).
  EXPECT_GT(m.samples().back().fixes, m.samples()[static_cast<std::size_t>(t_loss)].fixes);
}

TEST_F(FaultTrial, SameSeedSameResult) {
  TrackingMissionConfig cfg = set_->byId(38).forSolution(Solution::kUuv);
  cfg.max_duration_s = 3000.0;  // 1000 s past the loss is enough to compare
  TrackingMission a(cfg, 7, makePlanner(cfg.planner, cfg), det_);
  TrackingMission b(cfg, 7, makePlanner(cfg.planner, cfg), det_);
  a.run();
  // b with another step size: the event-driven engine gives the same run.
  while (!b.done()) b.step(7.0);
  ASSERT_EQ(a.samples().size(), b.samples().size());
  for (std::size_t k = 0; k < a.samples().size(); ++k) {
    EXPECT_EQ(a.samples()[k].estimate, b.samples()[k].estimate) << k;
    EXPECT_EQ(a.samples()[k].sensors, b.samples()[k].sensors) << k;
  }
  EXPECT_EQ(a.summary().rmse_m, b.summary().rmse_m);
  EXPECT_EQ(a.pings().size(), b.pings().size());
}

// The effective configuration a node puts on the parameter server: its sections, given back
// to the loader as a trials file's `overrides`, reproduce the trial (fault trial 38 sets the
// most fields: a lost sensor and its time).
TEST_F(FaultTrial, DumpedSectionsReadBackAsOverrides) {
  for (const int id : {1, 38}) {
    const TrackingMissionConfig c = set_->byId(id).forSolution(Solution::kUuv);
    const std::string dump = dumpMissionConfig(c);
    YAML::Node sections = YAML::Load(dump);
    ASSERT_TRUE(sections["trial"]) << dump;
    EXPECT_EQ(sections["trial"]["id"].as<int>(), id);
    sections.remove("trial");  // decided by the table row, not an override
    YAML::Emitter em;
    em << YAML::BeginMap << YAML::Key << "base" << YAML::Value << (defaultConfigDir() + "/trials.yaml") << YAML::Key
       << "overrides" << YAML::Value << sections << YAML::EndMap;
    const std::string path = writeTemp("tp_dump_overrides.yaml", em.c_str());
    const TrackingMissionConfig r = loadTrials(path).byId(id).forSolution(Solution::kUuv);
    EXPECT_EQ(dumpMissionConfig(r), dump) << "trial " << id;
  }
  TrackingMissionConfig c = set_->byId(1).forSolution(Solution::kUuv);
  c.tracker.filter.num_particles += 1;  // the dump follows the values
  EXPECT_NE(dumpMissionConfig(c), dumpMissionConfig(set_->byId(1).forSolution(Solution::kUuv)));
  EXPECT_NE(dumpMissionConfig(c).find("ping_period_s: 10.0"), std::string::npos) << dumpMissionConfig(c);
}

// Channel, PCRLB, world, trial config and the TrackingMission engine.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Dense>
#include <fstream>
#include <memory>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/pcrlb.h"
#include "tracking_planner/planners.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"
#include "trial_fixture.h"
#include "tracking_planner/trial_world.h"
#include "vehicle_sims/angles.h"

using namespace tracking_planner;
using Eigen::Vector2d;

namespace {

using Fixture = test::TrialFixture;
using test::writeTemp;

}  // namespace

TEST(World, ScriptedTargetHeadingChangeAtX4000) {
  TrajectorySpec t;
  t.start = Vector2d(0, 1000);
  t.initial_heading_deg = 32.0;
  t.heading_change_deg = -34.0;  // starboard 34
  ScriptedTarget tgt(t, 2.0);
  const double tc = tgt.changeTime();
  EXPECT_NEAR(tgt.positionAt(tc).x(), 4000.0, 1e-6);
  EXPECT_NEAR(tgt.headingAt(tc + 1), -2.0 * vehicle_sims::kPi / 180.0, 1e-12);
  EXPECT_NEAR(tgt.positionAt(tgt.endTime()).x(), 7000.0, 1e-6);
  EXPECT_NEAR((tgt.positionAt(10) - tgt.positionAt(0)).norm(), 20.0, 1e-9);
  EXPECT_THROW(ScriptedTarget(t, 0.0), std::invalid_argument);
}

TEST(World, PolygonContains) {
  Polygon p;
  p.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_TRUE(p.contains({5, 5}));
  EXPECT_FALSE(p.contains({15, 5}));
}

TEST_F(Fixture, TrialsFileDefinesTables54And55) {
  ASSERT_EQ(set_->trials.size(), 40u);  // Tables 5.4/5.5 (0-37) + fault trials 38, 39
  const TrialSpec& t0 = set_->byId(0);
  EXPECT_EQ(t0.base.sensor_positions.size(), 3u);
  EXPECT_EQ(t0.base.sensor_positions[2], Vector2d(2000, 2000));
  EXPECT_EQ(t0.base.acoustics.spreading, Spreading::kSpherical);
  EXPECT_DOUBLE_EQ(t0.base.acoustics.noise_level_db, 55.0);
  EXPECT_DOUBLE_EQ(t0.uuv_speed_kn, 0.0);
  EXPECT_NEAR(t0.thesis.lbl_rmse_m, 58.2, 1e-9);
  const TrialSpec& t36 = set_->byId(36);
  EXPECT_EQ(t36.base.sensor_positions[2], Vector2d(5700, 3000));
  EXPECT_DOUBLE_EQ(t36.base.acoustics.noise_level_db, 110.0);
  EXPECT_NEAR(t36.base.target_speed_mps, 4 * 0.514444, 1e-9);
  EXPECT_EQ(t36.base.trajectory.name, "T2");
  EXPECT_NEAR(t36.base.trajectory.heading_change_deg, 17.0, 1e-12);
  // Every trial's target path stays inside the basin.
  for (const auto& t : set_->trials) {
    ScriptedTarget tgt(t.base.trajectory, t.base.target_speed_mps);
    for (double s = 0; s <= tgt.endTime(); s += 50.0)
      EXPECT_TRUE(t.base.boundary.contains(tgt.positionAt(s))) << "trial " << t.id << " t " << s;
    for (const auto& b : t.base.sensor_positions) EXPECT_TRUE(t.base.boundary.contains(b));
  }
  // Solutions: LBL and the stationary-UUV reference trials use the stationary planner.
  EXPECT_EQ(t0.forSolution(Solution::kUuv).planner, "stationary");
  EXPECT_EQ(set_->byId(1).forSolution(Solution::kUuv).planner, "qlearning");
  EXPECT_EQ(set_->byId(1).forSolution(Solution::kLbl).planner, "stationary");
  EXPECT_THROW(set_->byId(99), std::out_of_range);
}

TEST_F(Fixture, UserTrialsFileWithOverridesAndBadInput) {
  const std::string world = defaultConfigDir() + "/bedford_basin.yaml";
  const std::string good = writeTemp(
      "tp_user_trials.yaml",
      "world: " + world +
          "\n"
          "trials:\n"
          "  - {id: 100, configuration: \"1\", trajectory: T3, environment: spherical_80,\n"
          "     target_speed_kn: 3, uuv_speed_kn: 0,\n"
          "     overrides: {tracker: {mode: ranges, filter: {num_particles: 200}}, mission: {ping_period_s: 5}}}\n");
  const TrialSet s = loadTrials(good);
  ASSERT_EQ(s.trials.size(), 1u);
  EXPECT_EQ(s.trials[0].base.tracker.mode, MeasurementMode::kRangeLikelihood);
  EXPECT_EQ(s.trials[0].base.tracker.filter.num_particles, 200);
  EXPECT_DOUBLE_EQ(s.trials[0].base.ping_period_s, 5.0);
  auto expectThrowMentioning = [](const std::string& path, const std::string& word) {
    try {
      loadTrials(path);
      ADD_FAILURE() << "no throw for " << path;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expectThrowMentioning(
      writeTemp("tp_bad1.yaml", "world: " + world +
                                    "\ntrials:\n  - {id: 1, configuration: \"7\", trajectory: T1, environment: "
                                    "spherical_55, target_speed_kn: 2, uuv_speed_kn: 2}\n"),
      "configuration");
  expectThrowMentioning(
      writeTemp("tp_bad2.yaml",
                "world: " + world +
                    "\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: spherical_55, "
                    "target_speed_kn: 2, uuv_speed_kn: 2, overrides: {tracker: {bogus: 1}}}\n"),
      "bogus");
  expectThrowMentioning(
      writeTemp("tp_bad3.yaml", "world: " + world +
                                    "\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: "
                                    "spherical_55, target_speed_kn: -2, uuv_speed_kn: 2}\n"),
      "target_speed_kn");
  expectThrowMentioning(writeTemp("tp_bad4.yaml", "world: [unclosed\n"), "malformed");
  expectThrowMentioning(
      writeTemp("tp_bad5.yaml",
                "world: " + world +
                    "\ntrials:\n  - {id: 1, configuration: \"1\", trajectory: T1, environment: spherical_55, "
                    "target_speed_kn: 2, uuv_speed_kn: 2, overrides: {tracker: {filter: {num_particles: 0}}}}\n"),
      "num_particles");
}

TEST_F(Fixture, ChannelDelaysAndCommThreshold) {
  AcousticConfig a;
  a.noise_level_db = 110.0;
  a.spreading = Spreading::kMixed;
  AcousticChannel ch(a, ChannelConfig(), det_);
  // One-way SNR at 6 km is -1.3 dB < 0 dB: link down; at 5 km it is up.
  EXPECT_FALSE(ch.commLinkUp(6000.0));
  EXPECT_TRUE(ch.commLinkUp(5000.0));
  TargetTruth truth;
  truth.position_at = [](double t) { return Vector2d(300.0 + 2.0 * t, 400.0); };
  truth.heading_at = [](double) { return 0.0; };
  std::mt19937_64 rng(1);
  int echoes = 0, n = 400;
  for (int k = 0; k < n; ++k) {
    const PingOutcome o = ch.ping(1, Vector2d(0, 0), 10.0, truth, Vector2d(3000, 0), false, rng);
    // TWTT geometry: reflection when |p(t) - s| = c (t - t_ping).
    EXPECT_NEAR((truth.position_at(o.reflection_time_s)).norm(), 1500.0 * (o.reflection_time_s - 10.0), 1e-6);
    EXPECT_NEAR(o.reply_time_s - 10.0, 2.0 * (o.reflection_time_s - 10.0), 1e-12);
    EXPECT_NEAR(o.delivered_time_s, o.reply_time_s + 3000.0 / 1500.0, 1e-12);
    EXPECT_TRUE(o.delivered);
    if (o.detected && !o.false_alarm) {
      ++echoes;
      EXPECT_NEAR(o.range_m, o.true_range_m, 6.0);
    }
  }
  // ~ (P_D - P_F) of the echoes at this SNR (binomial 5 sigma).
  const double p =
      ch.targetDetectionProbability((truth.position_at(10.2)).norm(), vehicle_sims::kPi - std::atan2(400.0, 320.0));
  EXPECT_NEAR(static_cast<double>(echoes) / n, p, 5.0 * std::sqrt(p * (1 - p) / n) + 0.02);
  const PingOutcome far = ch.ping(1, Vector2d(0, 0), 0.0, truth, Vector2d(7000, 0), false, rng);
  EXPECT_FALSE(far.delivered);
}

TEST(Pcrlb, ThreeRangesBoundMatchesTrilaterationCovariance) {
  // With a huge prior and one cycle of three sure ranges, the bound is the LS covariance.
  PcrlbConfig c;
  c.prior_position_sigma_m = 1e5;
  c.prior_velocity_sigma_mps = 1e3;
  Pcrlb b(c);
  const std::vector<Vector2d> s{{0, 0}, {2000, 0}, {1000, 1800}};
  const Vector2d t(900, 700);
  std::vector<PcrlbRange> r;
  Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
  for (const auto& a : s) {
    r.push_back({a, 1.0, 1.0});
    const Vector2d u = (t - a).normalized();
    jtj += u * u.transpose();
  }
  b.update(t, r);
  EXPECT_NEAR(b.positionBoundM(), std::sqrt(jtj.inverse().trace()), 1e-3);
  // Information never hurts; prediction never helps.
  const double before = b.positionBoundM();
  b.predict(10.0);
  EXPECT_GE(b.positionBoundM(), before);
  const double mid = b.positionBoundM();
  b.update(t, r);
  EXPECT_LE(b.positionBoundM(), mid);
}

TEST_F(Fixture, LblTrialSameSeedIdenticalRun) {
  TrackingMissionConfig cfg = set_->byId(4).forSolution(Solution::kLbl);
  cfg.max_duration_s = 1500.0;
  auto runOnce = [&](std::uint64_t seed) {
    auto m = std::make_unique<TrackingMission>(cfg, seed, nullptr, det_);
    m->run();
    return m;
  };
  const auto a = runOnce(3), b = runOnce(3), c = runOnce(4);
  ASSERT_EQ(a->samples().size(), b->samples().size());
  for (std::size_t i = 0; i < a->samples().size(); ++i) {
    EXPECT_EQ(a->samples()[i].estimate, b->samples()[i].estimate) << i;
  }
  EXPECT_EQ(a->summary().rmse_m, b->summary().rmse_m);
  EXPECT_NE(a->summary().rmse_m, c->summary().rmse_m);
  // Sampled each second over the whole mission.
  EXPECT_EQ(a->samples().size(), 1501u);
  EXPECT_NEAR(a->samples()[1].t_s - a->samples()[0].t_s, 1.0, 1e-9);
}

TEST_F(Fixture, LblTracksWhileInRangeAndStepSizeDoesNotMatter) {
  // Trial 4 (3 kn, T1, configuration 1, NL 55): once the target is inside the beacon triangle
  // (x > 1000 m from t = 700 s; the first fixes at the edge of coverage are sparse) the
  // estimate is good.
  TrackingMissionConfig cfg = set_->byId(4).forSolution(Solution::kLbl);
  cfg.max_duration_s = 1000.0;
  TrackingMission m(cfg, 1, nullptr, det_);
  m.run();
  const auto& s = m.samples();
  double e2 = 0.0;
  int n = 0;
  for (const auto& x : s) {
    if (x.t_s >= 700.0) {
      e2 += x.error_m * x.error_m;
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(e2 / n), 15.0);
  EXPECT_GT(m.summary().tracker.fixes, 20);
  for (const auto& x : s) EXPECT_NEAR(x.error_m, (x.estimate - x.truth).norm(), 1e-9) << "at t = " << x.t_s << " s";
  // The PCRLB is a lower bound in the tracked phase (with margin for the motion model).
  EXPECT_LT(s.back().pcrlb_m, s.back().error_m + 5.0);
  // Identical results whether the engine is stepped by 1 s or 0.25 s (events are exact).
  TrackingMission q(cfg, 1, nullptr, det_);
  while (!q.done()) q.step(0.25);
  EXPECT_NEAR(q.summary().rmse_m, m.summary().rmse_m, 1e-9);
}

namespace {
/** Test planner: every UUV drives to a fixed point once. */
class GoToPlanner : public TrackingPlanner {
 public:
  std::string name() const override { return "goto"; }
  std::optional<TeamPlan> plan(const TeamPlanRequest& request) override {
    EXPECT_NE(request.filter, nullptr);
    EXPECT_NE(request.channel, nullptr);
    if (sent_) return std::nullopt;
    sent_ = true;
    TeamPlan p;
    for (std::size_t i = 0; i < request.uuv_positions.size(); ++i)
      p.waypoints.push_back({request.uuv_positions[i] + Vector2d(100, 0)});
    return p;
  }
  bool sent_ = false;
};
}  // namespace

TEST_F(Fixture, PlannerMovesUuvsAtConfiguredSpeed) {
  TrackingMissionConfig cfg = set_->byId(1).forSolution(Solution::kUuv);
  cfg.max_duration_s = 200.0;
  auto pol = std::make_shared<GoToPlanner>();
  TrackingMission m(cfg, 1, pol, det_);
  m.step(50.0);
  // vehicle_sims' UUV model: heading east already, it accelerates at 0.2 m/s^2 to the trial's
  // speed, then cruises (50 s: v t - v^2 / 2a; one 0.2 s model step of slack).
  const double v = cfg.uuv_speed_mps;
  EXPECT_NEAR((m.sensorPositions()[0] - cfg.sensor_positions[0]).norm(), 50.0 * v - v * v / 0.4, 0.2 * v);
  m.run();
  // It stops once the goal is inside its acceptance radius.
  EXPECT_LT((m.sensorPositions()[2] - cfg.sensor_positions[2] - Vector2d(100, 0)).norm(), cfg.waypoint_acceptance_m);
  EXPECT_GT((m.sensorPositions()[2] - cfg.sensor_positions[2]).norm(), 90.0);
  EXPECT_THROW(makePlanner("nonsense", cfg), std::invalid_argument);
  EXPECT_EQ(makePlanner("stationary", cfg)->name(), "stationary");
}

TEST_F(Fixture, RangesModeWithSensorModelTracksAndStaysBounded) {
  // Range-likelihood option with the detection model: tracks inside the triangle like the
  // trilateration, and without any detections (NL 80, trial 10) the estimate does not run away.
  TrackingMissionConfig cfg = set_->byId(4).forSolution(Solution::kLbl);
  cfg.tracker.mode = MeasurementMode::kRangeLikelihood;
  cfg.max_duration_s = 1000.0;
  TrackingMission m(cfg, 1, nullptr, det_);
  m.run();
  double e2 = 0.0;
  int n = 0;
  for (const auto& x : m.samples()) {
    if (x.t_s >= 700.0) {
      e2 += x.error_m * x.error_m;
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(e2 / n), 15.0);
  TrackingMissionConfig quiet = set_->byId(10).forSolution(Solution::kLbl);
  quiet.tracker.mode = MeasurementMode::kRangeLikelihood;
  quiet.max_duration_s = 1500.0;
  quiet.acoustics.noise_level_db = 140.0;  // no target echo at any range in either acoustic reading
  TrackingMission q(quiet, 1, nullptr, det_);
  q.run();
  for (const auto& x : q.samples()) EXPECT_LT(x.est_speed_mps, 3.0) << x.t_s;
  EXPECT_LT((q.samples().back().estimate - quiet.tracker.prior_position).norm(), 1000.0);
}

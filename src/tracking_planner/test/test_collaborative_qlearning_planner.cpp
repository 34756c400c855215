// The "qlearning" tracking planner (CollaborativeQLearningPlanner) behind the TrackingPlanner
// interface, inside the TrackingMission engine (thesis Sec. 5.1.3, Fig. 5.6, Table 5.1).
#include "tracking_planner/collaborative_qlearning_planner.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/particle_filter.h"
#include "tracking_planner/planners.h"
#include "tracking_planner/tracking_mission.h"
#include "tracking_planner/trial_config.h"
#include "vehicle_sims/angles.h"

namespace tp = tracking_planner;
using Eigen::Vector2d;

namespace {

using vehicle_sims::kPi;
constexpr double kDeg = kPi / 180.0;
constexpr double kSpeed = 2.0 * tp::kKnotMps;  // target and UUVs, 2 kn

/**
 * A filter that has tracked a target moving from (1000, 1500) m at 2 kn, heading 9 deg, for
 * 120 s (a position fix every 10 s), as the engine's tracker would hold it.
 */
class PlannerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    channel_ = new tp::AcousticChannel(tp::AcousticConfig(), tp::ChannelConfig(),
                                       tp::makeInformationOptimalDetectionModel(4, 0.5));
    tp::CollaborativeQLearningConfig cfg;  // Table 5.1 defaults
    cfg.lookahead.uuv_speed_mps = kSpeed;
    planner_a_ = new tp::CollaborativeQLearningPlanner(cfg);
    planner_b_ = new tp::CollaborativeQLearningPlanner(cfg);
  }
  static void TearDownTestSuite() {
    delete channel_;
    delete planner_a_;
    delete planner_b_;
  }

  void SetUp() override {
    filter_ = std::make_unique<tp::ParticleFilter>(tp::ParticleFilterConfig(), 11);
    const Vector2d v = kSpeed * Vector2d(std::cos(9 * kDeg), std::sin(9 * kDeg));
    filter_->initialize(start_, 10.0, 0.0);
    for (double t = 10.0; t <= t0_ + 1e-9; t += 10.0) {
      filter_->predictTo(t);
      filter_->updatePosition(start_ + v * t, Eigen::Matrix2d::Identity() * 4.0);
    }
    filter_->predictTo(t0_);
    request_ = request(t0_);
    planner_a_->reset(5);
    planner_b_->reset(5);
  }

  tp::TeamPlanRequest request(double t) const {
    tp::TeamPlanRequest c;
    c.t_s = t;
    c.target = filter_->state();
    c.filter = filter_.get();
    c.uuv_positions = {{700, 700}, {700, 2700}, {2000, 2000}};  // Table 5.2 configuration 1
    c.uuv_headings_rad = {0.0, 0.0, 0.0};
    c.uuv_speed_mps = kSpeed;
    c.channel = channel_;
    c.boundary = nullptr;
    c.rng = nullptr;  // the planner's own generator (seeded by reset)
    return c;
  }

  /** Every list ends at its goal, the goals lie outside the stand-off of L_N, are spaced. */
  static void expectGoalLists(const tp::TeamPlan& plan, const tp::CollaborativeQLearningPlanner& planner,
                              const std::vector<Vector2d>& uuvs) {
    const tp::TeamPlan* p = planner.lastPlan();
    ASSERT_NE(p, nullptr);
    ASSERT_EQ(plan.waypoints.size(), uuvs.size());
    ASSERT_EQ(p->goals.goals.size(), uuvs.size());
    const auto& final_map = p->payout_maps.back();
    for (std::size_t j = 0; j < uuvs.size(); ++j) {
      const auto& wps = plan.waypoints[j];
      ASSERT_FALSE(wps.empty()) << "UUV " << j;
      const Vector2d goal = p->goals.goals[j].position_m;
      EXPECT_LT((wps.back() - goal).norm(), 1e-9) << "UUV " << j;
      EXPECT_GT((goal - final_map.target_m).norm(), final_map.standoff_radius_m) << "UUV " << j;
      EXPECT_LT((goal - final_map.target_m).norm(), 1000.0) << "UUV " << j;  // a high-payout cell
      // the learnt cell path starts next to the UUV (8-connected from its cell) ...
      const auto& learnt = p->paths[j].waypoints_m;
      ASSERT_FALSE(learnt.empty());
      EXPECT_LT((learnt.front() - uuvs[j]).norm(), 2.0 * 40.0 * std::sqrt(2.0)) << "UUV " << j;
      // ... and the list sent to the UUV is an in-order subsequence of it (shortcut_paths)
      std::size_t k = 0;
      for (const auto& w : wps) {
        while (k < learnt.size() && learnt[k] != w) ++k;
        EXPECT_LT(k, learnt.size()) << "UUV " << j << " waypoint " << w.transpose() << " not on the learnt path";
      }
      EXPECT_LE(wps.size(), learnt.size());
      for (std::size_t k = 0; k < j; ++k)
        EXPECT_GE((goal - p->goals.goals[k].position_m).norm(), 300.0 - 1e-9) << j << " vs " << k;
    }
  }

  static tp::AcousticChannel* channel_;
  static tp::CollaborativeQLearningPlanner* planner_a_;
  static tp::CollaborativeQLearningPlanner* planner_b_;
  const Vector2d start_{1000.0, 1500.0};
  const double t0_ = 120.0;
  std::unique_ptr<tp::ParticleFilter> filter_;
  tp::TeamPlanRequest request_;
};
tp::AcousticChannel* PlannerTest::channel_ = nullptr;
tp::CollaborativeQLearningPlanner* PlannerTest::planner_a_ = nullptr;
tp::CollaborativeQLearningPlanner* PlannerTest::planner_b_ = nullptr;

bool samePlan(const tp::TeamPlan& a, const tp::TeamPlan& b) {
  if (a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t j = 0; j < a.waypoints.size(); ++j) {
    if (a.waypoints[j].size() != b.waypoints[j].size()) return false;
    for (std::size_t k = 0; k < a.waypoints[j].size(); ++k)
      if (a.waypoints[j][k] != b.waypoints[j][k]) return false;
  }
  return true;
}

}  // namespace

TEST_F(PlannerTest, FirstCallPlansThreeListsEndingAtGoalsOutsideStandoff) {
  EXPECT_EQ(planner_a_->name(), "qlearning");
  EXPECT_EQ(planner_a_->lastPlan(), nullptr);
  const auto plan = planner_a_->plan(request_);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "no_plan");
  EXPECT_EQ(planner_a_->planCount(), 1);
  expectGoalLists(*plan, *planner_a_, request_.uuv_positions);
  // The levels come from the filter's prediction: L_N = predictMean(N ts).
  const tp::TeamPlan* p = planner_a_->lastPlan();
  ASSERT_EQ(p->levels.size(), 7u);
  EXPECT_NEAR(p->ts_s, 40.0 / kSpeed, 1e-9);
  EXPECT_LT((p->levels.back().position_m - filter_->predictMean(7.0 * p->ts_s)).norm(), 1e-9);
  // The estimate the filter holds is the tracked 2 kn / 9 deg target.
  EXPECT_NEAR(p->estimate.speed_mps, kSpeed, 0.1);
  EXPECT_NEAR(p->estimate.heading_rad, 9 * kDeg, 5 * kDeg);
}

TEST_F(PlannerTest, SnrOfThePayoutMapsIsTheChannelsSonarEquation) {
  ASSERT_TRUE(planner_a_->plan(request_).has_value());
  const auto& m = planner_a_->lastPlan()->payout_maps.back();
  for (std::size_t i : {0ul, 1000ul, 2837ul, 5624ul}) {
    const Vector2d c = m.grid.cellCenter(m.grid.cell(i));
    const double expect = channel_->acoustics().activeSnrDb(
        (c - m.target_m).norm(),
        tp::aspectAngleRad(m.target_m.x(), m.target_m.y(), m.target_heading_rad, c.x(), c.y()));
    EXPECT_NEAR(m.snr_db[i], expect, 1e-9) << i;
  }
}

TEST_F(PlannerTest, ReturnsNulloptWhenNothingChanged) {
  ASSERT_TRUE(planner_a_->plan(request_).has_value());
  const tp::TeamPlan* first = planner_a_->lastPlan();
  const double t_first = first->time_s;
  auto c = request_;
  c.t_s = t0_ + 1.0;
  EXPECT_FALSE(planner_a_->plan(c).has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "none");
  c.t_s = t0_ + 100.0;  // UUVs have moved along the plan: still no replan
  c.uuv_positions[0] += Vector2d(60.0, 70.0);
  EXPECT_FALSE(planner_a_->plan(c).has_value());
  EXPECT_EQ(planner_a_->planCount(), 1);
  EXPECT_EQ(planner_a_->lastPlan()->time_s, t_first);
}

TEST_F(PlannerTest, ReplansAfterTheTimeLimitAndOnASpeedChange) {
  ASSERT_TRUE(planner_a_->plan(request_).has_value());
  const double limit = planner_a_->replanTimeLimit();
  EXPECT_NEAR(limit, 5.0 * 40.0 / kSpeed, 1e-9);  // L_(N-2) ts, Table 5.1
  auto c = request_;
  c.t_s = t0_ + limit - 1.0;
  EXPECT_FALSE(planner_a_->plan(c).has_value());
  c.t_s = t0_ + limit;
  const auto p = planner_a_->plan(c);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "time");
  EXPECT_EQ(planner_a_->lastPlan()->time_s, t0_ + limit);
  expectGoalLists(*p, *planner_a_, c.uuv_positions);
  // speed estimate +25 % one second later: criterion 1
  c.t_s += 1.0;
  c.target.speed_mps *= 1.25;
  ASSERT_TRUE(planner_a_->plan(c).has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "speed");
  // heading estimate +40 deg (> 20 % of a half turn): criterion 2
  c.t_s += 1.0;
  c.target.heading_rad += 40 * kDeg;
  ASSERT_TRUE(planner_a_->plan(c).has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "heading");
  EXPECT_EQ(planner_a_->planCount(), 4);
}

TEST_F(PlannerTest, SameSeedSamePlan) {
  const auto a = planner_a_->plan(request_);
  const auto b = planner_b_->plan(request_);
  ASSERT_TRUE(a && b);
  EXPECT_TRUE(samePlan(*a, *b));
  // with the engine's generator (request.rng) instead of the planner's own
  planner_a_->reset(1);
  planner_b_->reset(2);
  std::mt19937_64 ra(77), rb(77);
  auto c = request_;
  c.rng = &ra;
  const auto a2 = planner_a_->plan(c);
  c.rng = &rb;
  const auto b2 = planner_b_->plan(c);
  ASSERT_TRUE(a2 && b2);
  EXPECT_TRUE(samePlan(*a2, *b2));
  EXPECT_NE(ra(), std::mt19937_64(77)());  // the planner really drew from request.rng
}

TEST_F(PlannerTest, TwoUuvTeamIsPlannedForTheUuvsPresent) {
  auto c = request_;
  c.uuv_positions = {{700, 700}, {2000, 2000}};  // UUV 2 lost
  c.uuv_headings_rad = {0.0, 0.0};
  const auto p = planner_a_->plan(c);
  ASSERT_TRUE(p.has_value());
  expectGoalLists(*p, *planner_a_, c.uuv_positions);
  // the two goals are spread around the target (bearing constraint, 60 deg)
  const auto& g = planner_a_->lastPlan()->goals;
  EXPECT_EQ(g.relaxation, 0);
  EXPECT_GE(std::abs(std::remainder(g.goals[0].bearing_from_target_rad - g.goals[1].bearing_from_target_rad, 2 * kPi)),
            60 * kDeg - 1e-9);
}

TEST_F(PlannerTest, LosingAUuvMidMissionForcesAReplanForTheRest) {
  ASSERT_TRUE(planner_a_->plan(request_).has_value());
  auto c = request_;
  c.t_s = t0_ + 10.0;
  EXPECT_FALSE(planner_a_->plan(c).has_value());
  c.uuv_positions.pop_back();
  c.uuv_headings_rad.pop_back();
  const auto p = planner_a_->plan(c);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "team_size");
  expectGoalLists(*p, *planner_a_, c.uuv_positions);
  c.t_s += 1.0;
  EXPECT_FALSE(planner_a_->plan(c).has_value());
}

TEST_F(PlannerTest, DoesNotPlanWithoutAnInitialisedTarget) {
  auto c = request_;
  c.target.initialized = false;
  EXPECT_FALSE(planner_a_->plan(c).has_value());
  EXPECT_EQ(planner_a_->lastDecision(), "target_not_initialized");
  EXPECT_EQ(planner_a_->lastPlan(), nullptr);
}

TEST_F(PlannerTest, BadRequestThrowsNamingTheField) {
  auto c = request_;
  c.channel = nullptr;
  try {
    planner_a_->plan(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("request.channel"), std::string::npos) << e.what();
  }
  c = request_;
  c.filter = nullptr;
  EXPECT_THROW(planner_a_->plan(c), std::invalid_argument);
  c = request_;
  c.uuv_positions.clear();
  EXPECT_THROW(planner_a_->plan(c), std::invalid_argument);
  c = request_;
  c.uuv_positions[1].x() = std::nan("");
  try {
    planner_a_->plan(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("request.uuv_positions[1]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(planner_a_->lastPlan(), nullptr);
}

TEST(PlannerConfig, Table51KeysAndProjectKeysAreRead) {
  const auto c = tp::collaborativeQLearningConfigFromYaml(
      "{max_lookahead: 5, payout_map_m: 2000, cell_m: 50, gamma: 0.6, reward_gain: 4, epsilon: 0.3, alpha: 0.2,"
      " velocity_change_pct: 25, heading_change_pct: 10, standoff_m: 250, time_limit_levels: 2,"
      " heading_full_scale_deg: 90, min_bearing_separation_deg: 45, progress_reward_bits: 0}");
  EXPECT_EQ(c.lookahead.num_levels, 5);
  EXPECT_DOUBLE_EQ(c.lookahead.map_size_m, 2000.0);
  EXPECT_DOUBLE_EQ(c.lookahead.cell_size_m, 50.0);
  EXPECT_DOUBLE_EQ(c.qlearning.gamma, 0.6);
  EXPECT_DOUBLE_EQ(c.qlearning.reward_gain, 4.0);
  EXPECT_DOUBLE_EQ(c.qlearning.epsilon, 0.3);
  EXPECT_DOUBLE_EQ(c.qlearning.alpha, 0.2);
  EXPECT_DOUBLE_EQ(c.replan.speed_change_fraction, 0.25);
  EXPECT_DOUBLE_EQ(c.replan.heading_change_fraction, 0.10);
  EXPECT_DOUBLE_EQ(c.lookahead.standoff_radius_m, 250.0);
  EXPECT_EQ(c.replan.time_limit_levels, 2);
  EXPECT_NEAR(c.replan.heading_full_scale_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(c.goals.min_bearing_separation_rad, kPi / 4, 1e-12);
  EXPECT_DOUBLE_EQ(c.qlearning.progress_reward_bits, 0.0);
  // defaults = Table 5.1
  const auto d = tp::collaborativeQLearningConfigFromYaml("");
  EXPECT_EQ(d.lookahead.num_levels, 7);
  EXPECT_DOUBLE_EQ(d.lookahead.map_size_m, 3000.0);
  EXPECT_DOUBLE_EQ(d.lookahead.cell_size_m, 40.0);
  EXPECT_DOUBLE_EQ(d.qlearning.gamma, 0.5);
  EXPECT_DOUBLE_EQ(d.qlearning.reward_gain, 6.0);
  EXPECT_DOUBLE_EQ(d.qlearning.epsilon, 0.4);
  EXPECT_DOUBLE_EQ(d.qlearning.alpha, 0.1);
  EXPECT_DOUBLE_EQ(d.replan.speed_change_fraction, 0.2);
  EXPECT_DOUBLE_EQ(d.replan.heading_change_fraction, 0.2);
}

TEST(PlannerConfig, BadKeysAndValuesThrowNamingTheKey) {
  auto expectThrowNaming = [](const std::string& yaml, const std::string& name) {
    try {
      tp::collaborativeQLearningConfigFromYaml(yaml);
      ADD_FAILURE() << "no throw for " << yaml;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expectThrowNaming("{gama: 0.5}", "planner: unknown key 'gama'");
  expectThrowNaming("{epsilon: lots}", "planner.epsilon");
  expectThrowNaming("{alpha: 1.5}", "alpha");
  expectThrowNaming("{max_lookahead: 0}", "num_levels");
  expectThrowNaming("[1, 2]", "map");
}

TEST(PlannerConfig, MissionTrial1GivesTheQLearningPlannerWithTable51) {
  const tp::TrialSet set = tp::loadTrials(tp::defaultConfigDir() + "/trials.yaml");
  const tp::TrackingMissionConfig m = set.byId(1).forSolution(tp::Solution::kUuv);
  ASSERT_EQ(m.planner, "qlearning");
  const auto c = tp::plannerConfigForMission(m);
  EXPECT_EQ(c.lookahead.num_levels, 7);
  EXPECT_DOUBLE_EQ(c.lookahead.uuv_speed_mps, m.uuv_speed_mps);
  EXPECT_DOUBLE_EQ(c.lookahead.prior, m.detection_prior);
  EXPECT_DOUBLE_EQ(c.detection_dof, m.detection_dof);
  // makePlanner picks this planner up by name
  const auto p = tp::makePlanner("qlearning", m);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->name(), "qlearning");
  EXPECT_NE(dynamic_cast<tp::CollaborativeQLearningPlanner*>(p.get()), nullptr);
}

// The loader parses the `planner:` section once into the mission's struct; the payout prior
// follows the mission's detection prior unless the section set `prior`.
TEST(PlannerConfig, PriorFollowsTheMissionUnlessTheSectionSetsIt) {
  const tp::TrialSet set = tp::loadTrials(tp::defaultConfigDir() + "/trials.yaml");
  tp::TrackingMissionConfig m = set.byId(1).forSolution(tp::Solution::kUuv);
  EXPECT_TRUE(m.planner_config.prior_from_mission);
  EXPECT_DOUBLE_EQ(m.planner_config.replan.heading_full_scale_rad, 57.29578 * kDeg);  // bedford_basin.yaml
  m.detection_prior = 0.3;
  EXPECT_DOUBLE_EQ(tp::plannerConfigForMission(m).lookahead.prior, 0.3);
  tp::applyPlannerSection(YAML::Load("{prior: 0.2}"), m.planner_config, "planner");
  EXPECT_FALSE(m.planner_config.prior_from_mission);
  EXPECT_DOUBLE_EQ(tp::plannerConfigForMission(m).lookahead.prior, 0.2);
  try {
    tp::applyPlannerSection(YAML::Load("{gama: 0.5}"), m.planner_config, "trials.yaml: overrides.planner");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overrides.planner: unknown key 'gama'"), std::string::npos) << e.what();
  }
}

// Inside the engine: the UUVs follow the plans towards the target (trial 1, first 400 s).
TEST(PlannerInMission, UuvsCloseOnTheTargetAndReplan) {
  const tp::TrialSet set = tp::loadTrials(tp::defaultConfigDir() + "/trials.yaml");
  tp::TrackingMissionConfig m = set.byId(1).forSolution(tp::Solution::kUuv);
  auto planner = std::make_shared<tp::CollaborativeQLearningPlanner>(tp::plannerConfigForMission(m));
  tp::TrackingMission mission(m, 3, planner);
  const auto start = mission.sensorPositions();
  const double d0 = (start[2] - mission.targetPosition()).norm();
  while (mission.time() < 400.0) mission.step(1.0);
  ASSERT_NE(planner->lastPlan(), nullptr);
  EXPECT_GE(planner->planCount(), 2);  // the time trigger at least
  const auto& now = mission.sensorPositions();
  for (std::size_t j = 0; j < 3; ++j) EXPECT_GT((now[j] - start[j]).norm(), 100.0) << j;
  // UUV 3 starts 1.4 km from the target: it has closed in
  EXPECT_LT((now[2] - mission.targetPosition()).norm(), d0 - 200.0);
}

namespace {
/** A plan whose levels all hold a target at rest at the origin with a 300 m stand-off. */
tp::TeamPlan restingTargetPlan() {
  tp::TeamPlan p;
  p.time_s = 0.0;
  p.ts_s = 40.0 / kSpeed;
  p.estimate.position = Vector2d::Zero();
  for (int n = 1; n <= 7; ++n) {
    tp::LookaheadLevel l;
    l.time_s = n * p.ts_s;
    p.levels.push_back(l);
  }
  tp::PayoutMap m;
  m.standoff_radius_m = 300.0;
  p.payout_maps.push_back(m);
  return p;
}
double distanceToSegment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + u * ab - p).norm();
}
double pathLength(const Vector2d& start, const std::vector<Vector2d>& w) {
  double s = 0.0;
  Vector2d prev = start;
  for (const auto& x : w) {
    s += (x - prev).norm();
    prev = x;
  }
  return s;
}
}  // namespace

TEST(ShortcutPath, ZigZagWithAClearLineBecomesOneLeg) {
  const auto plan = restingTargetPlan();
  const Vector2d start(-600, -600);
  std::vector<Vector2d> zig;
  for (int k = 1; k <= 30; ++k) zig.emplace_back(-600 + 40.0 * k, k % 2 ? -560.0 : -600.0);
  const auto out = tp::shortcutPath(start, zig, plan, kSpeed);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out.back(), zig.back());
}

TEST(ShortcutPath, KeepsTheDetourAroundTheStandoffAndNeverEntersIt) {
  const auto plan = restingTargetPlan();
  const Vector2d start(-600, 0);
  std::vector<Vector2d> arc;  // around the target at 400 m, 10 deg steps, then to (600, 0)
  for (int d = 170; d >= 10; d -= 10) arc.emplace_back(400 * std::cos(d * kDeg), 400 * std::sin(d * kDeg));
  arc.emplace_back(600, 0);
  const auto out = tp::shortcutPath(start, arc, plan, kSpeed);
  ASSERT_GE(out.size(), 2u);  // the straight line through the target is blocked
  EXPECT_LT(out.size(), arc.size());
  EXPECT_EQ(out.back(), arc.back());
  EXPECT_LE(pathLength(start, out), pathLength(start, arc) + 1e-9);
  Vector2d prev = start;
  for (const auto& w : out) {
    EXPECT_GE(distanceToSegment(Vector2d::Zero(), prev, w), 300.0 - 1e-6) << w.transpose();
    prev = w;
  }
  EXPECT_THROW(tp::shortcutPath(start, arc, plan, 0.0), std::invalid_argument);
}

TEST(ShortcutPath, UsesTheTargetPredictedForTheArrivalTime) {
  // Leg x = -100 from y = -600 to y = 600: a target at rest at the origin blocks it (100 m
  // from the leg); a target leaving the origin along +x at the UUV's speed (at x = s when
  // the UUV has gone s metres, held at L_N = 280 m) stays >= 300 m from every point of the
  // leg at the time the UUV is there, so the leg is clear.
  const Vector2d start(-100, -600);
  const std::vector<Vector2d> around = {{-500, -600}, {-500, 600}, {-100, 600}};
  tp::TeamPlan plan = restingTargetPlan();
  const auto blocked = tp::shortcutPath(start, around, plan, kSpeed);
  EXPECT_GT(blocked.size(), 1u);
  for (int n = 1; n <= 7; ++n) plan.levels[n - 1].position_m = Vector2d(n * 40.0, 0.0);  // 40 m per ts
  const auto clear = tp::shortcutPath(start, around, plan, kSpeed);
  ASSERT_EQ(clear.size(), 1u);
  EXPECT_EQ(clear.back(), around.back());
}

TEST_F(PlannerTest, WithoutShortcutTheListsAreTheLearntCellPaths) {
  tp::CollaborativeQLearningConfig cfg;
  cfg.lookahead.uuv_speed_mps = kSpeed;
  cfg.shortcut_paths = false;
  tp::CollaborativeQLearningPlanner planner(cfg);
  planner.reset(5);
  const auto plan = planner.plan(request_);
  ASSERT_TRUE(plan.has_value());
  for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(plan->waypoints[j], planner.lastPlan()->paths[j].waypoints_m) << j;
  // the shortcut version (same seed, same learnt paths) is never longer
  const auto short_plan = planner_a_->plan(request_);
  ASSERT_TRUE(short_plan.has_value());
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(short_plan->waypoints[j].back(), plan->waypoints[j].back()) << j;
    EXPECT_LE(pathLength(request_.uuv_positions[j], short_plan->waypoints[j]),
              pathLength(request_.uuv_positions[j], plan->waypoints[j]) + 1e-9)
        << j;
  }
}

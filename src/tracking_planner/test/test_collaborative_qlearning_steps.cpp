// The planning step and the replanning criteria of the collaborative Q-learning planner
// (CollaborativeQLearningPlanner::makePlan / needsReplan, evaluateReplan; Sec. 5.1.3, Table 5.1).
#include "tracking_planner/collaborative_qlearning_planner.h"

#include "test_models.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#ifdef TRACKING_PLANNER_TEST_REAL_MODELS
#include "search_planner/payout.h"
#include "tracking_planner/world_acoustics.h"
#include "vehicle_sims/angles.h"
#endif

namespace tp = tracking_planner;

namespace {
using vehicle_sims::kPi;
constexpr double kDeg = kPi / 180.0;

class PlanStepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_.lookahead.standoff_radius_m = 300.0;
    request_.t_s = 1000.0;
    request_.uuv_positions = {{700, 700}, {700, 2700}, {2000, 2000}};
    request_.target.position = Eigen::Vector2d(1500.0, 1500.0);
    request_.target.speed_mps = 1.0;
    request_.target.heading_rad = 10.0 * kDeg;
  }
  tp::CollaborativeQLearningPlanner build() const {
    return tp::CollaborativeQLearningPlanner(cfg_, tp::test::saturatingPayout());
  }
  /** makePlan with the stand-in sonar equation; @p levels empty = constant-velocity levels. */
  static const tp::TeamPlan& plan(tp::CollaborativeQLearningPlanner& planner, const tp::TeamPlanRequest& request,
                                  std::mt19937_64& rng, const std::vector<tp::LookaheadLevel>& levels = {}) {
    return planner.makePlan(request, levels, tp::test::prismSnr(85.0), rng);
  }
  tp::CollaborativeQLearningConfig cfg_;
  tp::TeamPlanRequest request_;
};
}  // namespace

TEST_F(PlanStepTest, PlanProducesMapsGoalsAndWaypointsForThreeUuvs) {
  auto planner = build();
  EXPECT_FALSE(planner.hasPlan());
  EXPECT_TRUE(planner.needsReplan(0.0, request_.target).no_plan);
  std::mt19937_64 rng(42);
  const auto& plan = PlanStepTest::plan(planner, request_, rng);
  EXPECT_TRUE(planner.hasPlan());
  ASSERT_EQ(plan.payout_maps.size(), 7u);
  ASSERT_EQ(plan.levels.size(), 7u);
  EXPECT_NEAR(plan.levels.back().time_s, 1000.0 + 7.0 * plan.ts_s, 1e-9);
  const Eigen::Vector2d expected_n =
      request_.target.position + 7.0 * plan.ts_s * Eigen::Vector2d(std::cos(10 * kDeg), std::sin(10 * kDeg));
  EXPECT_NEAR((plan.payout_maps.back().target_m - expected_n).norm(), 0.0, 1e-9);
  EXPECT_EQ(plan.payout_maps.back().grid.nx, 75);
  ASSERT_EQ(plan.goals.goals.size(), 3u);
  ASSERT_EQ(plan.paths.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_TRUE(plan.paths[j].reached_goal_by_policy) << j;
    ASSERT_FALSE(plan.paths[j].waypoints_m.empty());
    EXPECT_NEAR((plan.paths[j].waypoints_m.back() - plan.goals.goals[j].position_m).norm(), 0.0, 1e-9);
    EXPECT_LT((plan.paths[j].waypoints_m.front() - request_.uuv_positions[j]).norm(), 2.0 * 40.0 * std::sqrt(2.0));
  }
  EXPECT_FALSE(planner.needsReplan(1000.0, request_.target).any());
}

TEST_F(PlanStepTest, SameSeedSameWaypoints) {
  auto a = build();
  auto b = build();
  std::mt19937_64 ra(9);
  std::mt19937_64 rb(9);
  const auto pa = plan(a, request_, ra);
  const auto pb = plan(b, request_, rb);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(pa.paths[j].waypoints_m, pb.paths[j].waypoints_m);
  }
}

TEST_F(PlanStepTest, UsesSuppliedParticleFilterLevels) {
  auto planner = build();
  auto levels = planner.predictLevels(request_.target, request_.t_s);
  for (auto& l : levels) {
    l.position_m += Eigen::Vector2d(0.0, 200.0);  // a PF prediction that differs from CV
  }
  std::mt19937_64 rng(3);
  const auto& p = plan(planner, request_, rng, levels);
  EXPECT_NEAR((p.payout_maps.back().target_m - levels.back().position_m).norm(), 0.0, 1e-12);
  levels.pop_back();
  EXPECT_THROW(plan(planner, request_, rng, levels), std::invalid_argument);
  // The failed request left the previous plan in place.
  EXPECT_TRUE(planner.hasPlan());
  EXPECT_EQ(planner.lastPlan()->levels.size(), 7u);
}

TEST_F(PlanStepTest, BadRequestsAreRejected) {
  auto planner = build();
  std::mt19937_64 rng(1);
  auto r = request_;
  r.uuv_positions.clear();
  EXPECT_THROW(plan(planner, r, rng), std::invalid_argument);
  r = request_;
  r.target.speed_mps = NAN;
  EXPECT_THROW(plan(planner, r, rng), std::invalid_argument);
  r = request_;
  r.uuv_positions[1].y() = INFINITY;
  EXPECT_THROW(plan(planner, r, rng), std::invalid_argument);
  EXPECT_FALSE(planner.hasPlan());
  EXPECT_EQ(planner.lastPlan(), nullptr);
  cfg_.replan.speed_change_fraction = 0.0;
  EXPECT_THROW(build(), std::invalid_argument);
}

// --- replanning triggers (Table 5.1), each exactly at its threshold and not just below ---

class ReplanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ref_.position = Eigen::Vector2d(0.0, 0.0);
    ref_.speed_mps = 1.0;
    ref_.heading_rad = 10.0 * kDeg;
  }
  tp::ReplanDecision eval(const tp::TrackerState& cur, double t = 0.0) const {
    return tp::evaluateReplan(cfg_, ref_, 0.0, cur, t, ts_, 7);
  }
  tp::ReplanConfig cfg_;
  tp::TrackerState ref_;
  double ts_ = 40.0 / (2.0 * 0.5144);
};

TEST_F(ReplanTest, NoChangeNoTrigger) {
  const auto d = eval(ref_, 10.0);
  EXPECT_FALSE(d.any());
  EXPECT_EQ(d.describe(), "none");
}

TEST_F(ReplanTest, SpeedTriggerAtTwentyPercent) {
  auto cur = ref_;
  for (double v : {1.2, 0.8}) {
    cur.speed_mps = v;
    const auto d = eval(cur);
    EXPECT_TRUE(d.speed) << v;
    EXPECT_FALSE(d.heading || d.time || d.no_plan);
    EXPECT_EQ(d.describe(), "speed");
  }
  for (double v : {1.2 - 1e-6, 0.8 + 1e-6}) {
    cur.speed_mps = v;
    EXPECT_FALSE(eval(cur).speed) << v;
  }
  // Other reference speeds (2 kn, 4 kn targets).
  ref_.speed_mps = 2.0 * 0.5144;
  cur.speed_mps = 1.2 * ref_.speed_mps;
  EXPECT_TRUE(eval(cur).speed);
  cur.speed_mps = 1.2 * ref_.speed_mps - 1e-6;
  EXPECT_FALSE(eval(cur).speed);
}

TEST_F(ReplanTest, HeadingTriggerAtTwentyPercentOfAHalfTurn) {
  auto cur = ref_;
  cur.heading_rad = ref_.heading_rad + 36.0 * kDeg;
  EXPECT_TRUE(eval(cur).heading);
  EXPECT_NEAR(eval(cur).heading_change_fraction, 0.2, 1e-12);
  cur.heading_rad = ref_.heading_rad - 36.0 * kDeg;
  EXPECT_TRUE(eval(cur).heading);
  cur.heading_rad = ref_.heading_rad + 36.0 * kDeg - 1e-6;
  EXPECT_FALSE(eval(cur).heading);
  EXPECT_FALSE(eval(cur).any());
  // Wrap-around: 170 deg -> -154 deg is a 36 deg turn.
  ref_.heading_rad = 170.0 * kDeg;
  cur.heading_rad = -154.0 * kDeg;
  EXPECT_TRUE(eval(cur).heading);
  cur.heading_rad = -154.0 * kDeg - 1e-6;
  EXPECT_FALSE(eval(cur).heading);
  cur.heading_rad = 170.0 * kDeg + 2.0 * kPi;  // same heading, other branch
  EXPECT_FALSE(eval(cur).heading);
  // Heading of a target at rest is undefined: no heading trigger.
  ref_.speed_mps = 0.0;
  cur.speed_mps = 0.05;
  cur.heading_rad = ref_.heading_rad + kPi;
  EXPECT_FALSE(eval(cur).heading);
}

TEST_F(ReplanTest, TimeTriggerAfterLevelNMinus2TimesTs) {
  const double limit = 5.0 * ts_;
  EXPECT_NEAR(eval(ref_, limit).time_limit_s, limit, 1e-12);
  EXPECT_TRUE(eval(ref_, limit).time);
  EXPECT_EQ(eval(ref_, limit).describe(), "time");
  EXPECT_FALSE(eval(ref_, limit - 1e-3).time);
  EXPECT_TRUE(eval(ref_, limit + 50.0).time);
}

TEST_F(ReplanTest, PlannerReportsTriggersAgainstItsLastPlan) {
  tp::CollaborativeQLearningConfig cfg;
  tp::CollaborativeQLearningPlanner planner(cfg, tp::test::saturatingPayout());
  EXPECT_NEAR(planner.replanTimeLimit(), 5.0 * planner.cellCrossingTime(), 1e-12);
  tp::TeamPlanRequest req;
  req.t_s = 50.0;
  req.uuv_positions = {{0, 0}, {0, 1000}, {1000, 0}};
  req.target = ref_;
  req.target.position = Eigen::Vector2d(500, 500);
  std::mt19937_64 rng(2);
  planner.makePlan(req, {}, tp::test::prismSnr(85.0), rng);
  auto cur = req.target;
  cur.speed_mps = 1.2;
  cur.heading_rad += 36.0 * kDeg;
  const auto d = planner.needsReplan(50.0 + planner.replanTimeLimit(), cur);
  EXPECT_TRUE(d.speed && d.heading && d.time);
  EXPECT_FALSE(d.no_plan);
  EXPECT_EQ(d.describe(), "speed,heading,time");
  EXPECT_FALSE(planner.needsReplan(50.0 + planner.replanTimeLimit() - 0.01, req.target).any());
  planner.reset(0);
  EXPECT_EQ(planner.needsReplan(0.0, cur).describe(), "no_plan");
}

#ifdef TRACKING_PLANNER_TEST_REAL_MODELS
// Integration with the project's sonar equation (Eq. 5.3) and search_planner's single-pass
// payout I*(1) (Eq. 4.24/4.30).
TEST(PlanStepRealModels, BroadsideGoalsWithSonarEquationAndEq424Payout) {
  tp::AcousticConfig ac;
  ac.noise_level_db = 85.0;
  ac.spreading = tp::Spreading::kSpherical;
  const auto acoustic = std::make_shared<tp::AcousticModel>(ac);
  const auto optimizer = std::make_shared<search_planner::OperatingPointOptimizer>(4.0);
  tp::SnrFunction snr = [acoustic](const Eigen::Vector2d& uuv, const Eigen::Vector2d& tgt, double heading) {
    const double aspect = tp::aspectAngleRad(tgt.x(), tgt.y(), heading, uuv.x(), uuv.y());
    return acoustic->activeSnrDb((uuv - tgt).norm(), aspect);
  };
  tp::PayoutFunction payout = [optimizer](double s, double prior) {
    return optimizer->optimise(s, prior, 1).info_bits;
  };
  // Thesis reference value (thesis-notes.md): I*(1) = 0.3428 bits at SNR 3, prior 0.5.
  EXPECT_NEAR(payout(3.0, 0.5), 0.3428, 2e-3);
  tp::CollaborativeQLearningConfig cfg;
  tp::CollaborativeQLearningPlanner planner(cfg, payout);
  tp::TeamPlanRequest req;
  req.t_s = 0.0;
  req.uuv_positions = {{700, 700}, {700, 2700}, {2000, 2000}};
  req.target.position = Eigen::Vector2d(1000.0, 1500.0);
  req.target.speed_mps = 1.0;
  req.target.heading_rad = 0.0;
  std::mt19937_64 rng(11);
  const auto& plan = planner.makePlan(req, {}, snr, rng);
  const auto& m = plan.payout_maps.back();
  const tp::CellIndex c{37, 37};
  EXPECT_GT(m.at({c.ix, c.iy + 10}), m.at({c.ix + 10, c.iy}));  // broadside > bow at 400 m
  std::vector<double> rel;
  for (const auto& g : plan.goals.goals) {
    rel.push_back(tp::test::wrapAngle(g.bearing_from_target_rad));
  }
  EXPECT_TRUE(std::any_of(rel.begin(), rel.end(), [](double b) { return b > kPi / 4.0 && b < 3.0 * kPi / 4.0; }));
  EXPECT_TRUE(std::any_of(rel.begin(), rel.end(), [](double b) { return b < -kPi / 4.0 && b > -3.0 * kPi / 4.0; }));
  std::sort(rel.begin(), rel.end());
  EXPECT_LT(std::max({rel[1] - rel[0], rel[2] - rel[1], rel[0] + 2.0 * kPi - rel[2]}), kPi);  // target inside
  for (const auto& p : plan.paths) {
    EXPECT_TRUE(p.reached_goal_by_policy);
  }
}
#endif

#include "tracking_planner/multi_qlearning.h"

#include "tracking_planner/goal_selection.h"
#include "test_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>

namespace tp = tracking_planner;

namespace {
class QLearningTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tp::LookaheadMapper mapper(lcfg_, tp::test::prismSnr(85.0), tp::test::saturatingPayout());
    levels_ = tp::predictConstantVelocity(Eigen::Vector2d(2000.0, 1500.0), 1.0, 0.0, 0.0, lcfg_.cellCrossingTime(), 7);
    maps_ = mapper.computeMaps(levels_);
    uuvs_ = {{1000, 900}, {1100, 2200}, {2300, 1900}};
    const auto sel = tp::selectGoals(maps_.back(), uuvs_, tp::GoalSelectionConfig());
    for (const auto& g : sel.goals) {
      goals_.push_back(g.cell);
    }
  }

  static void expectConnectedPath(const tp::UuvPath& p) {
    ASSERT_FALSE(p.cells.empty());
    EXPECT_EQ(p.cells.front(), p.start);
    EXPECT_EQ(p.cells.back(), p.goal);
    for (std::size_t i = 1; i < p.cells.size(); ++i) {
      const int dx = std::abs(p.cells[i].ix - p.cells[i - 1].ix);
      const int dy = std::abs(p.cells[i].iy - p.cells[i - 1].iy);
      EXPECT_LE(std::max(dx, dy), 1);
      EXPECT_GE(dx + dy, 1);
    }
  }

  tp::LookaheadConfig lcfg_;
  tp::MultiQLearningConfig qcfg_;
  std::vector<tp::LookaheadLevel> levels_;
  std::vector<tp::PayoutMap> maps_;
  std::vector<Eigen::Vector2d> uuvs_;
  std::vector<tp::CellIndex> goals_;
};
}  // namespace

TEST_F(QLearningTest, PolicyReachesItsGoalAvoidingTheStandoff) {
  tp::MultiQLearner planner(qcfg_);
  std::mt19937_64 rng(7);
  const auto paths = planner.plan(maps_, uuvs_, goals_, rng);
  ASSERT_EQ(paths.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    const auto& p = paths[j];
    SCOPED_TRACE(j);
    EXPECT_TRUE(p.reached_goal_by_policy);
    EXPECT_TRUE(p.converged);
    EXPECT_LE(p.episodes, qcfg_.max_episodes);
    expectConnectedPath(p);
    EXPECT_EQ(p.start, maps_.front().grid.nearestCell(uuvs_[j]));
    EXPECT_EQ(p.goal, goals_[j]);
    // Step t is taken at level min(t, N): never inside that level's stand-off.
    for (std::size_t t = 1; t < p.cells.size(); ++t) {
      const auto& m = maps_[std::min<std::size_t>(t, maps_.size()) - 1];
      EXPECT_FALSE(m.insideStandoff(p.cells[t])) << "step " << t;
    }
    // The learnt path is not much longer than the geodesic one.
    const auto d = tp::geodesicDistanceToGoal(maps_.back(), p.goal, 10.0);
    EXPECT_LE(static_cast<double>(p.cells.size() - 1), 1.5 * d[maps_.back().grid.linear(p.start)] + 3.0);
    EXPECT_EQ(p.waypoints_m.size(), p.cells.size() - 1);
    EXPECT_NEAR((p.waypoints_m.back() - maps_.back().grid.cellCenter(p.goal)).norm(), 0.0, 1e-9);
  }
}

TEST_F(QLearningTest, SameSeedSameResult) {
  tp::MultiQLearner planner(qcfg_);
  std::mt19937_64 a(123);
  std::mt19937_64 b(123);
  const auto pa = planner.plan(maps_, uuvs_, goals_, a);
  const auto pb = planner.plan(maps_, uuvs_, goals_, b);
  for (std::size_t j = 0; j < pa.size(); ++j) {
    EXPECT_EQ(pa[j].cells, pb[j].cells);
    EXPECT_EQ(pa[j].episodes, pb[j].episodes);
  }
}

TEST_F(QLearningTest, OffMapStartIsClampedToNearestCell) {
  tp::MultiQLearner planner(qcfg_);
  std::mt19937_64 rng(1);
  const Eigen::Vector2d far(-5000.0, 1500.0 + 17.0);
  const auto p = planner.planOne(maps_, far, goals_[0], rng);
  EXPECT_EQ(p.start.ix, 0);
  EXPECT_EQ(p.start, maps_.front().grid.nearestCell(far));
  expectConnectedPath(p);
  // The UUV is off the map: the first waypoint is the clamped start cell itself.
  EXPECT_EQ(p.waypoints_m.size(), p.cells.size());
  EXPECT_NEAR((p.waypoints_m.front() - maps_.front().grid.cellCenter(p.start)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(p.reached_goal_by_policy);
}

TEST_F(QLearningTest, ThesisRewardOnlyReachesANearGoalAndFollowsLevelMaps) {
  // Pure Algorithm 3 reward (no progress term) on a 9 x 9 map (chapter 4 size): the goal is
  // the best cell of L_N, the level maps reward a band moving across the map.
  tp::MultiQLearningConfig cfg = qcfg_;
  cfg.progress_reward_bits = 0.0;
  cfg.min_episodes = 1500;
  cfg.max_episodes = 2000;
  std::vector<tp::PayoutMap> maps(3);
  for (int l = 0; l < 3; ++l) {
    auto& m = maps[static_cast<std::size_t>(l)];
    m.grid.nx = 9;
    m.grid.ny = 9;
    m.grid.cell_size_m = 40.0;
    m.level = l + 1;
    m.target_m = Eigen::Vector2d(-1000.0, -1000.0);  // stand-off far away
    m.standoff_radius_m = 0.0;
    m.payout_bits.assign(81, 0.05);
  }
  const tp::CellIndex goal{4, 4};
  maps.back().payout_bits[maps.back().grid.linear(goal)] = 0.9;
  tp::MultiQLearner planner(cfg);
  std::mt19937_64 rng(5);
  const auto p = planner.planOne(maps, maps[0].grid.cellCenter({1, 1}), goal, rng);
  EXPECT_TRUE(p.reached_goal_by_policy);
  expectConnectedPath(p);
  EXPECT_EQ(p.cells.size(), 4u);  // the diagonal (1,1)->(2,2)->(3,3)->(4,4)
  // Collected payout uses the level of each step: steps 1, 2 at levels 1, 2, the goal at L_N.
  EXPECT_NEAR(p.collected_payout_bits, 0.05 + 0.05 + 0.9, 1e-12);
}

TEST_F(QLearningTest, GeodesicDistanceIsOctileInFreeSpaceAndDetoursTheStandoff) {
  const auto& m = maps_.back();
  const tp::CellIndex goal{37, 37 + 12};  // north of the target, outside the 300 m stand-off
  const auto d = tp::geodesicDistanceToGoal(m, goal, 10.0);
  const tp::CellIndex free_cell{37 + 20, 37 + 30};
  EXPECT_NEAR(d[m.grid.linear(free_cell)], 18.0 * std::sqrt(2.0) + 2.0, 1e-9);  // 18 diagonal + 2 straight
  const tp::CellIndex south{37, 37 - 12};                                       // the other side of the stand-off disk
  EXPECT_GT(d[m.grid.linear(south)], 24.0 + 2.0);
  EXPECT_THROW(tp::geodesicDistanceToGoal(m, {-1, 0}, 10.0), std::invalid_argument);
}

TEST_F(QLearningTest, BadInputIsRejected) {
  tp::MultiQLearningConfig bad = qcfg_;
  bad.gamma = 1.0;
  EXPECT_THROW(tp::MultiQLearner{bad}, std::invalid_argument);
  bad = qcfg_;
  bad.epsilon = 1.5;
  EXPECT_THROW(tp::MultiQLearner{bad}, std::invalid_argument);
  tp::MultiQLearner planner(qcfg_);
  std::mt19937_64 rng(1);
  EXPECT_THROW(planner.plan({}, uuvs_, goals_, rng), std::invalid_argument);
  EXPECT_THROW(planner.plan(maps_, uuvs_, {goals_[0]}, rng), std::invalid_argument);
  EXPECT_THROW(planner.planOne(maps_, uuvs_[0], {75, 0}, rng), std::invalid_argument);
  EXPECT_THROW(planner.planOne(maps_, Eigen::Vector2d(NAN, 0), goals_[0], rng), std::invalid_argument);
}

TEST(RemoveCollinearWaypoints, KeepsEndsAndTurnsOnly) {
  const std::vector<Eigen::Vector2d> w{{0, 0}, {40, 0}, {80, 0}, {120, 40}, {160, 80}, {160, 120}};
  const auto c = tp::removeCollinearWaypoints(w);
  const std::vector<Eigen::Vector2d> expected{{0, 0}, {80, 0}, {160, 80}, {160, 120}};
  EXPECT_EQ(c, expected);
  // A reversal is a turn.
  const std::vector<Eigen::Vector2d> back{{0, 0}, {40, 0}, {0, 0}};
  EXPECT_EQ(tp::removeCollinearWaypoints(back).size(), 3u);
  EXPECT_EQ(tp::removeCollinearWaypoints({{1, 2}}).size(), 1u);
}

// Search grid, energy, planners, Q-learning, RocSensor and the SearchMission engine.
#include "search_planner/energy.h"
#include "search_planner/information.h"
#include "search_planner/planners.h"
#include "search_planner/q_learning.h"
#include "search_planner/roc.h"
#include "search_planner/roc_sensor.h"
#include "search_planner/search_grid.h"
#include "search_planner/search_mission.h"
#include "search_planner/study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include "vehicle_sims/angles.h"

using namespace search_planner;

namespace {
std::shared_ptr<const PayoutTable> sharedTable() {
  static std::shared_ptr<const PayoutTable> t = std::make_shared<PayoutTable>(PayoutTableConfig());
  return t;
}

class MissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = MissionConfig();
    grid_ = std::make_unique<SearchGrid>(makeSearchGrid("snr3", cfg_.grid));
  }
  MissionConfig cfg_;
  std::unique_ptr<SearchGrid> grid_;
};
}  // namespace

TEST(SearchGrid, EnvironmentsAndGeometry) {
  GridConfig g;
  const SearchGrid grad = makeSearchGrid("gradient", g);
  EXPECT_DOUBLE_EQ(grad.snr(grad.index(0, 3)), 0.3);
  EXPECT_DOUBLE_EQ(grad.snr(grad.index(7, 3)), 3.0);
  const SearchGrid zoned = makeSearchGrid("zoned", g);
  EXPECT_EQ(zoned.snr(zoned.index(0, 0)), 3.0);
  EXPECT_EQ(zoned.snr(zoned.index(5, 0)), 1.0);
  EXPECT_EQ(zoned.snr(zoned.index(5, 5)), 3.0);
  const SearchGrid r1 = makeSearchGrid("random:11", g), r2 = makeSearchGrid("random:11", g);
  EXPECT_EQ(r1.snrMap(), r2.snrMap());
  for (double s : r1.snrMap()) {
    EXPECT_GE(s, 0.0);
    EXPECT_LT(s, 3.0);
  }
  EXPECT_NE(makeSearchGrid("random:12", g).snrMap(), r1.snrMap());
  EXPECT_DOUBLE_EQ(grad.centreX(grad.index(2, 1)), 100.0);
  EXPECT_DOUBLE_EQ(grad.centreY(grad.index(2, 1)), 60.0);
  EXPECT_EQ(grad.cellAt(100.0, 60.0), grad.index(2, 1));
  EXPECT_EQ(grad.cellAt(-1.0, 60.0), -1);
  EXPECT_THROW(makeSearchGrid("nonsense", g), std::invalid_argument);
  EXPECT_THROW(grad.checkCell(64), std::out_of_range);
}

TEST(SearchGrid, UserMapsFromFiles) {
  const std::string csv = "/tmp/search_planner_test_map.csv";
  {
    std::ofstream f(csv);
    f << "# test\n1,2,3\n0.5,0.5,0.5\n";
  }
  GridConfig g;
  const SearchGrid m = makeSearchGrid(csv, g);
  EXPECT_EQ(m.nx(), 3);
  EXPECT_EQ(m.ny(), 2);
  EXPECT_EQ(m.snr(m.index(2, 0)), 3.0);
  const std::string yaml = "/tmp/search_planner_test_map.yaml";
  {
    std::ofstream f(yaml);
    f << "nx: 2\nny: 2\ncell_size_m: 10\nsnr: [1, 2, 3, 4]\n";
  }
  const SearchGrid y = makeSearchGrid(yaml, g);
  EXPECT_EQ(y.config().cell_size_m, 10.0);
  EXPECT_EQ(y.snr(3), 4.0);
  {
    std::ofstream f(csv);
    f << "1,2\n1,x\n";
  }
  try {
    makeSearchGrid(csv, g);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("malformed"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(yaml);
    f << "nx: 2\nny: 2\nsnr: [1, 2, -3, 4]\n";
  }
  EXPECT_THROW(makeSearchGrid(yaml, g), std::invalid_argument);
  std::remove(csv.c_str());
  std::remove(yaml.c_str());
}

TEST(Targets, SeededPlacement) {
  const auto a = placeTargets(64, 5, 0.5), b = placeTargets(64, 5, 0.5), c = placeTargets(64, 6, 0.5);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  int total = 0;
  for (int s = 0; s < 200; ++s)
    for (auto t : placeTargets(64, s, 0.5)) total += t;
  EXPECT_NEAR(total / (200.0 * 64.0), 0.5, 0.02);
  EXPECT_EQ(placeTargets(64, 1, 0.0), std::vector<std::uint8_t>(64, 0));
}

TEST(Energy, TurnsAndDistance) {
  EnergyConfig ec;
  ec.turn_cost_m_per_rad = 10.0;
  const EnergyModel em(ec);
  VehiclePose p, q;
  MoveCost c = em.move(p, 40.0, 0.0, q);
  EXPECT_DOUBLE_EQ(c.energy, 40.0);
  c = em.move(q, 40.0, 40.0, p);  // 90 degree turn left
  EXPECT_NEAR(c.energy, 40.0 + 10.0 * vehicle_sims::kPi / 2, 1e-9);
  EXPECT_NEAR(p.heading_rad, vehicle_sims::kPi / 2, 1e-12);
  c = em.move(p, 40.0, 40.0, q);  // no move, no cost
  EXPECT_EQ(c.energy, 0.0);
  // One 8x8 sweep: 63 moves of 40 m, 14 quarter turns.
  const SearchGrid g = makeSearchGrid("snr3");
  EXPECT_NEAR(boustrophedonBudget(g, em, 1), 63 * 40.0 + 14 * 10.0 * vehicle_sims::kPi / 2, 1e-6);
  // Three sweeps: two extra reversals (pi) and 2 x 63 moves.
  EXPECT_NEAR(boustrophedonBudget(g, em, 3),
              189 * 40.0 + 42 * 10.0 * vehicle_sims::kPi / 2 + 2 * 10.0 * vehicle_sims::kPi, 1e-6);
}

TEST(Planners, BoustrophedonCoversEveryCell) {
  const auto order = boustrophedonOrder(8, 8, 3);
  EXPECT_EQ(order.size(), 64u + 63u + 63u);
  std::set<int> first(order.begin(), order.begin() + 64);
  EXPECT_EQ(first.size(), 64u);
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int dx = std::abs(order[i] % 8 - order[i - 1] % 8), dy = std::abs(order[i] / 8 - order[i - 1] / 8);
    EXPECT_EQ(dx + dy, 1) << "step " << i;  // neighbour moves only
  }
}

TEST_F(MissionTest, BoustrophedonMissionVisitsAllCellsThreeTimes) {
  cfg_.planner = "boustrophedon";
  const MissionRun run = runBatchMission(cfg_, *grid_, sharedTable(), 3);
  EXPECT_EQ(run.metrics.cell_visits, 190);
  EXPECT_EQ(run.metrics.segments, 3);
  EXPECT_NEAR(run.metrics.energy, run.metrics.energy_budget, 1e-6);
  std::vector<int> looks(64, 0);
  for (int c : run.visit_order) ++looks[c];
  for (int c = 0; c < 64; ++c) EXPECT_GE(looks[c], 2) << c;
}

TEST_F(MissionTest, GreedyPicksMaxPayoutCell) {
  // One cell has much higher SNR: greedy goes there first.
  std::vector<double> snr(64, 0.5);
  snr[45] = 3.0;
  const SearchGrid g(cfg_.grid, snr);
  const PayoutMatrix pm(g, std::vector<double>(64, 0.5), *sharedTable());
  const EnergyModel em;
  PlanRequest req;
  req.grid = &g;
  req.energy = &em;
  req.payout = &pm;
  req.looks.assign(64, 0);
  req.current_cell = 0;
  req.pose.x_m = g.centreX(0);
  req.pose.y_m = g.centreY(0);
  req.energy_allowance = 1e5;
  GreedyPlanner greedy;
  const auto plan = greedy.plan(req);
  ASSERT_FALSE(plan.empty());
  EXPECT_EQ(plan[0], 45);
  // Each selection is the argmax of the next-look payout given the selections before it.
  std::vector<int> looks(64, 0);
  int current = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(plan.size(), 30); ++i) {
    double best = -1;
    for (int c = 0; c < 64; ++c)
      if (c != current) best = std::max(best, pm.at(c, looks[c] + 1));
    EXPECT_NEAR(pm.at(plan[i], looks[plan[i]] + 1), best, 1e-12) << i;
    ++looks[plan[i]];
    current = plan[i];
  }
}

TEST(QLearning, ReachesGoalNearShortestPathWithHighGain) {
  // Only the goal pays (the path's cells pay 1/300 of it): the discounted optimum is a shortest
  // path.
  QLearningConfig qc;
  qc.reward_gain = 24.0;
  qc.gamma = 0.5;
  QLearner q(qc);
  LearnerRng rng(1);
  for (int goal : {63, 7, 56, 27}) {
    std::vector<double> reward(64, 0.001);
    reward[goal] = 0.3428;
    const QLearningResult r = q.learnPath(8, 8, reward, 0, goal, rng);
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.back(), goal);
    EXPECT_TRUE(r.policy_reached_goal);
    const int cheb = std::max(goal % 8, goal / 8);
    EXPECT_LE(static_cast<int>(r.path.size()), cheb + 3) << "goal " << goal;  // sampled learning: near-shortest
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      const int prev = i ? r.path[i - 1] : 0;
      EXPECT_LE(std::abs(r.path[i] % 8 - prev % 8), 1);
      EXPECT_LE(std::abs(r.path[i] / 8 - prev / 8), 1);
    }
  }
}

TEST(QLearning, LowGainPrefersHighRewardCells) {
  // A ridge of high reward off the straight line: with low gain and high gamma the path detours
  // through it, with high gain it goes (nearly) straight.
  std::vector<double> reward(64, 0.01);
  for (int x = 0; x < 8; ++x) reward[3 * 8 + x] = 0.3;
  reward[7] = 0.3;  // the goal
  QLearningConfig lo;
  lo.reward_gain = 2.0;
  lo.gamma = 0.9;
  LearnerRng rng(2);
  const QLearningResult a = QLearner(lo).learnPath(8, 8, reward, 0, 7, rng);
  EXPECT_EQ(a.path.back(), 7);
  const int ridge = static_cast<int>(std::count_if(a.path.begin(), a.path.end(), [](int c) { return c / 8 == 3; }));
  EXPECT_GE(ridge, 3);
  QLearningConfig hi;
  hi.reward_gain = 200.0;
  hi.gamma = 0.5;
  const QLearningResult b = QLearner(hi).learnPath(8, 8, reward, 0, 7, rng);
  EXPECT_EQ(b.path.back(), 7);
  EXPECT_TRUE(b.converged) << b.episodes;
  EXPECT_LE(b.path.size(), 8u);
}

TEST(QLearning, BadConfigRejected) {
  QLearningConfig c;
  c.gamma = 1.0;
  EXPECT_THROW(QLearner{c}, std::invalid_argument);
  c = QLearningConfig();
  c.alpha = 0.0;
  EXPECT_THROW(QLearner{c}, std::invalid_argument);
}

TEST_F(MissionTest, BeliefUpdatesFollowBayes) {
  SearchMission m(cfg_, *grid_, sharedTable(), 1);
  const auto& plan = m.planSegment();
  ASSERT_GE(plan.size(), 2u);
  EXPECT_EQ(plan[0], cfg_.start_cell);
  const OperatingPoint op = m.operatingPoint(plan[0]);
  EXPECT_NEAR(op.p_d, rocDetectionProbability(op.p_f, 3.0), 1e-10);
  m.addDetection({plan[0], true, 0.8, 0.1});
  EXPECT_NEAR(m.belief()[plan[0]], 0.4 / 0.45, 1e-12);
  m.addDetection({plan[1], false, 0.8, 0.1});
  EXPECT_NEAR(m.belief()[plan[1]], 0.1 / 0.55, 1e-12);
  EXPECT_NEAR(m.infoBits(), 2.0 - binaryEntropy(0.4 / 0.45) - binaryEntropy(0.1 / 0.55), 1e-12);
  EXPECT_EQ(m.metrics().cell_visits, 2);
  // Bad outcomes are rejected and leave the state alone.
  EXPECT_THROW(m.addDetection({99, true, 0.8, 0.1}), std::out_of_range);
  EXPECT_THROW(m.addDetection({plan[2], true, 1.8, 0.1}), std::invalid_argument);
  EXPECT_EQ(m.metrics().cell_visits, 2);
  EXPECT_THROW(m.planSegment(), std::logic_error);
}

TEST_F(MissionTest, EnergyAccountingAndSegments) {
  for (const std::string planner : {"qlearning", "greedy", "boustrophedon"}) {
    cfg_.planner = planner;
    SearchMission m(cfg_, *grid_, sharedTable(), 4);
    RocSensor sensor(*grid_, placeTargets(64, 4, 0.5), 4, 4.0, 0.5);
    const EnergyModel em(cfg_.energy);
    int segments = 0;
    while (!m.finished()) {
      const double before = m.energyUsed();
      const VehiclePose pose = m.pose();
      const std::vector<int> plan = m.planSegment();
      ++segments;
      const double planned = em.pathCost(*grid_, pose, plan).energy;
      EXPECT_LE(before + planned, m.energyBudget() * segments / 3.0 + 1e-6) << planner;
      sensor.beginSegment(plan);
      for (int c : plan) {
        const Look l = sensor.look(c);
        m.addDetection({l.cell, l.detected, l.p_d, l.p_f});
      }
      EXPECT_NEAR(m.energyUsed() - before, planned, 1e-6) << planner;
    }
    EXPECT_EQ(segments, 3) << planner;
    EXPECT_EQ(m.replans(), 2) << planner;
    EXPECT_LE(m.energyUsed(), m.energyBudget() + 1e-6) << planner;
    EXPECT_GT(m.energyUsed(), 0.9 * m.energyBudget()) << planner;
    // Sensor's mirrored belief equals the mission's.
    EXPECT_EQ(sensor.belief(), m.belief()) << planner;
    const MissionMetrics mm = m.metrics(&sensor.truth());
    EXPECT_GT(mm.info_bits, 0.0);
    EXPECT_GT(mm.expected_bits, 0.0);
    EXPECT_EQ(mm.hits + mm.misses, mm.targets);
    EXPECT_EQ(mm.off_plan_looks, 0);
  }
}

TEST_F(MissionTest, SeedsGiveIdenticalRuns) {
  for (const std::string planner : {"qlearning", "greedy"}) {
    cfg_.planner = planner;
    const MissionRun a = runBatchMission(cfg_, *grid_, sharedTable(), 17);
    const MissionRun b = runBatchMission(cfg_, *grid_, sharedTable(), 17);
    const MissionRun c = runBatchMission(cfg_, *grid_, sharedTable(), 18);
    EXPECT_EQ(a.visit_order, b.visit_order);
    EXPECT_EQ(a.metrics.info_bits, b.metrics.info_bits);
    EXPECT_EQ(a.metrics.hits, b.metrics.hits);
    EXPECT_NE(a.metrics.info_bits, c.metrics.info_bits);
  }
}

TEST_F(MissionTest, SensorDrawOrderIsPerCell) {
  // The k-th look at a cell gives the same outcome whatever other cells were looked at before.
  const auto truth = placeTargets(64, 9, 0.5);
  RocSensor a(*grid_, truth, 9, 4.0, 0.5), b(*grid_, truth, 9, 4.0, 0.5);
  a.beginSegment({5, 6, 5});
  b.beginSegment({5, 6, 5});
  const Look a1 = a.look(5), a2 = a.look(6), a3 = a.look(5);
  const Look b2 = b.look(6), b1 = b.look(5), b3 = b.look(5);
  EXPECT_EQ(a1.detected, b1.detected);
  EXPECT_EQ(a2.detected, b2.detected);
  EXPECT_EQ(a3.detected, b3.detected);
  EXPECT_EQ(a3.pass_count, 2);
  EXPECT_DOUBLE_EQ(a1.p_f, a3.p_f);  // both looks use the 2-pass operating point
}

TEST_F(MissionTest, StudyIndependentOfThreadCount) {
  std::vector<StudyJob> jobs;
  for (int s = 0; s < 4; ++s)
    jobs.push_back({"compare", "snr3", s % 2 ? "greedy" : "qlearning", 6.0, 0.5, static_cast<std::uint64_t>(s)});
  const auto r1 = runStudy(jobs, cfg_, 1);
  const auto r2 = runStudy(jobs, cfg_, 2);
  ASSERT_EQ(r1.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(r1[i].metrics.info_bits, r2[i].metrics.info_bits);
  // Cumulative information never decreases along the mission, starts at 0 bit and at
  // t = 1.0 x boustrophedon time (when the mission outlasts it) is the information gathered
  // by then, so the curve ends at or below the run's total.
  const auto curve = infoAtNormalisedTimes(r1[0], 11, 1.0);
  ASSERT_EQ(curve.size(), 11u);
  EXPECT_GT(curve.back(), 0.0);
  EXPECT_LE(curve.back(), r1[0].metrics.info_bits + 1e-9);
  for (std::size_t i = 1; i < curve.size(); ++i)
    EXPECT_GE(curve[i], curve[i - 1]) << "information decreased between points " << i - 1 << " and " << i;
}

TEST(MissionConfigYaml, ShippedFilesAreValid) {
  const MissionConfig c = loadMissionConfig(std::string(SEARCH_CONFIG_DIR) + "/search_defaults.yaml");
  const MissionConfig d;
  EXPECT_EQ(c.planner, d.planner);
  EXPECT_EQ(c.qlearning.reward_gain, d.qlearning.reward_gain);
  EXPECT_EQ(c.qlearning.gamma, d.qlearning.gamma);
  EXPECT_EQ(c.energy.turn_cost_m_per_rad, d.energy.turn_cost_m_per_rad);
  EXPECT_EQ(c.payout.max_passes, d.payout.max_passes);
  const SearchGrid g = makeSearchGrid(std::string(SEARCH_CONFIG_DIR) + "/env_zoned_example.yaml");
  EXPECT_EQ(g.cellCount(), 64);
  EXPECT_EQ(g.snr(0), 3.0);
  EXPECT_EQ(g.snr(63), 3.0);
  EXPECT_EQ(g.snr(7), 1.0);
  EXPECT_THROW(loadMissionConfig("/nonexistent/search.yaml"), std::invalid_argument);
}

TEST(MissionConfigYaml, OverlayAndRejects) {
  const MissionConfig c = parseMissionConfig("planner: greedy\nqlearning: {gamma: 0.7}\ngrid: {nx: 6}\n");
  EXPECT_EQ(c.planner, "greedy");
  EXPECT_EQ(c.qlearning.gamma, 0.7);
  EXPECT_EQ(c.grid.nx, 6);
  EXPECT_EQ(c.grid.ny, 8);
  const MissionConfig d = parseMissionConfig("datum: {latitude_deg: 44.5, longitude_deg: -63.5}\n");
  EXPECT_EQ(d.datum.latitude_deg, 44.5);
  EXPECT_EQ(d.datum.longitude_deg, -63.5);
  const std::pair<const char*, const char*> bad[] = {{"planner: astar\n", "planner"},
                                                     {"datum: {latitude_deg: 91}\n", "datum.latitude_deg"},
                                                     {"datum: {longitude_deg: -200}\n", "datum.longitude_deg"},
                                                     {"datum: {lat: 44}\n", "lat"},
                                                     {"qlearning: {gamma: 1.5}\n", "gamma"},
                                                     {"qlearning: {gama: 0.5}\n", "gama"},
                                                     {"grid: {nx: abc}\n", "nx"},
                                                     {"target_prior: 2\n", "target_prior"},
                                                     {"segments: [1\n", "YAML"}};
  for (const auto& b : bad) {
    try {
      parseMissionConfig(b.first);
      ADD_FAILURE() << b.first;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(b.second), std::string::npos) << e.what();
    }
  }
}

// ---- consumed payouts, the energy-aware planner, map families and bad maps

TEST(QLearning, ConsumedPayoutsMakeLoopsWorthlessAndPathsReachTheGoal) {
  // A pocket of two rewarding cells next to the start, the goal far away. Stationary rewards
  // make a loop in the pocket worth r / (1 - gamma) = 10 r at gamma 0.9, more than the goal's
  // 4 r gamma^6: the policy cycles. With payouts consumed on entry the pocket pays once.
  std::vector<double> reward(64, 0.001);
  reward[1] = reward[8] = reward[9] = 0.3;
  reward[63] = 0.3;
  const std::vector<double> after(64, 0.0);
  QLearningConfig qc;
  qc.reward_gain = 4.0;
  qc.gamma = 0.9;
  qc.consume_payouts = false;
  qc.convergence = QLearningConvergence::kValues;  // far goal at gamma 0.9: the values settle
  LearnerRng rng(3);
  const QLearningResult stationary = QLearner(qc).learnPath(8, 8, reward, 0, 63, rng, 0.0, &after);
  qc.consume_payouts = true;
  const QLearningResult consumed = QLearner(qc).learnPath(8, 8, reward, 0, 63, rng, 0.0, &after);
  EXPECT_FALSE(stationary.policy_reached_goal);
  EXPECT_TRUE(consumed.policy_reached_goal);
  EXPECT_TRUE(consumed.converged) << consumed.episodes;
  EXPECT_EQ(consumed.path.back(), 63);
}

TEST(QLearning, PolicyConvergenceStopsOnceThePathIsStable) {
  // Homogeneous payouts, goal three cells away (thesis defaults: gain 6, gamma 0.5). The policy
  // criterion stops once the greedy path has stayed the same for policy_patience episodes, well
  // before the cap; the value criterion (with consumed payouts a revisited cell's target keeps
  // changing with the episode's history) runs to the cap. Both paths are shortest.
  const std::vector<double> reward(64, 0.3), after(64, 0.2);
  QLearningConfig qc;
  LearnerRng rng(5);
  const QLearningResult policy = QLearner(qc).learnPath(8, 8, reward, 0, 27, rng, 0.0, &after);
  EXPECT_TRUE(policy.converged) << policy.episodes;
  EXPECT_GE(policy.episodes, qc.policy_patience);
  EXPECT_LT(policy.episodes, qc.max_episodes / 2);
  EXPECT_TRUE(policy.policy_reached_goal);
  EXPECT_LE(policy.path.size(), 5u);  // the shortest path (3) or a one-cell detour through fresh payout
  EXPECT_EQ(policy.path.back(), 27);
  qc.convergence = QLearningConvergence::kValues;
  const QLearningResult values = QLearner(qc).learnPath(8, 8, reward, 0, 27, rng, 0.0, &after);
  EXPECT_GT(values.episodes, 2 * policy.episodes);
  EXPECT_LE(values.path.size(), 5u);
  EXPECT_EQ(values.path.back(), 27);
  // the criterion and its patience are validated and read from YAML
  EXPECT_EQ(parseMissionConfig("qlearning: {convergence: values}\n").qlearning.convergence,
            QLearningConvergence::kValues);
  EXPECT_EQ(parseMissionConfig("qlearning: {policy_patience: 50}\n").qlearning.policy_patience, 50);
  EXPECT_THROW(parseMissionConfig("qlearning: {convergence: soon}\n"), std::invalid_argument);
  EXPECT_THROW(parseMissionConfig("qlearning: {policy_patience: 0}\n"), std::invalid_argument);
}

TEST(QLearning, RewardAfterSizeChecked) {
  QLearner q;
  LearnerRng rng(1);
  const std::vector<double> reward(64, 0.3), bad(3, 0.0);
  EXPECT_THROW(q.learnPath(8, 8, reward, 0, 9, rng, 0.0, &bad), std::invalid_argument);
}

TEST(EnergyQLearning, StraightCorridorWhenTurnsAreExpensive) {
  // Homogeneous payouts, goal straight ahead along the bottom row: with a high turn cost the
  // energy-priced path is the straight row.
  EnergyConfig ec;
  ec.turn_cost_m_per_rad = 30.0;
  const EnergyModel em(ec);
  const std::vector<double> reward(64, 0.3428), after(64, 0.2134);
  QLearningConfig qc;
  EnergyQLearner q(qc);
  LearnerRng rng(5);
  const QLearningResult r = q.learnPath(8, 8, 40.0, reward, after, 0, 5, 0.0, em, 0.3428 / 40.0, rng);
  ASSERT_TRUE(r.policy_reached_goal);
  EXPECT_EQ(r.path, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_THROW(q.learnPath(8, 8, 40.0, reward, after, 0, 5, 0.0, em, -1.0, rng), std::invalid_argument);
}

TEST(Planners, NamesAndFactory) {
  for (const auto& n : plannerNames()) EXPECT_EQ(makePlanner(n, QLearningConfig(), 1)->name(), n);
  EXPECT_THROW(makePlanner("astar", QLearningConfig(), 1), std::invalid_argument);
}

TEST(Planners, EnergyAwareAtLeastBoustrophedonOnHomogeneousMap) {
  // Same seeds, same targets: the energy-aware planner's expected information is not below
  // the boustrophedon's on SNR 3 (it can fly the lawnmower when that takes more).
  MissionConfig c;
  c.env = "snr3";
  const SearchGrid g = makeSearchGrid(c.env, c.grid);
  auto table = std::make_shared<PayoutTable>(c.payout);
  double e_sum = 0.0, b_sum = 0.0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    c.planner = "qlearning_energy";
    const MissionRun e = runBatchMission(c, g, table, seed);
    c.planner = "boustrophedon";
    const MissionRun b = runBatchMission(c, g, table, seed);
    EXPECT_LE(e.metrics.energy, e.metrics.energy_budget + 1e-6);
    e_sum += e.metrics.expected_bits;
    b_sum += b.metrics.expected_bits;
  }
  EXPECT_GE(e_sum, b_sum - 0.02 * b_sum);
}

TEST(SearchGrid, AlternatingFamilies) {
  GridConfig gc;
  const auto stripes = makeSnrMap("stripes", gc);
  EXPECT_DOUBLE_EQ(stripes[0], 0.3);
  EXPECT_DOUBLE_EQ(stripes[2], 3.0);
  EXPECT_DOUBLE_EQ(stripes[8 + 2], 3.0);
  const auto checker = makeSnrMap("checker", gc);
  EXPECT_DOUBLE_EQ(checker[0], 0.3);
  EXPECT_DOUBLE_EQ(checker[1], 3.0);
  EXPECT_DOUBLE_EQ(checker[8], 3.0);
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + "/" + name;
  std::ofstream(p) << text;
  return p;
}

std::string mapError(const std::string& path) {
  GridConfig gc;
  try {
    makeSnrMap(path, gc);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SearchGrid, BadMapFilesNameFileRowAndColumn) {
  const std::string ragged = writeTemp("ragged.csv", "1,2,3\n1,2\n");
  EXPECT_NE(mapError(ragged).find("ragged.csv: row 2, column 3"), std::string::npos) << mapError(ragged);
  const std::string nan = writeTemp("nan.csv", "1,2\n1,nan\n");
  EXPECT_NE(mapError(nan).find("row 2, column 2"), std::string::npos) << mapError(nan);
  const std::string neg = writeTemp("neg.csv", "1,-2\n1,1\n");
  EXPECT_NE(mapError(neg).find("row 1, column 2"), std::string::npos) << mapError(neg);
  const std::string empty = writeTemp("empty.csv", "");
  EXPECT_NE(mapError(empty).find("empty"), std::string::npos) << mapError(empty);
  const std::string yaml = writeTemp("types.yaml", "nx: 2\nny: 1\nsnr: [1, abc]\n");
  EXPECT_NE(mapError(yaml).find("types.yaml (snr[1]"), std::string::npos) << mapError(yaml);
  EXPECT_NE(mapError(yaml).find("expected a finite number, got 'abc' (line 3, column"), std::string::npos)
      << mapError(yaml);
  EXPECT_NE(mapError(yaml).find("snr[1]"), std::string::npos) << mapError(yaml);
  const std::string yaml2 = writeTemp("types2.yaml", "nx: [1]\nsnr: [1, 2]\n");
  EXPECT_NE(mapError(yaml2).find("types2.yaml: nx: expected an integer, got a list (line 1"), std::string::npos)
      << mapError(yaml2);
}

TEST(SearchGrid, CapsOnSizeAndCell) {
  GridConfig g;
  g.nx = 1000;
  g.ny = 1000;
  EXPECT_THROW(validate(g), std::invalid_argument);
  g.nx = 1;
  g.ny = 1;
  EXPECT_THROW(validate(g), std::invalid_argument);
  g.nx = 8;
  g.ny = 8;
  g.cell_size_m = 1e308;
  EXPECT_THROW(validate(g), std::invalid_argument);
}

// The effective configuration a node puts on the parameter server reads back as itself.
TEST(MissionConfigYaml, DumpRoundTripsEveryField) {
  MissionConfig c;
  c.env = "random:7";
  c.target_prior = 0.3;
  c.planner = "greedy";
  c.sweeps = 4;
  c.segments = 2;
  c.start_cell = 5;
  c.start_heading_rad = 0.25;
  c.grid.nx = 6;
  c.grid.ny = 7;
  c.grid.cell_size_m = 35.5;
  c.grid.origin_x_m = -10.0;
  c.grid.origin_y_m = 12.125;
  c.qlearning.alpha = 0.4;
  c.qlearning.gamma = 0.3;
  c.qlearning.epsilon = 0.1;
  c.qlearning.reward_gain = 24.0;
  c.qlearning.eight_connected = false;
  c.qlearning.min_episodes = 10;
  c.qlearning.max_episodes = 900;
  c.qlearning.patience = 15;
  c.qlearning.tolerance = 2e-4;
  c.qlearning.max_steps_factor = 3;
  c.qlearning.tie_tolerance = 5e-3;
  c.qlearning.consume_payouts = false;
  c.energy.turn_cost_m_per_rad = 7.5;
  c.energy.speed_mps = 1.5;
  c.energy.turn_time_s_per_rad = 2.0;
  c.payout.nu = 3.0;
  c.payout.max_passes = 9;
  c.payout.snr_max = 50.0;
  c.payout.snr_step = 0.05;
  c.payout.prior_nodes = 65;
  const std::string text = dumpMissionConfig(c);
  const MissionConfig r = parseMissionConfig(text);  // from the struct defaults: every key is read
  EXPECT_EQ(dumpMissionConfig(r), text);
  EXPECT_EQ(r.env, c.env);
  EXPECT_EQ(r.qlearning.gamma, 0.3);
  EXPECT_EQ(r.qlearning.eight_connected, false);
  EXPECT_EQ(r.grid.origin_y_m, 12.125);
  EXPECT_EQ(r.payout.prior_nodes, 65);
  EXPECT_EQ(r.energy.turn_cost_m_per_rad, 7.5);
  EXPECT_NE(dumpMissionConfig(MissionConfig()), text);  // the dump depends on the values
  // whole-valued reals stay reals (a decimal point), integers stay integers
  EXPECT_NE(text.find("cell_size_m: 35.5"), std::string::npos) << text;
  EXPECT_NE(text.find("reward_gain: 24.0"), std::string::npos) << text;
  EXPECT_NE(text.find("nx: 6\n"), std::string::npos) << text;
}

// CNA heading planner (Algorithm 1): options, error models (Eqs. 2-5, EKF), penalties (Eqs. 7-10).
#include <gtest/gtest.h>

#include <random>

#include "mrobot/cna_model_comparison.h"
#include "mrobot/cna_planner.h"

using namespace mrobot;

namespace {
CnaConfig tankCna() {
  CnaConfig c;
  c.speed_mps = 0.2;
  c.min_dist_m = 1.2;
  c.max_dist_m = 10.0;
  c.min_standoff_m = 1.5;
  c.comms_range_m = 14.0;
  c.command_ship = Vec2(-7.0, 0.0);
  return c;
}
PenaltyInputs neutral() {
  PenaltyInputs in;
  in.d_mate_min = 5.0;
  in.d_mate_max = 5.0;
  in.d_target = 5.0;
  in.d_ship = 5.0;
  in.boundary_excess = -1.0;
  return in;
}
/** Open water: no boundary penalty. */
Environment unboundedSea() {
  Environment sea;
  sea.bounded = false;
  return sea;
}
/** The one teammate of most cases: a dead-reckoning UUV named "uuv" at `position`. */
CnaTeammate deadReckoningUuv(const Vec3& position) {
  CnaTeammate m;
  m.name = "uuv";
  m.position = position;
  m.dead_reckoning = true;
  return m;
}
}  // namespace

TEST(CnaOptions, BoundedByTurnRate) {
  CnaConfig c = tankCna();
  c.num_headings = 7;
  c.max_turn_rate_rad_s = 0.05;
  const auto d = CnaPlanner(c).headingOptions();
  ASSERT_EQ(d.size(), 7u);
  EXPECT_NEAR(d.front(), -0.5, 1e-12);
  EXPECT_NEAR(d.back(), 0.5, 1e-12);
  EXPECT_NEAR(d[3], 0.0, 1e-12);
  for (double x : d) EXPECT_LE(std::abs(x), c.max_turn_rate_rad_s * c.period_s + 1e-12);
  c.num_headings = 1;
  EXPECT_EQ(CnaPlanner(c).headingOptions(), std::vector<double>{0.0});
}

TEST(CnaPenalties, EachFiresExactlyWhenItsConditionHolds) {
  const CnaConfig c = tankCna();
  const double C0 = 3.0;
  CnaPenalties f;
  EXPECT_DOUBLE_EQ(applyPenalties(C0, neutral(), c, &f), C0);
  EXPECT_FALSE(f.any());

  PenaltyInputs in = neutral();
  in.d_mate_min = 1.0;  // Eq. 7
  EXPECT_DOUBLE_EQ(applyPenalties(C0, in, c, &f), 2.0 * (C0 + 2.0 * (1.2 - 1.0)));
  EXPECT_TRUE(f.too_close);
  EXPECT_FALSE(f.too_far || f.standoff || f.comms || f.boundary);
  in.d_mate_min = 1.2;  // on the threshold: no penalty
  applyPenalties(C0, in, c, &f);
  EXPECT_FALSE(f.any());

  in = neutral();
  in.d_mate_max = 12.5;  // Eq. 8
  EXPECT_DOUBLE_EQ(applyPenalties(C0, in, c, &f), 2.0 * (C0 + 2.5));
  EXPECT_TRUE(f.too_far);
  EXPECT_FALSE(f.too_close || f.standoff || f.comms || f.boundary);
  in.d_mate_max = 10.0;
  applyPenalties(C0, in, c, &f);
  EXPECT_FALSE(f.any());

  in = neutral();
  in.d_target = 0.5;  // Eq. 9
  EXPECT_DOUBLE_EQ(applyPenalties(C0, in, c, &f), 2.0 * (C0 + 2.0 * (1.5 - 0.5)));
  EXPECT_TRUE(f.standoff);
  EXPECT_FALSE(f.too_close || f.too_far || f.comms || f.boundary);
  in.d_target = 1.5;
  applyPenalties(C0, in, c, &f);
  EXPECT_FALSE(f.any());

  in = neutral();
  in.d_ship = 15.0;  // Eq. 10 (> comms_range, see the notes)
  EXPECT_DOUBLE_EQ(applyPenalties(C0, in, c, &f), 2.0 * (C0 + 1.0));
  EXPECT_TRUE(f.comms);
  EXPECT_FALSE(f.too_close || f.too_far || f.standoff || f.boundary);
  in.d_ship = 13.9;  // inside comms range: the thesis's "< comms_range" would fire here
  applyPenalties(C0, in, c, &f);
  EXPECT_FALSE(f.any());

  in = neutral();
  in.boundary_excess = 0.25;  // tank wall (extension)
  EXPECT_DOUBLE_EQ(applyPenalties(C0, in, c, &f), 2.0 * (C0 + 0.5));
  EXPECT_TRUE(f.boundary);
  EXPECT_FALSE(f.too_close || f.too_far || f.standoff || f.comms);
}

TEST(CnaPenalties, CumulativeVersusThesisChain) {
  CnaConfig c = tankCna();
  c.cumulative_penalties = true;
  PenaltyInputs in = neutral();
  in.d_mate_min = 1.0;
  in.d_target = 0.5;
  CnaPenalties f;
  const double cum = applyPenalties(1.0, in, c, &f);
  EXPECT_TRUE(f.too_close && f.standoff);
  EXPECT_DOUBLE_EQ(cum, 2.0 * (2.0 * (1.0 + 0.4) + 2.0));
  c.cumulative_penalties = false;  // if / elseif: only Eq. 7 applies
  const double chain = applyPenalties(1.0, in, c, &f);
  EXPECT_TRUE(f.too_close);
  EXPECT_FALSE(f.standoff);
  EXPECT_DOUBLE_EQ(chain, 2.0 * (1.0 + 0.4));
}

TEST(EllipseModel, Equation4Limits) {
  ErrorModelParams p;
  p.tau_s = 10.0;
  p.alpha_m2_per_s = 0.01;
  p.range_sigma_m = 0.1;
  // gamma = 0: axes keep their directions and grow by alpha tau in variance.
  auto [er, et] = EllipseErrorModel::step(0.3, 1.0, 0.0, false, p);
  EXPECT_NEAR(er * er, 0.09 + 0.1, 1e-12);
  EXPECT_NEAR(et * et, 1.0 + 0.1, 1e-12);
  // gamma = 90 deg: the axes swap.
  std::tie(er, et) = EllipseErrorModel::step(0.3, 1.0, kPi / 2, false, p);
  EXPECT_NEAR(er * er, 1.0 + 0.1, 1e-9);
  EXPECT_NEAR(et * et, 0.09 + 0.1, 1e-9);
  // The tangential radius is the ellipse's radius in the new tangential direction.
  const double g = 0.4, e = 0.3, ep = 1.0;
  std::tie(er, et) = EllipseErrorModel::step(e, ep, g, false, p);
  const double ang = kPi / 2 + g;  // new tangential direction relative to the old radial axis
  const double r = 1.0 / std::sqrt(std::pow(std::cos(ang) / e, 2) + std::pow(std::sin(ang) / ep, 2));
  EXPECT_NEAR(et * et, r * r + 0.1, 1e-12);
  // A range fix bounds the radial component by the range sigma.
  std::tie(er, et) = EllipseErrorModel::step(0.3, 1.0, 0.0, true, p);
  EXPECT_LT(er, p.range_sigma_m);
  EXPECT_NEAR(et * et, 1.1, 1e-12);
}

TEST(EkfModel, RangeFixShrinksVarianceAlongTheLine) {
  ErrorModelParams p;
  p.alpha_m2_per_s = 0.0;
  p.range_sigma_m = 0.1;
  const Eigen::Matrix2d P0 = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d P = EkfErrorModel::step(P0, Vec2(0, 0), Vec2(3, 0), true, p);
  EXPECT_LT(P(0, 0), 0.01 + 1e-12);  // along the CNA -> mate line
  EXPECT_NEAR(P(1, 1), 1.0, 1e-12);  // across: unobserved
  // Agreement with the ellipse model when the bearing does not change.
  EllipseErrorModel el(p);
  EkfErrorModel ek(p);
  el.initialize(Vec2(0, 0), Vec2(3, 0));
  ek.initialize(Vec2(0, 0), Vec2(3, 0));
  EXPECT_NEAR(el.predictCost(Vec2(0, 0), Vec2(3, 0), true), ek.predictCost(Vec2(0, 0), Vec2(3, 0), true), 1e-12);
}

TEST(CnaPlanner, ChosenHeadingHasLeastCost) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-6.0, 6.0), a(-kPi, kPi);
  Environment tank;
  for (const bool hard : {false, true}) {
    for (const char* model : {"ellipse", "ekf"}) {
      CnaConfig c = tankCna();
      c.error_model = model;
      c.hard_constraints = hard;
      c.cumulative_penalties = true;
      CnaPlanner planner(c);
      for (int trial = 0; trial < 40; ++trial) {
        Pose2 usv;
        usv.position = Vec2(u(rng), u(rng)) * 0.8;
        usv.yaw_rad = a(rng);
        std::vector<CnaTeammate> mates(2);
        mates[0].name = "uav";
        mates[0].position = Vec3(u(rng), u(rng), 4.0);
        mates[1].name = "uuv";
        mates[1].position = Vec3(u(rng), u(rng), -1.2);
        mates[1].velocity = Vec3(0.1, -0.05, 0.0);
        mates[1].dead_reckoning = true;
        TargetRegion tr;
        tr.has_footprint = true;
        tr.footprint = Footprint::fromPose(Vec2(0.5, 0.4), 0.3, 2.4, 1.4);
        const auto opts = planner.evaluate(usv, mates, tr, tank);
        const HeadingOption& best = CnaPlanner::choose(opts);
        const bool any_feasible =
            std::any_of(opts.begin(), opts.end(), [](const HeadingOption& o) { return o.feasible; });
        for (const auto& o : opts) {
          if (!any_feasible || !o.feasible) continue;  // least cost among the feasible ones
          EXPECT_LE(best.cost, o.cost + 1e-12);
        }
        if (any_feasible) {
          EXPECT_TRUE(best.feasible);
        } else {
          for (const auto& o : opts) EXPECT_LE(best.violation_m, o.violation_m + 1e-9);
        }
        for (const auto& o : opts) {
          EXPECT_GE(o.cost, o.error_cost - 1e-12);     // penalties never reduce the cost
          EXPECT_EQ(o.fired.any(), o.violated.any());  // cumulative mode
        }
        planner.commit(best.position, mates, {false, true});
      }
    }
  }
}

TEST(CnaPlanner, TurnsToObserveTheTangentialError) {
  // Far from every constraint, with a large tangential error: a heading that changes the
  // bearing to the UUV beats going straight (Eq. 4 rotates the error into the range axis).
  CnaConfig c = tankCna();
  c.initial_error_m = 1.0;
  c.alpha_m2_per_s = 0.0;
  c.hard_constraints = false;
  c.comms_range_m = 1e6;
  c.max_dist_m = 1e6;
  CnaPlanner planner(c);
  const Environment sea = unboundedSea();
  std::vector<CnaTeammate> mates = {deadReckoningUuv(Vec3(10.0, 0.0, -1.0))};
  TargetRegion far;
  far.centre = Vec2(100.0, 100.0);
  Pose2 usv;  // heading straight at the UUV: delta = 0 keeps the bearing
  usv.yaw_rad = 0.0;
  // First fix the radial error with range updates along the same bearing.
  for (int k = 0; k < 5; ++k) planner.commit(Vec2(0, 0), mates, {true});
  const auto opts = planner.evaluate(usv, mates, far, sea);
  const HeadingOption& best = CnaPlanner::choose(opts);
  EXPECT_GT(std::abs(best.delta_rad), 0.1);
  const auto straight =
      std::find_if(opts.begin(), opts.end(), [](const HeadingOption& o) { return std::abs(o.delta_rad) < 1e-9; });
  ASSERT_NE(straight, opts.end());
  EXPECT_LT(best.cost, straight->cost);
}

TEST(CnaPlanner, HardConstraintsKeepStandoffAndWall) {
  CnaConfig c = tankCna();  // the "constrained" variant
  c.hard_constraints = true;
  c.lookahead = true;
  CnaPlanner planner(c);
  Environment tank;
  TargetRegion tr;
  tr.has_footprint = true;
  tr.footprint = Footprint::fromPose(Vec2(0.0, 0.0), 0.0, 2.4, 1.4);
  std::vector<CnaTeammate> mates(1);
  mates[0].name = "uuv";
  mates[0].position = Vec3(0.0, 0.0, -1.2);  // under the target: the error model pulls the USV in
  mates[0].dead_reckoning = true;
  Pose2 usv;
  usv.position = Vec2(-3.5, 0.0);
  usv.yaw_rad = 0.0;  // heading for the target
  for (int step = 0; step < 60; ++step) {
    const HeadingOption best = planner.plan(usv, mates, tr, tank);
    ASSERT_TRUE(best.feasible) << "step " << step;
    for (int k = 1; k <= 10; ++k) {
      const Vec2 p = usv.position + (best.position - usv.position) * (k / 10.0);
      EXPECT_GE(tr.distance(p), c.min_standoff_m - 1e-9);
      EXPECT_LE(tank.excess(p), 1e-9);
    }
    planner.commit(best.position, mates, {true});
    usv.position = best.position;
    usv.yaw_rad = best.heading_rad;
  }
}

TEST(CnaConfig, BadValuesRejected) {
  CnaConfig c = tankCna();
  c.num_headings = 0;
  EXPECT_THROW(CnaPlanner{c}, std::invalid_argument);
  c = tankCna();
  c.error_model = "kalman?";
  EXPECT_THROW(CnaPlanner{c}, std::invalid_argument);
  c = tankCna();
  c.max_dist_m = 1.0;  // below min_dist
  EXPECT_THROW(CnaPlanner{c}, std::invalid_argument);
}

TEST(CnaPlanner, RateLimitedTurnMatchesIntegration) {
  CnaConfig c = tankCna();
  c.vehicle_turn_rate_rad_s = 0.3;
  const CnaPlanner planner(c);
  for (const double target : {1.2, -1.5, 0.05, 3.0}) {
    Vec2 p(1.0, 2.0);
    double yaw = 0.4;
    const double dt = 1e-4;
    for (double t = 0.0; t < 10.0 - 1e-12; t += dt) {
      const double err = wrapAngle(target - yaw);
      const double step = std::clamp(err, -0.3 * dt, 0.3 * dt);
      const double ym = yaw + 0.5 * step;
      p += dt * c.speed_mps * Vec2(std::cos(ym), std::sin(ym));
      yaw += step;
    }
    EXPECT_LT((planner.propagate(Vec2(1.0, 2.0), 0.4, target, 10.0) - p).norm(), 1e-4) << target;
  }
  // Instant turn (Eq. 1) when the rate is 0.
  c.vehicle_turn_rate_rad_s = 0.0;
  const Vec2 q = CnaPlanner(c).propagate(Vec2(0, 0), 0.0, kPi / 2, 10.0);
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.y(), 2.0, 1e-12);
}

TEST(CnaModelComparison, SeededAndConsistent) {
  CnaConfig c = tankCna();
  c.acoustic_range_m = 100.0;
  const ModelComparison a = compareErrorModels(c, 300, 4), b = compareErrorModels(c, 300, 4);
  EXPECT_EQ(a.agreement, b.agreement);
  EXPECT_EQ(a.mean_regret_m2, b.mean_regret_m2);
  EXPECT_EQ(a.scenarios, 300);
  EXPECT_GE(a.mean_regret_m2, 0.0);  // regret is measured against the EKF optimum
  EXPECT_GE(a.agreement, 0.0);
  EXPECT_LE(a.agreement, 1.0);
  EXPECT_GT(a.mean_rel_diff, 0.0);  // the two models do predict different variances
}

TEST(CnaConfigDefaults, ThesisAlgorithmOneIsTheDefault) {
  const CnaConfig c;
  EXPECT_FALSE(c.cumulative_penalties);  // Eqs. 7-10 as the thesis's if/elseif chain
  EXPECT_FALSE(c.hard_constraints);      // soft penalties only
  EXPECT_FALSE(c.lookahead);
  EXPECT_EQ(c.planner, "greedy");
  EXPECT_EQ(c.error_model, "ellipse");
}

TEST(CnaConfigDefaults, SoftPenaltiesLetTheErrorTermDecide) {
  // No penalty fires: the least error cost wins among all options (none is dropped).
  CnaConfig c = tankCna();
  c.max_dist_m = 1e6;
  c.comms_range_m = 1e6;
  CnaPlanner planner(c);
  const Environment sea = unboundedSea();
  std::vector<CnaTeammate> mates = {deadReckoningUuv(Vec3(6.0, 2.0, -1.0))};
  Pose2 usv;
  usv.yaw_rad = 0.3;
  const auto opts = planner.evaluate(usv, mates, TargetRegion{}, sea);
  const auto& best = CnaPlanner::choose(opts);
  for (const auto& o : opts) {
    EXPECT_TRUE(o.feasible);
    EXPECT_DOUBLE_EQ(o.cost, o.error_cost);
    EXPECT_LE(best.error_cost, o.error_cost + 1e-12);
  }
}

TEST(CnaShadowModel, ComparesEllipseAndEkfOnTheSameSituation) {
  CnaConfig c = tankCna();
  c.max_dist_m = 1e6;
  c.comms_range_m = 1e6;
  c.initial_error_m = 1.0;
  CnaPlanner planner(c);
  Environment sea;
  sea.bounded = false;
  std::vector<CnaTeammate> mates(1);
  mates[0].name = "uuv";
  mates[0].dead_reckoning = true;
  Pose2 usv;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  int differ = 0;
  for (int k = 0; k < 60; ++k) {
    mates[0].position = Vec3(u(rng), u(rng), -1.0);
    const auto opts = planner.evaluate(usv, mates, TargetRegion{}, sea);
    const ModelDisagreement d = planner.compareModels(opts);
    const auto& a = CnaPlanner::choose(opts);
    const auto& b = CnaPlanner::chooseShadow(opts);
    EXPECT_EQ(d.differ, &a != &b);
    for (const auto& o : opts) EXPECT_LE(b.shadow_cost, o.shadow_cost + 1e-12);
    EXPECT_GE(d.regret_m2, -1e-9);  // the EKF's own pick is never worse under the EKF cost
    EXPECT_GE(d.correlation, 0.0);
    EXPECT_LE(d.correlation, 1.0 + 1e-12);
    differ += d.differ;
    planner.commit(a.position, mates, {k % 2 == 0});
    usv.position = a.position;
    usv.yaw_rad = a.heading_rad;
  }
  EXPECT_GT(differ, 0);  // the models do rank differently once the error is correlated
}

TEST(CnaHorizon, StaysWithinAcousticRangeOfADepartingUuv) {
  // The UUV's planned route leaves eastwards beyond the acoustic range of a USV that idles
  // west: the horizon planner heads east (keeps the fixes coming), and its cost is the least.
  CnaConfig c = tankCna();
  c.planner = "horizon";
  c.error_model = "ekf";
  c.speed_mps = 1.0;
  c.acoustic_range_m = 40.0;
  c.max_dist_m = 1e6;
  c.comms_range_m = 1e6;
  c.alpha_m2_per_s = 0.1;
  c.horizon_steps = 6;
  CnaPlanner planner(c);
  Environment sea;
  sea.bounded = false;
  std::vector<CnaTeammate> mates(1);
  mates[0].name = "uuv";
  mates[0].dead_reckoning = true;
  mates[0].position = Vec3(30.0, 0.0, -2.0);
  mates[0].route = {Vec3(200.0, 0.0, -2.0)};
  mates[0].route_speed_mps = 0.3;  // slower than the USV: it can stay in range by turning back
  EXPECT_NEAR(mates[0].predict(10.0).x(), 33.0, 1e-9);
  EXPECT_NEAR(mates[0].predict(1000.0).x(), 200.0, 1e-9);  // waits at the route's end
  // Going on west loses the UUV after one step; any first turn of 90 deg keeps it in range.
  Pose2 usv;
  usv.yaw_rad = kPi;  // pointing west, away from the UUV
  std::vector<HeadingOption> opts;
  const HeadingOption best = planner.planHorizon(usv, mates, TargetRegion{}, sea, &opts);
  ASSERT_EQ(opts.size(), 9u);
  for (const auto& o : opts) EXPECT_LE(best.cost, o.cost + 1e-12);
  EXPECT_GT(std::abs(best.delta_rad), 1.0);  // turns hard towards the UUV
}

TEST(CnaConfigValidate, RejectsBadPlannerSettings) {
  CnaConfig c;
  c.planner = "oracle";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = CnaConfig();
  c.horizon_steps = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = CnaConfig();
  c.fix_probability = std::nan("");
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

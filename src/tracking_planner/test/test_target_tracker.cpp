// TargetTracker in ranges mode: two-range cycles (the pair's two ring intersections, mirror
// images about the line through its sources) initialise and re-initialise the cloud.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <vector>

#include "tracking_planner/world_acoustics.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/trial_config.h"

using namespace tracking_planner;
using Eigen::Vector2d;

namespace {

/** One ping cycle: every source pings at t_ping; a range (or a miss) per source. */
struct Ping {
  Vector2d source;
  bool detected;
  double range_m;
};

void addCycle(TargetTracker& tr, int cycle, double t_ping, const std::vector<Ping>& pings) {
  for (std::size_t i = 0; i < pings.size(); ++i) {
    RangeReport r;
    r.cycle = cycle;
    r.source = static_cast<int>(i);
    r.source_position = pings[i].source;
    r.ping_time_s = t_ping;
    r.reply_time_s = t_ping + 2.0;
    r.delivered_time_s = t_ping + 4.0;
    r.detected = pings[i].detected;
    r.range_m = pings[i].detected ? pings[i].range_m : 0.0;
    r.sigma_m = 1.0;
    tr.addReport(r);
  }
  tr.advanceTo(t_ping + 5.0);
}

std::size_t particlesNear(const ParticleFilter& f, const Vector2d& p, double radius_m) {
  std::size_t n = 0;
  for (const auto& q : f.particles()) n += (q - p).norm() < radius_m;
  return n;
}

class RangesTracker : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    set_ = new TrialSet(loadTrials(defaultConfigDir() + "/trials.yaml"));
    det_ = makeInformationOptimalDetectionModel(4, 0.5);
  }
  static void TearDownTestSuite() { delete set_; }
  /** Trial `id`'s tracker in ranges mode with the detection model, and its sensor model. */
  static TrackerConfig rangesConfig(int id) {
    TrackerConfig c = set_->byId(id).forSolution(Solution::kUuv).tracker;
    c.mode = MeasurementMode::kRangeLikelihood;
    c.use_sensor_model = true;
    return c;
  }
  static std::unique_ptr<AcousticChannel> channel(int id) {
    const TrackingMissionConfig m = set_->byId(id).forSolution(Solution::kUuv);
    return std::make_unique<AcousticChannel>(m.acoustics, m.channel, det_);
  }
  static TrialSet* set_;
  static std::shared_ptr<const DetectionModel> det_;
};
TrialSet* RangesTracker::set_ = nullptr;
std::shared_ptr<const DetectionModel> RangesTracker::det_;

}  // namespace

TEST(RingIntersections, MirrorPairWithTheTwoRangeCovariance) {
  const Vector2d a(0, 0), b(0, 2000), t(300, 800);
  const auto res = ringIntersections(a, (t - a).norm(), b, (t - b).norm());
  ASSERT_EQ(res.size(), 2u);
  // One is the target, the other its mirror image about the line through a and b (x = 0).
  const Vector2d m(-300, 800);
  const bool first_is_t = (res[0].position - t).norm() < 1e-6;
  EXPECT_NEAR((res[first_is_t ? 0 : 1].position - t).norm(), 0.0, 1e-6);
  EXPECT_NEAR((res[first_is_t ? 1 : 0].position - m).norm(), 0.0, 1e-6);
  for (const auto& r : res) {
    EXPECT_TRUE(r.ok());
    // sigma^2 (J^T J)^-1 (sigma = 1 m) of the two lines of sight: det (J^T J) = sin^2 of the
    // angle between them, trace (J^T J) = 2, so GDOP^2 = trace of the inverse = 2 / sin^2.
    const Vector2d ua = (r.position - a).normalized(), ub = (r.position - b).normalized();
    const double s = ua.x() * ub.y() - ua.y() * ub.x();
    EXPECT_NEAR(r.covariance.determinant() * s * s, 1.0, 1e-9);
    EXPECT_NEAR(r.gdop * r.gdop * s * s, 2.0, 1e-9);
  }
  // Rings that do not meet, coincident anchors, near-tangent rings (target on the baseline).
  EXPECT_TRUE(ringIntersections(a, 500.0, b, 500.0).empty());
  EXPECT_TRUE(ringIntersections(a, 500.0, a, 500.0).empty());
  EXPECT_TRUE(ringIntersections(a, 1000.0, b, 1000.0 + 1e-7).empty());
  EXPECT_THROW(ringIntersections(a, -1.0, b, 100.0), std::invalid_argument);
  EXPECT_THROW(ringIntersections(Vector2d(NAN, 0), 1.0, b, 100.0), std::invalid_argument);
}

TEST(ParticleFilterMixture, AllotsParticlesByWeightAndRejectsBadInput) {
  ParticleFilterConfig cfg;
  ParticleFilter pf(cfg, 7);
  const std::vector<Vector2d> means{{0, 0}, {1000, 0}};
  pf.reinitializeMixture(means, {3.0, 1.0}, 10.0, 5.0);
  EXPECT_EQ(particlesNear(pf, means[0], 60.0), 750u);
  EXPECT_EQ(particlesNear(pf, means[1], 60.0), 250u);
  EXPECT_DOUBLE_EQ(pf.time(), 5.0);
  EXPECT_NEAR(pf.effectiveSampleSize(), 1000.0, 1e-6);
  EXPECT_THROW(pf.reinitializeMixture({}, {}, 10.0, 5.0), std::invalid_argument);
  EXPECT_THROW(pf.reinitializeMixture(means, {1.0}, 10.0, 5.0), std::invalid_argument);
  EXPECT_THROW(pf.reinitializeMixture(means, {1.0, -1.0}, 10.0, 5.0), std::invalid_argument);
  EXPECT_THROW(pf.reinitializeMixture(means, {0.0, 0.0}, 10.0, 5.0), std::invalid_argument);
  EXPECT_THROW(pf.reinitializeMixture(means, {1.0, 1.0}, 0.0, 5.0), std::invalid_argument);
  EXPECT_THROW(pf.reinitializeMixture({Vector2d(NAN, 0), means[1]}, {1.0, 1.0}, 10.0, 5.0), std::invalid_argument);
}

TEST(TargetTrackerPairs, BothMirrorSolutionsKeptWhenThePriorCannotChoose) {
  // Sources on x = 0, the prior centred on that line: the target (300, 1000) and its mirror
  // (-300, 1000) are equally likely, and the first two-range cycle must keep both.
  TrackerConfig c;
  c.mode = MeasurementMode::kRangeLikelihood;
  c.use_sensor_model = false;
  c.expected_reports = 2;
  c.prior_position = Vector2d(0, 1000);
  TargetTracker tr(c, 3);
  const Vector2d s1(0, 0), s2(0, 2000), t(300, 1000);
  addCycle(tr, 0, 1.0, {{s1, true, (t - s1).norm()}, {s2, true, (t - s2).norm()}});
  EXPECT_EQ(tr.stats().reinits, 0);  // a lone pair awaits the next cycle's confirmation
  EXPECT_LT((tr.state().position - c.prior_position).norm(), 30.0);
  addCycle(tr, 1, 11.0, {{s1, true, (t - s1).norm()}, {s2, true, (t - s2).norm()}});
  EXPECT_EQ(tr.stats().reinits, 1);
  EXPECT_EQ(tr.stats().pair_reinits, 1);
  const std::size_t at_t = particlesNear(tr.filter(), t, 60.0);
  const std::size_t at_mirror = particlesNear(tr.filter(), Vector2d(-300, 1000), 60.0);
  EXPECT_EQ(at_t + at_mirror, 1000u);
  EXPECT_GT(at_t, 400u);
  EXPECT_GT(at_mirror, 400u);
}

TEST_F(RangesTracker, FirstCyclesWithTwoRangesStartOnTheirIntersection) {
  // Trial 1's first cycle as it happened on seeds 5 and 8: UUVs 1 and 2 (both on x ~ 702 m)
  // hear the target at (6, 1001), UUV 3 misses. The two rings (1 m wide) cross inside the
  // 300 m prior, where 1000 prior particles are too sparse to find them: updating the prior
  // cloud put the estimate ~560 m off on some seeds. The estimate must stay at the prior and
  // the next such cycle start the cloud on the pair's intersection near the prior (its mirror
  // (1398, 1001) lies 4.7 prior sigma off and UUV 3's misses speak against it), whatever the
  // tracker's seed.
  const auto ch = channel(1);
  const Vector2d s1(702.374, 702.418), s2(702.374, 2697.582), s3(2002.374, 1997.582);
  const Vector2d v(1.016, 0.161);  // 2 kn at 9 deg (T1)
  auto truth = [&](double t) -> Vector2d { return Vector2d(0, 1000) + v * t; };
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    TargetTracker tr(rangesConfig(1), seed);
    tr.setSensorModel(ch.get());
    for (int k = 0; k < 2; ++k) {
      const double tp = 6.0 + 10.0 * k;
      const Vector2d t = truth(tp);
      addCycle(tr, k, tp, {{s1, true, (t - s1).norm() + 0.9}, {s2, true, (t - s2).norm() - 0.4}, {s3, false, 0.0}});
      // cycle 0: the prior's sample mean (1000 draws of sigma 300 m: ~10 m per axis)
      EXPECT_LT((tr.state().position - truth(tp + 5.0)).norm(), k == 0 ? 60.0 : 15.0)
          << "seed " << seed << " cycle " << k;
    }
    EXPECT_EQ(tr.stats().pair_reinits, 1) << "seed " << seed;
    EXPECT_LT((tr.state().position - truth(21.0)).norm(), 15.0) << "seed " << seed;
    EXPECT_EQ(particlesNear(tr.filter(), Vector2d(1398, 1001), 200.0), 0u) << "seed " << seed;
  }
}

TEST_F(RangesTracker, LostCloudRecoversOnConfirmedPairsAndFalseAlarmsDoNotMoveIt) {
  // Configuration 2 (beacons 1 and 2 on x = 1500 m, beacon 3 6 km off and mostly deaf): a
  // cloud sitting on beacon 1's ring ~250 m from the target (where a sparse first update
  // left it on most seeds) cannot reach the rings' intersection by the likelihood alone, as
  // every far particle explains beacon 2's range as a false alarm.
  const auto ch = channel(20);
  const Vector2d b1(1500, 700), b2(1500, 2700), b3(5700, 3000);
  const Vector2d v(1.0, 0.15);
  auto truth = [&](double t) -> Vector2d { return Vector2d(50, 1008) + v * t; };
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    TargetTracker tr(rangesConfig(20), seed);
    tr.setSensorModel(ch.get());
    // A first fix at the wrong place on beacon 1's ring: (10, 760) lies 1452 m from b1.
    const Vector2d wrong(10, 760);
    addCycle(tr, 0, 1.0,
             {{b1, true, (wrong - b1).norm()}, {b2, true, (wrong - b2).norm()}, {b3, true, (wrong - b3).norm()}});
    ASSERT_LT((tr.state().position - wrong).norm(), 15.0);
    int k = 1;
    // Two cycles with a false alarm from beacon 2 do not move the cloud onto their candidates
    // (hundreds of metres off; the cloud explains beacon 1's ring and drifts along it at the
    // unknown-velocity jitter only).
    for (double fa : {1234.5, 2500.0}) {
      const double tp = 1.0 + 10.0 * k;
      addCycle(tr, k++, tp, {{b1, true, (wrong - b1).norm()}, {b2, true, fa}, {b3, false, 0.0}});
      EXPECT_LT((tr.state().position - wrong).norm(), 100.0) << "seed " << seed;
      EXPECT_EQ(tr.stats().pair_reinits, 0) << "seed " << seed;
    }
    // Now the target's two rings, cycle after cycle: after three chained far cycles the cloud
    // is re-drawn on their intersection (the mirror, x ~ 2950 m, is 3 km from the cloud).
    for (; k < 12; ++k) {
      const double tp = 1.0 + 10.0 * k;
      const Vector2d p = truth(tp);
      addCycle(tr, k, tp, {{b1, true, (p - b1).norm()}, {b2, true, (p - b2).norm()}, {b3, false, 0.0}});
    }
    EXPECT_LT((tr.state().position - truth(1.0 + 10.0 * 11)).norm(), 20.0) << "seed " << seed;
    EXPECT_GE(tr.stats().pair_reinits, 1) << "seed " << seed;
  }
}

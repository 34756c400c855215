// TrackingLead: report validation and the ping window, cycle timeouts, stall fault, plan
// validation, seeding.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Dense>
#include <limits>

#include "tracking_planner/planners.h"
#include "tracking_planner/target_tracker.h"
#include "tracking_planner/tracking_lead.h"
#include "tracking_planner/trial_config.h"

using namespace tracking_planner;
using Eigen::Vector2d;

namespace {

TrialSet* g_set = nullptr;

class Lead : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { g_set = new TrialSet(loadTrials(defaultConfigDir() + "/trials.yaml")); }
  static void TearDownTestSuite() { delete g_set; }
  /** Trial 0, LBL (fixed beacons, trilateration). */
  static TrackingMissionConfig config() { return g_set->byId(0).forSolution(Solution::kLbl); }
};

const Vector2d kTarget(2500.0, 1500.0);

/** The exact ranges to kTarget of a ping at t_ping from the first n sensors, delivered 5 s later. */
std::vector<RangeReport> cycle(const TrackingMissionConfig& c, double t_ping, std::size_t n = 3) {
  std::vector<RangeReport> out;
  for (std::size_t i = 0; i < std::min(n, c.sensor_positions.size()); ++i) {
    RangeReport r;
    r.source = static_cast<int>(i);
    r.source_position = c.sensor_positions[i];
    r.ping_time_s = t_ping;
    r.reply_time_s = t_ping + 4.0;
    r.delivered_time_s = t_ping + 5.0;
    r.detected = true;
    r.range_m = (kTarget - c.sensor_positions[i]).norm();
    r.sigma_m = c.channel.range_sigma_m;
    out.push_back(r);
  }
  return out;
}

/** Ping cycles every 10 s from t0 (inclusive) to t1 (exclusive), each delivered 5 s after its ping. */
void feed(TrackingLead& lead, const TrackingMissionConfig& c, double t0, double t1) {
  for (double t = t0; t < t1 - 1e-9; t += 10.0) {
    for (const auto& r : cycle(c, t)) EXPECT_EQ(lead.addReport(r, t + 5.0), ReportVerdict::kAccepted);
    lead.advanceTo(t + 10.0);
  }
}

RangeReport forged(const TrackingMissionConfig& c, double ping_time_s) {
  RangeReport r = cycle(c, 0.0).front();
  r.ping_time_s = ping_time_s;
  r.reply_time_s = ping_time_s + 4.0;
  r.delivered_time_s = ping_time_s + 5.0;
  return r;
}

}  // namespace

TEST_F(Lead, FixesFromCompleteCycles) {
  const TrackingMissionConfig c = config();
  TrackingLead lead(c, 1);
  feed(lead, c, 1.0, 201.0);
  EXPECT_EQ(lead.tracker().stats().cycles, 20);
  EXPECT_EQ(lead.fixes(), 20);
  EXPECT_LT((lead.tracker().state().position - kTarget).norm(), 10.0);
  EXPECT_EQ(lead.counters().rejected, 0);
  EXPECT_TRUE(lead.fault().empty());
}

TEST_F(Lead, FarFuturePingIsRejectedCountedAndTrackingGoesOn) {
  const TrackingMissionConfig c = config();
  TrackingLead lead(c, 1);
  feed(lead, c, 1.0, 101.0);
  const int fixes_before = lead.fixes();
  EXPECT_EQ(lead.addReport(forged(c, 2e9), lead.time()), ReportVerdict::kOutOfWindow);
  EXPECT_EQ(lead.addReport(forged(c, lead.time() - 1000.0), lead.time()), ReportVerdict::kOutOfWindow);
  EXPECT_EQ(lead.counters().rejected, 2);
  EXPECT_EQ(lead.counters().out_of_window, 2);
  feed(lead, c, 101.0, 301.0);
  EXPECT_EQ(lead.fixes(), fixes_before + 20);
  EXPECT_TRUE(lead.fault().empty());
}

TEST_F(Lead, WithoutTheWindowTheSameReportFreezesTheTracker) {
  // The failure the window prevents: the tracker fuses cycles in ping order, and a cycle
  // pinged at 2e9 s never times out on the mission clock.
  const TrackingMissionConfig c = config();
  TargetTracker tracker(c.tracker, 1);
  RangeReport f = forged(c, 2e9);
  f.cycle = 5;
  tracker.addReport(f);
  int index = 6;
  for (double t = 101.0; t < 301.0; t += 10.0, ++index) {
    for (auto r : cycle(c, t)) {
      r.cycle = index;
      tracker.addReport(r);
    }
    tracker.advanceTo(t + 10.0);
  }
  EXPECT_EQ(tracker.stats().fixes, 0);
  EXPECT_EQ(tracker.stats().cycles, 0);
}

TEST_F(Lead, ForgedDeliveryStampCannotPostponeFusion) {
  const TrackingMissionConfig c = config();
  TrackingLead lead(c, 1);
  lead.advanceTo(6.0);
  auto reps = cycle(c, 1.0);
  reps[1].delivered_time_s = 1e12;  // clamped to the time of receipt
  for (const auto& r : reps) EXPECT_EQ(lead.addReport(r, 6.0), ReportVerdict::kAccepted);
  lead.advanceTo(7.0);
  EXPECT_EQ(lead.fixes(), 1);
}

TEST_F(Lead, IncompleteCycleTimesOutOnTheMissionClock) {
  const TrackingMissionConfig c = config();
  TrackingLead lead(c, 1);
  for (const auto& r : cycle(c, 1.0, 1)) lead.addReport(r, 6.0);
  lead.advanceTo(1.0 + c.tracker.cycle_timeout_s - 0.5);
  EXPECT_EQ(lead.tracker().stats().cycles, 0);
  lead.advanceTo(1.0 + c.tracker.cycle_timeout_s + 0.5);
  EXPECT_EQ(lead.tracker().stats().cycles, 1);
  // A cycle pinged at the edge of the future margin still times out a cycle timeout later.
  lead.addReport(forged(c, lead.time() + 0.9), lead.time());
  lead.advanceTo(lead.time() + 0.9 + c.tracker.cycle_timeout_s + 0.1);
  EXPECT_EQ(lead.tracker().stats().cycles, 2);
}

TEST_F(Lead, BadReportsAreCountedNotThrown) {
  const TrackingMissionConfig c = config();
  TrackingLead lead(c, 1);
  lead.advanceTo(20.0);
  RangeReport r = cycle(c, 15.0).front();
  RangeReport nan_pos = r;
  nan_pos.source_position.x() = std::numeric_limits<double>::quiet_NaN();
  RangeReport neg = r;
  neg.range_m = -5.0;
  RangeReport unknown = r;
  unknown.source = 7;
  RangeReport early = r;
  early.ping_time_s = -3.0;
  EXPECT_EQ(lead.addReport(nan_pos, 20.0), ReportVerdict::kInvalid);
  EXPECT_EQ(lead.addReport(neg, 20.0), ReportVerdict::kInvalid);
  EXPECT_EQ(lead.addReport(unknown, 20.0), ReportVerdict::kUnknownSource);
  EXPECT_EQ(lead.addReport(early, 20.0), ReportVerdict::kBeforeStart);
  EXPECT_EQ(lead.counters().rejected, 3);
  EXPECT_EQ(lead.counters().before_start, 1);
  EXPECT_EQ(lead.counters().accepted, 0);
}

// The tracker itself (used without the lead, e.g. by the fuzz harness) refuses a detection
// with a negative range when it is reported, not later inside trilateration.
TEST_F(Lead, TrackerRejectsANegativeRangeOnArrival) {
  const TrackingMissionConfig c = config();
  TargetTracker tracker(c.tracker, 1);
  tracker.reset(0.0);
  RangeReport r = cycle(c, 15.0).front();
  r.detected = true;
  r.range_m = -1.0;
  EXPECT_THROW(tracker.addReport(r), std::invalid_argument);
  r.detected = false;  // a missed reply carries no range: nothing to check
  EXPECT_NO_THROW(tracker.addReport(r));
}

TEST_F(Lead, NoCycleForTheStallTimeoutIsANamedFault) {
  const TrackingMissionConfig c = config();
  LeadOptions o;
  o.stall_timeout_s = 100.0;
  TrackingLead lead(c, 1, nullptr, nullptr, o);
  feed(lead, c, 1.0, 51.0);
  lead.advanceTo(140.0);
  EXPECT_TRUE(lead.fault().empty()) << lead.fault();
  lead.advanceTo(160.0);  // last cycle completed at 46 s
  EXPECT_NE(lead.fault().find("no ping cycle completed"), std::string::npos) << lead.fault();
  o.stall_timeout_s = -1.0;
  EXPECT_THROW(TrackingLead(c, 1, nullptr, nullptr, o), std::invalid_argument);
}

namespace {
/** A planner that returns a fixed (possibly malformed) plan. */
class FixedPlanner : public TrackingPlanner {
 public:
  explicit FixedPlanner(TeamPlan p) : p_(std::move(p)) {}
  std::string name() const override { return "fixed"; }
  std::optional<TeamPlan> plan(const TeamPlanRequest&) override { return p_; }
  TeamPlan p_;
};
}  // namespace

TEST_F(Lead, MalformedPlansAreRefused) {
  TrackingMissionConfig c = g_set->byId(1).forSolution(Solution::kUuv);
  const std::vector<double> headings(3, 0.0);
  TeamPlan two;
  two.waypoints = {{Vector2d(0, 0)}, {Vector2d(1, 1)}};
  TrackingLead a(c, 1, std::make_shared<FixedPlanner>(two));
  EXPECT_THROW(a.plan(c.sensor_positions, headings), std::invalid_argument);
  TeamPlan nan = two;
  nan.waypoints.push_back({Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0)});
  TrackingLead b(c, 1, std::make_shared<FixedPlanner>(nan));
  EXPECT_THROW(b.plan(c.sensor_positions, headings), std::invalid_argument);
  EXPECT_EQ(b.counters().rejected_plans, 1);
  EXPECT_EQ(b.counters().rejected, 1);
  TeamPlan ok = two;
  ok.waypoints.push_back({Vector2d(5, 5)});
  TrackingLead d(c, 1, std::make_shared<FixedPlanner>(ok));
  EXPECT_TRUE(d.planDue());
  const auto p = d.plan(c.sensor_positions, headings);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->waypoints.size(), 3u);
  EXPECT_FALSE(d.planDue());
  EXPECT_EQ(d.counters().plans, 1);
  EXPECT_THROW(d.plan({Vector2d(0, 0)}, {0.0}), std::invalid_argument);
}

TEST_F(Lead, SeedStreamsAreDistinctAndStable) {
  EXPECT_NE(deriveSeed(1, SeedStream::kChannel), deriveSeed(1, SeedStream::kTracker));
  EXPECT_NE(deriveSeed(1, SeedStream::kChannel), deriveSeed(2, SeedStream::kChannel));
  EXPECT_EQ(deriveSeed(7, SeedStream::kPlannerRng), deriveSeed(7, SeedStream::kPlannerRng));
}

// The world's acoustics with the project's detection model: the information-optimal operating
// point, and the survey's CNA range channel (ideal and acoustic: sonar equation + ROC) on it.
#include <gtest/gtest.h>

#include <cmath>

#include <stdexcept>

#include "tracking_planner/world_acoustics.h"
#include "vehicle_sims/survey_range_channel.h"

using tracking_planner::DetectionOperatingPoint;
using tracking_planner::makeInformationOptimalDetectionModel;
using vehicle_sims::SurveyRangeChannel;
using vehicle_sims::SurveyRangeChannelConfig;

TEST(DetectionModel, OperatingPointFromInformationMeasure) {
  auto m = makeInformationOptimalDetectionModel(4, 0.5);
  // Thesis notes (chapter 4): SNR 3 (linear) -> P_F* = 0.0709.
  const DetectionOperatingPoint p3 = m->operatingPoint(10.0 * std::log10(3.0));
  EXPECT_NEAR(p3.p_f, 0.0709, 0.003);
  EXPECT_GT(p3.p_d, p3.p_f);
  // P_D increases with SNR, and tends to 1 at high SNR.
  double prev = 0.0;
  for (double db = -20.0; db <= 40.0; db += 1.0) {
    const DetectionOperatingPoint p = m->operatingPoint(db);
    EXPECT_GE(p.p_d, prev - 1e-6) << db;
    EXPECT_GE(p.p_d, p.p_f - 1e-9);
    prev = p.p_d;
  }
  EXPECT_GT(m->operatingPoint(30.0).p_d, 0.99);
  EXPECT_THROW(makeInformationOptimalDetectionModel(4, 1.5), std::invalid_argument);
}

TEST(SurveyRangeChannel, IdealDeliversWithinRangeAtOnce) {
  SurveyRangeChannelConfig c;
  c.acoustic_range_m = 50.0;
  c.range_sigma_m = 0.1;
  SurveyRangeChannel ch(c, 4), same(c, 4);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d s(0, 0, 0), r(k, 0, -1);
    const auto d = ch.ping(10.0 * k, s, r);
    const auto e = same.ping(10.0 * k, s, r);
    ASSERT_EQ(d.has_value(), r.norm() <= 50.0);
    ASSERT_EQ(e.has_value(), d.has_value());
    if (!d) continue;
    EXPECT_EQ(d->range_m, e->range_m);  // same seed, same noise
    EXPECT_DOUBLE_EQ(d->deliver_time_s, 10.0 * k);
    EXPECT_NEAR(d->range_m, r.norm(), 6 * c.range_sigma_m);
  }
}

TEST(SurveyRangeChannel, AcousticDropsAndDelays) {
  SurveyRangeChannelConfig c;
  c.model = "acoustic";
  c.acoustic_range_m = 1000.0;
  c.modem_latency_s = 1.0;
  c.acoustics.power_w = 0.001;
  c.acoustics.noise_level_db = 85.0;
  EXPECT_THROW(SurveyRangeChannel(c, 9), std::invalid_argument);  // "acoustic" needs a detection model
  SurveyRangeChannel ch(c, 9, makeInformationOptimalDetectionModel());
  double prev = 1.0;
  for (double r = 10.0; r <= 1000.0; r += 10.0) {  // monotone in range
    const double p = ch.deliveryProbability(r);
    EXPECT_LE(p, prev + 1e-12) << r;
    prev = p;
  }
  EXPECT_EQ(ch.deliveryProbability(1001.0), 0.0);
  // Pick a range where delivery is uncertain and check the empirical rate and the delay.
  double r = 10.0;
  while (r < 1000.0 && ch.deliveryProbability(r) > 0.6) r += 1.0;
  const double p = ch.deliveryProbability(r);
  ASSERT_GT(p, 0.05) << "no uncertain range in (10, 1000) m";
  int got = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const auto d = ch.ping(k, Eigen::Vector3d::Zero(), Eigen::Vector3d(r, 0, 0));
    if (!d) continue;
    ++got;
    EXPECT_NEAR(d->deliver_time_s - k, r / c.sound_speed_mps + c.modem_latency_s, 1e-9);
  }
  EXPECT_NEAR(static_cast<double>(got) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
}

TEST(SurveyRangeChannel, BadConfigNamed) {
  SurveyRangeChannelConfig c;
  c.model = "telepathy";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = SurveyRangeChannelConfig();
  c.range_sigma_m = std::nan("");
  try {
    c.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("range_sigma_m"), std::string::npos);
  }
  c = SurveyRangeChannelConfig();
  c.modem_latency_s = -1.0;
  EXPECT_THROW(SurveyRangeChannel(c, 1), std::invalid_argument);
}

// Acoustics against the thesis notes' reference values (Eqs. 5.3-5.13).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "vehicle_sims/acoustics.h"
#include "vehicle_sims/angles.h"

using namespace vehicle_sims;

namespace {
using vehicle_sims::kPi;
}

TEST(Acoustics, AinslieMcColmReferenceAt24kHz) {
  // Thesis notes: 24 kHz, T = 10 C, S = 35 ppt, pH 8, D = 40 m -> 4.72 dB/km total.
  const Absorption a = ainslieMcColm(24.0, 10.0, 35.0, 8.0, 40.0);
  EXPECT_NEAR(a.boric_db_per_km, 0.121, 0.0015);
  EXPECT_NEAR(a.mgso4_db_per_km, 4.405, 0.005);
  EXPECT_NEAR(a.viscous_db_per_km, 0.194, 0.0015);
  EXPECT_NEAR(a.total(), 4.72, 0.005);
}

TEST(Acoustics, AbsorptionDependsOnPhWithPositiveExponent) {
  // Ainslie & McColm: boric absorption grows with pH (exp(+(pH-8)/0.56)).
  const double b8 = ainslieMcColm(24.0, 10.0, 35.0, 8.0, 40.0).boric_db_per_km;
  const double b85 = ainslieMcColm(24.0, 10.0, 35.0, 8.5, 40.0).boric_db_per_km;
  EXPECT_NEAR(b85 / b8, std::exp(0.5 / 0.56), 1e-9);
}

TEST(Acoustics, SourceLevelAt100W) {
  EXPECT_NEAR(sourceLevelDb(100.0), 190.8, 1e-9);
  EXPECT_THROW(sourceLevelDb(0.0), std::invalid_argument);
}

TEST(Acoustics, TargetStrengthLargestBroadside) {
  TargetGeometry g;  // 70.86 x 7.6 x 5.5 m prism
  const double broadside = targetStrengthDb(g, kPi / 2);
  EXPECT_NEAR(broadside, 10.0 * std::log10(70.86 * 5.5 / (4 * kPi)), 1e-9);
  EXPECT_NEAR(targetStrengthDb(g, 0.0), 10.0 * std::log10(7.6 * 5.5 / (4 * kPi)), 1e-9);
  for (double a = 0.0; a <= kPi; a += 0.01) {
    EXPECT_LE(targetStrengthDb(g, a), broadside + 1e-9) << "aspect " << a;
  }
  EXPECT_NEAR(targetStrengthDb(g, 0.0), targetStrengthDb(g, kPi), 1e-9);  // bow == stern
  // Monotone from bow-on to broadside.
  for (double a = 0.01; a <= kPi / 2; a += 0.01) {
    EXPECT_GT(targetStrengthDb(g, a), targetStrengthDb(g, a - 0.01));
  }
}

TEST(Acoustics, ProjectedAreaAspectModel) {
  TargetGeometry g;
  g.aspect_model = AspectModel::kProjected;
  EXPECT_NEAR(crossSectionM2(g, kPi / 2), 70.86 * 5.5, 1e-9);
  EXPECT_NEAR(crossSectionM2(g, 0.3), 5.5 * (70.86 * std::sin(0.3) + 7.6 * std::cos(0.3)), 1e-9);
  // The silhouette of a box peaks at tan a = L / B, 0.03 dB above broadside.
  const double peak = std::atan(70.86 / 7.6);
  EXPECT_NEAR(targetStrengthDb(g, peak) - targetStrengthDb(g, kPi / 2), 10 * std::log10(std::hypot(70.86, 7.6) / 70.86),
              1e-9);
  EXPECT_THROW(aspectModelFromString("sphere"), std::invalid_argument);
}

TEST(Acoustics, BroadsideCalibrationShiftsCurve) {
  AcousticConfig c;
  c.target.broadside_ts_db = 25.0;
  AcousticModel m(c);
  EXPECT_NEAR(m.targetStrengthDb(kPi / 2), 25.0, 1e-9);
  const double shape = targetStrengthDb(c.target, 0.3) - targetStrengthDb(c.target, kPi / 2);
  EXPECT_NEAR(m.targetStrengthDb(0.3) - 25.0, shape, 1e-9);
}

TEST(Acoustics, SonarEquationTerms) {
  AcousticConfig c;
  c.noise_level_db = 55.0;
  AcousticModel m(c);
  const double r = 2500.0;
  const double tl = 20.0 * std::log10(r) + m.absorptionDbPerKm() * 2.5;
  EXPECT_NEAR(m.transmissionLossDb(r), tl, 1e-9);          // Eq. 5.7
  EXPECT_NEAR(m.oneWaySnrDb(r), 190.8 - tl - 55.0, 1e-9);  // Eq. 5.4
  EXPECT_NEAR(m.activeSnrDb(r, kPi / 2), 190.8 + m.targetStrengthDb(kPi / 2) - 2 * tl - 55.0,
              1e-9);  // Eq. 5.3
  c.spreading = Spreading::kCylindrical;
  AcousticModel cyl(c);
  EXPECT_NEAR(cyl.transmissionLossDb(r), 10.0 * std::log10(r) + cyl.absorptionDbPerKm() * 2.5,
              1e-9);  // Eq. 5.8
}

TEST(Acoustics, MixedSpreadingMatchesThesisNoteAt110dB) {
  // Notes: spherical to 40 m then cylindrical, NL 110 -> one-way SNR at 6 km = -1.3 dB,
  // NL 85 -> 23.7 dB.
  AcousticConfig c;
  c.spreading = Spreading::kMixed;
  c.transition_range_m = 40.0;
  c.noise_level_db = 110.0;
  EXPECT_NEAR(AcousticModel(c).oneWaySnrDb(6000.0), -1.3, 0.05);
  c.noise_level_db = 85.0;
  EXPECT_NEAR(AcousticModel(c).oneWaySnrDb(6000.0), 23.7, 0.05);
}

TEST(Acoustics, SnrFallsWithRange) {
  for (auto s : {Spreading::kSpherical, Spreading::kCylindrical, Spreading::kMixed}) {
    AcousticConfig c;
    c.spreading = s;
    AcousticModel m(c);
    double prev_a = m.activeSnrDb(1.0, 1.0), prev_o = m.oneWaySnrDb(1.0);
    for (double r = 10.0; r <= 10000.0; r += 10.0) {
      const double a = m.activeSnrDb(r, 1.0), o = m.oneWaySnrDb(r);
      EXPECT_LT(a, prev_a) << toString(s) << " r=" << r;
      EXPECT_LT(o, prev_o) << toString(s) << " r=" << r;
      prev_a = a;
      prev_o = o;
    }
  }
}

TEST(Acoustics, AspectAngle) {
  // Target at origin heading +x; observer on +y is broadside, on +x bow-on, on -x stern-on.
  EXPECT_NEAR(aspectAngleRad(0, 0, 0.0, 0, 100), kPi / 2, 1e-12);
  EXPECT_NEAR(aspectAngleRad(0, 0, 0.0, 100, 0), 0.0, 1e-12);
  EXPECT_NEAR(aspectAngleRad(0, 0, 0.0, -100, 0), kPi, 1e-12);
  EXPECT_NEAR(aspectAngleRad(0, 0, kPi / 2, 0, 100), 0.0, 1e-12);
}

TEST(Acoustics, BadParametersAreNamed) {
  AcousticConfig c;
  c.frequency_khz = -1.0;
  try {
    AcousticModel m(c);
    FAIL() << "expected throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frequency_khz"), std::string::npos);
  }
  EXPECT_THROW(spreadingFromString("conical"), std::invalid_argument);
}

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "vehicle_sims/detection_model.h"
#include "vehicle_sims/lookup_table.h"

using vehicle_sims::DetectionModel;
using vehicle_sims::DetectionOperatingPoint;
using vehicle_sims::LookupTable1D;
using vehicle_sims::TabulatedDetectionModel;

TEST(LookupTable1D, ReturnsNodeValuesAndInterpolatesLinearlyBetweenThem) {
  const LookupTable1D t = LookupTable1D::tabulate(-1.0, 1.0, 0.5, [](double x) { return x * x; });
  ASSERT_EQ(t.size(), 5U);
  EXPECT_DOUBLE_EQ(t(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(t(0.0), 0.0);
  EXPECT_DOUBLE_EQ(t(0.5), 0.25);
  // Between the nodes 0.5 (0.25) and 1.0 (1.0): the chord, not the parabola.
  EXPECT_DOUBLE_EQ(t(0.75), 0.625);
  EXPECT_DOUBLE_EQ(t(-0.25), 0.125);
}

TEST(LookupTable1D, ClampsToTheEndValuesOutsideTheGrid) {
  const LookupTable1D t(10.0, 2.0, {3.0, 5.0, 4.0});
  EXPECT_DOUBLE_EQ(t.maxX(), 14.0);
  EXPECT_DOUBLE_EQ(t(-1e300), 3.0);
  EXPECT_DOUBLE_EQ(t(9.0), 3.0);
  EXPECT_DOUBLE_EQ(t(15.0), 4.0);
  EXPECT_DOUBLE_EQ(t(std::numeric_limits<double>::infinity()), 4.0);
}

TEST(LookupTable1D, CoversTheRequestedRangeWhenTheStepDoesNotDivideIt) {
  const LookupTable1D t = LookupTable1D::tabulate(0.0, 1.0, 0.3, [](double x) { return 2.0 * x; });
  EXPECT_EQ(t.size(), 5U);  // nodes 0, 0.3, 0.6, 0.9, 1.2
  EXPECT_GE(t.maxX(), 1.0);
  EXPECT_NEAR(t(1.0), 2.0, 1e-12);
}

TEST(LookupTable1D, RejectsABadRangeOrStepNamingTheTable) {
  const auto f = [](double x) { return x; };
  for (const auto& [lo, hi, step] : std::vector<std::array<double, 3>>{{1.0, 1.0, 0.1},
                                                                       {2.0, 1.0, 0.1},
                                                                       {0.0, 1.0, 0.0},
                                                                       {0.0, 1.0, -1.0},
                                                                       {0.0, std::nan(""), 0.1},
                                                                       {0.0, 1.0, std::nan("")}}) {
    try {
      (void)LookupTable1D::tabulate(lo, hi, step, f, "MyTable");
      ADD_FAILURE() << "accepted [" << lo << ", " << hi << "] step " << step;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("MyTable"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(LookupTable1D(0.0, 1.0, {1.0}), std::invalid_argument);
}

namespace {
// P_D rises linearly with the SNR in dB, P_F falls; both within [0, 1] over [-10, 10] dB.
class LinearModel : public DetectionModel {
 public:
  DetectionOperatingPoint operatingPoint(double snr_db) const override {
    ++calls;
    return {0.5 + 0.04 * snr_db, 0.1 - 0.005 * snr_db};
  }
  mutable int calls = 0;
};
}  // namespace

TEST(TabulatedDetectionModel, MatchesALinearInnerModelAndEvaluatesItOncePerNode) {
  auto inner = std::make_shared<LinearModel>();
  const TabulatedDetectionModel table(inner, -10.0, 10.0, 0.5);
  EXPECT_EQ(inner->calls, 41);
  for (double db = -10.0; db <= 10.0; db += 0.37) {
    const DetectionOperatingPoint p = table.operatingPoint(db);
    EXPECT_NEAR(p.p_d, 0.5 + 0.04 * db, 1e-12) << db;
    EXPECT_NEAR(p.p_f, 0.1 - 0.005 * db, 1e-12) << db;
  }
  EXPECT_NEAR(table.operatingPoint(40.0).p_d, 0.9, 1e-12);  // clamped to the 10 dB node
  EXPECT_NEAR(table.operatingPoint(-40.0).p_f, 0.15, 1e-12);
  EXPECT_THROW(table.operatingPoint(std::nan("")), std::invalid_argument);
  EXPECT_THROW(TabulatedDetectionModel(nullptr), std::invalid_argument);
}

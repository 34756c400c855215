#pragma once
// The shipped trials file and the project's detection model, loaded once per test suite, and
// a temporary-file writer for the bad-input cases: shared by the engine and fault-trial tests.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>

#include "tracking_planner/trial_config.h"
#include "tracking_planner/world_acoustics.h"

namespace tracking_planner {
namespace test {

class TrialFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    set_ = std::make_unique<TrialSet>(loadTrials(defaultConfigDir() + "/trials.yaml"));
    det_ = makeInformationOptimalDetectionModel(4, 0.5);
  }
  static void TearDownTestSuite() { set_.reset(); }
  inline static std::unique_ptr<TrialSet> set_;
  inline static std::shared_ptr<const DetectionModel> det_;
};

/** Writes `text` to a file `name` in gtest's temporary directory; returns its path. */
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string p = ::testing::TempDir() + name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace test
}  // namespace tracking_planner

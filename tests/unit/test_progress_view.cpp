// The orchestrator's ETA (orchestrator/progress_view.hpp).
#include <gtest/gtest.h>

#include <fstream>

#include "orchestrator/progress_view.hpp"
#include "temp_path.hpp"

using asperity::orchestrator::remaining_seconds;

TEST(ProgressEta, StepsThatGrowAreCountedBySteps) {
  // Step 10 of 20 done after 1 s, at 0.1 % of the simulated time (the steps grow): 1 s left,
  // where the time fraction would say 999 s.
  nlohmann::json line = {{"kind", "step"}, {"step", 10}, {"steps", 20}, {"t", 0.001}, {"end", 1.0}};
  EXPECT_NEAR(remaining_seconds(line, 1.0), 1.0, 1e-12);
}

TEST(ProgressEta, WindowsAreCountedByTime) {
  nlohmann::json line = {{"kind", "window"}, {"window", 3}, {"t", 0.25}, {"end", 1.0}};
  EXPECT_NEAR(remaining_seconds(line, 2.0), 6.0, 1e-12);
  line["t"] = 0.0;
  EXPECT_EQ(remaining_seconds(line, 2.0), 0.0);  // nothing done yet: no estimate
}

// What the display does with the other lines (issue 25, item 8): a long Newton solve is shown
// with its iteration and residual, a study variant's steps under the variant's name, and
// neither counts as a step of the main run.
TEST(ProgressDisplay, ShowsNewtonIterationsAndVariantStepsWithoutCountingThem) {
  const std::string path = test_temp_path("progress.jsonl");
  {
    std::ofstream f(path);
    f << R"({"kind": "step", "step": 1, "steps": 1, "t": 1, "end": 1, "newton": 3, "run": ""})" << "\n"
      << R"({"kind": "newton", "who": "membrane", "iteration": 7, "residual": 3.2e-05, "initial": 1.0, "elapsed": 2.5})"
      << "\n"
      << R"({"kind": "step", "step": 1, "steps": 2, "t": 0.5, "end": 1, "newton": 4, "run": "ps8"})" << "\n";
  }
  asperity::orchestrator::ProgressView view(path, false);
  testing::internal::CaptureStdout();
  view.update();
  const std::string shown = testing::internal::GetCapturedStdout();
  EXPECT_EQ(view.steps(), 1);
  EXPECT_NE(shown.find("membrane Newton 7: |R| 3.2e-05"), std::string::npos) << shown;
  EXPECT_NE(shown.find("ps8: step 1/2"), std::string::npos) << shown;
}

// The orchestrator's ETA (orchestrator/progress_view.hpp).
#include <gtest/gtest.h>

#include "orchestrator/progress_view.hpp"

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

// Derived metrics over monitored series (config/metrics.hpp): the max_abs_expression metric of
// the force balances, with backward rates of monitors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "config/case_file.hpp"
#include "config/case_schema.hpp"
#include "config/metrics.hpp"
#include "fem/errors.hpp"
#include "temp_path.hpp"

using namespace asperity;

namespace {
// A case with one solid, a momentum and a force monitor, and the balance of the two.
cfg::CaseFile balance_case(const std::string& metric_extra) {
  const std::string path = test_temp_path("balance.yaml");
  std::ofstream(path) << R"(parameters: {F: 10}
curves:
  ramp: {table: [[0, 0], [1, 1], [10, 1]]}
time: {mode: dynamic, end: 1, step: 0.25}
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [1, 1]}
    material: {E: 1000, nu: 0.3, density: 1}
    boundary_conditions:
      - {boundary: bottom, type: displacement, value: [0, 0]}
monitors:
  - {name: momentum, type: momentum, body: block, component: y}
  - {name: support, type: reaction, body: block, boundary: bottom, component: y}
metrics:
  - {name: balance, type: max_abs_expression, of: "F*ramp + support - rate_momentum", reference: F)" +
                              metric_extra + "}\n";
  return cfg::CaseFile::load(path, {}, cfg::case_schema());
}
}  // namespace

TEST(Metrics, MaxAbsExpressionTakesBackwardRatesAndTheLargestImbalance) {
  // momentum p = t^2 (rate by backward differences: 2t - dt), support = -F t + imbalance
  const cfg::CaseFile c = balance_case(", from: 0.5");
  TimeSeries p, s;
  const double dt = 0.25, imbalance[] = {0, 0, 0.3, -0.7};
  for (int k = 1; k <= 4; ++k) {
    const double t = k * dt;
    p.t.push_back(t), p.v.push_back(t * t);
    s.t.push_back(t), s.v.push_back(-10 * t + (2 * t - dt) + imbalance[k - 1]);
  }
  std::map<std::string, double> m;
  derive_case_metrics(c, {{"momentum", &p}, {"support", &s}}, m);
  EXPECT_NEAR(m.at("balance"), 0.7 / 10, 1e-12);
}

TEST(Metrics, MaxAbsExpressionFailsWhereItCannotEvaluateInsteadOfPassing) {
  TimeSeries p{{0.25, 0.5}, {0, 0}}, s{{0.25, 0.5}, {-2.5, -5}};
  {  // the first sample has no rate: NaN, not a balance of 0
    const cfg::CaseFile c = balance_case("");
    std::map<std::string, double> m;
    derive_case_metrics(c, {{"momentum", &p}, {"support", &s}}, m);
    EXPECT_TRUE(std::isnan(m.at("balance")));
  }
  {  // no sample from `from` on: an error naming the metric, not 0
    const cfg::CaseFile c = balance_case(", from: 5");
    std::map<std::string, double> m;
    try {
      derive_case_metrics(c, {{"momentum", &p}, {"support", &s}}, m);
      FAIL() << "no error";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("metric 'balance': the run has no samples"), std::string::npos) << e.what();
    }
  }
  {  // a NaN monitor value makes the metric NaN
    TimeSeries q{{0.25, 0.5, 0.75}, {0, 0, std::nan("")}}, r{{0.25, 0.5, 0.75}, {-2.5, -5, -7.5}};
    const cfg::CaseFile c = balance_case(", from: 0.5");
    std::map<std::string, double> m;
    derive_case_metrics(c, {{"momentum", &q}, {"support", &r}}, m);
    EXPECT_TRUE(std::isnan(m.at("balance")));
  }
}

#include <gtest/gtest.h>

#include <cmath>

#include "fem/expression.hpp"
#include "fem/jet.hpp"
#include "fem/time_curve.hpp"

using namespace asperity;

TEST(Expression, PrecedenceAndFunctions) {
  auto e = Expression::parse("1 + 2*3^2 - -4/2", {});
  EXPECT_DOUBLE_EQ(e({}), 1 + 18 + 2);
  EXPECT_DOUBLE_EQ(Expression::parse("2^3^2", {})({}), 512);  // right associative
  EXPECT_DOUBLE_EQ(Expression::parse("-2^2", {})({}), -4);
  EXPECT_NEAR(Expression::parse("sin(pi/2) + exp(0) + atan2(1, 1)", {})({}), 2 + M_PI / 4, 1e-15);
  EXPECT_DOUBLE_EQ(Expression::parse("max(min(3, 4), 2)", {})({}), 3);
  EXPECT_DOUBLE_EQ(Expression::parse("floor(2.5) + ceil(2.5) + ceil(-0.5)", {})({}), 5);
}

TEST(Expression, VariablesConstantsAndConditionals) {
  auto e = Expression::parse("t < 1 ? a*t : a", {"x", "t"}, {{"a", 3.0}});
  EXPECT_DOUBLE_EQ(e({0.0, 0.5}), 1.5);
  EXPECT_DOUBLE_EQ(e({0.0, 2.0}), 3.0);
  EXPECT_FALSE(e.depends_on(0));
  EXPECT_TRUE(e.depends_on(1));
  EXPECT_TRUE(Expression::parse("2*a", {"x"}, {{"a", 1.0}}).is_constant());
  EXPECT_DOUBLE_EQ(Expression::parse("(x > 0) && (x < 2)", {"x"})({1.0}), 1.0);
}

TEST(Expression, ErrorsNameTheColumnAndSuggest) {
  try {
    Expression::parse("sin(x) + sni(x)", {"x"});
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.column(), 10);
    EXPECT_NE(std::string(e.what()).find("did you mean 'sin'"), std::string::npos) << e.what();
  }
  try {
    Expression::parse("2*y", {"x", "t"});
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown name 'y'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("variables here: x, t"), std::string::npos);
  }
  EXPECT_THROW(Expression::parse("(1 + 2", {}), ExpressionError);
  EXPECT_THROW(Expression::parse("1 +", {}), ExpressionError);
  EXPECT_THROW(Expression::parse("3 4", {}), ExpressionError);
}

// Jet derivatives against central differences of the double evaluation.
TEST(Expression, JetDerivativesMatchFiniteDifferences) {
  auto e = Expression::parse(
      "sin(x*y)*exp(0.3*x) + x^3/(1 + y^2) + sqrt(2 + x) * log(3 + y) "
      "+ tanh(x - y) + pow(1.5 + x, y) + atan2(y, 2 + x)",
      {"x", "y"});
  const double x = 0.37, y = -0.21, h = 1e-4;
  Jet<2> v[2] = {Jet<2>::variable(x, 0), Jet<2>::variable(y, 1)};
  Jet<2> j = e.evaluate<Jet<2>>(std::span<const Jet<2>>(v, 2));
  auto f = [&](double a, double b) { return e({a, b}); };
  EXPECT_NEAR(j.v, f(x, y), 1e-14);
  EXPECT_NEAR(j.g[0], (f(x + h, y) - f(x - h, y)) / (2 * h), 1e-7);
  EXPECT_NEAR(j.g[1], (f(x, y + h) - f(x, y - h)) / (2 * h), 1e-7);
  EXPECT_NEAR(j.h(0, 0), (f(x + h, y) - 2 * f(x, y) + f(x - h, y)) / (h * h), 1e-5);
  EXPECT_NEAR(j.h(1, 1), (f(x, y + h) - 2 * f(x, y) + f(x, y - h)) / (h * h), 1e-5);
  double dxy = (f(x + h, y + h) - f(x + h, y - h) - f(x - h, y + h) + f(x - h, y - h)) / (4 * h * h);
  EXPECT_NEAR(j.h(0, 1), dxy, 1e-5);
  EXPECT_NEAR(j.h(1, 0), dxy, 1e-5);
}

TEST(TimeCurve, TableInterpolatesAndHolds) {
  TimeCurve c({{0.0, 0.0}, {1.0, 2.0}, {3.0, 2.0}});
  EXPECT_DOUBLE_EQ(c(-1), 0);
  EXPECT_DOUBLE_EQ(c(0.25), 0.5);
  EXPECT_DOUBLE_EQ(c(2.0), 2.0);
  EXPECT_DOUBLE_EQ(c(10.0), 2.0);
  EXPECT_THROW(TimeCurve({{0.0, 0.0}, {0.0, 1.0}}), UserError);
  EXPECT_DOUBLE_EQ(TimeCurve(Expression::parse("2*t", {"t"}))(1.5), 3.0);
}

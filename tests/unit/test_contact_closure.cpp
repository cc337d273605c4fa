// Closing nearly touching contact surfaces for the fluid (fluid_solver/contact_closure.hpp).
#include <gtest/gtest.h>

#include "fluid_solver/contact_closure.hpp"

using namespace asperity::fluid;
using Vec2 = Eigen::Vector2d;

namespace {
// A layer [0, 1] x [0, 0.1] (counter-clockwise from the lower left) and a block above it at a gap.
std::vector<Vec2> layer() { return {{0, 0}, {1, 0}, {1, 0.1}, {0.5, 0.1}, {0, 0.1}}; }
std::vector<Vec2> block(double gap) { return {{0, 0.1 + gap}, {1, 0.1 + gap}, {1, 0.6}, {0, 0.6}}; }
ContactClosure top_closure() {
  ContactClosure c;
  c.vertices = {2, 3, 4};  // the top: ends 2 and 4, interior 3
  c.reach = 0.01;
  c.end_overlap = 1e-6;
  return c;
}
}  // namespace

TEST(ContactClosure, SignedDistanceIsNegativeInside) {
  EXPECT_NEAR(signed_distance({0.5, 0.05}, layer()), -0.05, 1e-15);
  EXPECT_NEAR(signed_distance({0.5, 0.3}, layer()), 0.2, 1e-15);
  EXPECT_NEAR(signed_distance({1.3, 0.5}, layer()), 0.5, 1e-15);
  const Vec2 q = nearest_point({0.25, 0.17}, block(0.05));
  EXPECT_NEAR(q.x(), 0.25, 1e-15);
  EXPECT_NEAR(q.y(), 0.15, 1e-15);
}

TEST(ContactClosure, GapsBeyondReachAreLeftAlone) {
  std::vector<Vec2> x = layer();
  close_contact_gap(top_closure(), x, block(0.02));
  for (size_t k = 0; k < x.size(); ++k) EXPECT_EQ(x[k], layer()[k]) << k;
}

TEST(ContactClosure, TheClosingMoveIsContinuousInTheGap) {
  // Interior vertex: moved by reach - g toward the master, so it ends at 2 g - reach from it.
  for (double g : {0.009, 0.006, 0.003, 0.0}) {
    std::vector<Vec2> x = layer();
    close_contact_gap(top_closure(), x, block(g));
    EXPECT_NEAR(x[3].y(), 0.1 + (0.01 - g), 1e-15) << g;
    EXPECT_NEAR(x[3].x(), 0.5, 1e-15);
    // The ends go diagonally into the master, by the same amount.
    EXPECT_NEAR(x[4].x(), (0.01 - g) / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(x[4].y(), 0.1 + (0.01 - g) / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(x[2].x(), 1 - (0.01 - g) / std::sqrt(2.0), 1e-15);
  }
  // Below the slave's own corner vertices nothing moves.
  std::vector<Vec2> x = layer();
  close_contact_gap(top_closure(), x, block(0.0));
  EXPECT_EQ(x[0], Vec2(0, 0));
  EXPECT_EQ(x[1], Vec2(1, 0));
}

TEST(ContactClosure, ActiveVerticesGoIntoTheMasterWhateverTheGap) {
  ContactClosure c = top_closure();
  c.active = {0, 0, 1, 1, 1};
  for (double g : {0.05, 0.003, -0.002}) {  // an iterate far apart, near, and penetrating
    std::vector<Vec2> x = layer();
    close_contact_gap(c, x, block(g));
    EXPECT_NEAR(x[3].y(), 0.1 + g + c.reach, 1e-15) << g;
    // The ends: onto the master's surface (the nearest point: its bottom, or where the corner
    // already lies inside, its side), then end_overlap diagonally into it.
    EXPECT_NEAR(x[4].y(), 0.1 + std::max(g, 0.0) + c.end_overlap / std::sqrt(2.0), 1e-15) << g;
    EXPECT_NEAR(x[4].x(), c.end_overlap / std::sqrt(2.0), 1e-15) << g;
    EXPECT_LT(signed_distance(x[4], block(g)), 0) << g;
  }
}

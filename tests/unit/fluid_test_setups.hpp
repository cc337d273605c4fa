#pragma once
// Fluid setups shared by the fluid field's unit tests (test_fluid_field.cpp, test_fluid_motion.cpp).
#include <utility>
#include <vector>

#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid::testing {

// The uniform n x n grid on [x0, x1]^2.
inline cut::BackgroundGrid grid(int n, double x0 = 0, double x1 = 1) {
  cut::BackgroundGrid g;
  for (int i = 0; i <= n; ++i) g.xs.push_back(x0 + (x1 - x0) * i / n), g.ys.push_back(x0 + (x1 - x0) * i / n);
  return g;
}

// Steady channel flow on the unit square (h = 0.05) past one embedded body.
inline FluidSetup channel(EmbeddedBody body) {
  FluidSetup s;
  s.grid = grid(20);
  s.flow = {1.0, 0.05};
  s.steady = true;
  s.sides.push_back(
      {"left", SideCondition::Type::velocity, [](const Vec2& x, double) { return Vec2(4 * x.y() * (1 - x.y()), 0); }});
  s.sides.push_back({"right", SideCondition::Type::do_nothing, {}});
  for (const char* w : {"bottom", "top"})
    s.sides.push_back({w, SideCondition::Type::velocity, [](const Vec2&, double) { return Vec2(0, 0); }});
  s.bodies.push_back(std::move(body));
  return s;
}

// A block in the channel, its bottom edge at yb, driven like a coupled solid's boundary.
inline std::vector<Vec2> block(double yb) { return {{0.25, yb}, {0.75, yb}, {0.75, 0.8}, {0.25, 0.8}}; }
inline FluidSetup block_channel(double yb, double aggregate_fraction) {
  EmbeddedBody b;
  b.name = "block";
  b.vertices = block(yb);
  b.driven = true;
  FluidSetup s = channel(b);
  s.aggregate_fraction = aggregate_fraction;
  return s;
}

}  // namespace asperity::fluid::testing

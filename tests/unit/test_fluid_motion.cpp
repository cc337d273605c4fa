// The CutFEM fluid's motion checks for driven bodies: the one-cell limit per step, what counts
// as motion (the body's own, not a contact closure's shift), outlines that cross themselves.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fem/errors.hpp"
#include "fluid_solver/fluid_field.hpp"
#include "fluid_test_setups.hpp"

using namespace asperity;
using namespace asperity::fluid;
using namespace asperity::fluid::testing;

TEST(FluidDriven, MotionOfOneToTwoCellsIsSolvedAndReportedWhenAllowed) {
  // The block's edge moves 1.4 cells (h = 0.05) in one step: refused by default; with the coupled
  // runs' limit of two cells solved (the exposed nodes find history) and reported, so that the
  // coupling does not end a window on it; beyond two cells refused again.
  auto moved = [](double dy) {
    std::vector<Vec2> v = block(0.52 + dy), w(v.size(), Vec2(0, dy / 0.01));
    return std::make_pair(v, w);
  };
  auto setup = [] {
    FluidSetup s = block_channel(0.52, 0.01);
    s.steady = false;
    return s;
  };
  auto start = [&](FluidField& f) {  // one step at rest: the body's accepted position is known
    f.initialize(0);
    auto [v0, w0] = moved(0);
    f.drive_body(0, v0, w0);
    ASSERT_TRUE(f.solve_step(0.01).converged);
    f.accept_step();
  };
  FluidField plain(setup());
  start(plain);
  auto [v, w] = moved(-0.07);
  plain.drive_body(0, v, w);
  EXPECT_THROW(plain.solve_step(0.02), StepTooLargeError);
  FluidField coupled(setup());
  coupled.set_motion_limit(2);
  start(coupled);
  coupled.drive_body(0, v, w);
  EXPECT_TRUE(coupled.solve_step(0.02).converged);
  EXPECT_NE(coupled.oversized_motion().find("moves 0.07 m"), std::string::npos) << coupled.oversized_motion();
  auto [v2, w2] = moved(-0.03);
  coupled.drive_body(0, v2, w2);  // another iterate of the same step
  EXPECT_TRUE(coupled.solve_step(0.02).converged);
  EXPECT_EQ(coupled.oversized_motion(), "");
  auto [v3, w3] = moved(-0.11);
  coupled.drive_body(0, v3, w3);
  EXPECT_THROW(coupled.solve_step(0.02), StepTooLargeError);
}

TEST(FluidDriven, AContactClosuresShiftIsNotCountedAsMotion) {
  // A contact closure moves a slave's outline into its master (no fluid there) by the closing
  // gap, which may be more than a cell: the block's bottom closed 0.07 (1.4 cells) down while the
  // body itself stays is an ordinary step; the same outline moved by the body is refused.
  auto setup = [] {
    FluidSetup s = block_channel(0.52, 0.01);
    s.steady = false;
    return s;
  };
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField closed(setup()), moved(setup());
  for (FluidField* f : {&closed, &moved}) {
    f->initialize(0);
    f->drive_body(0, block(0.52), still, block(0.52));
    ASSERT_TRUE(f->solve_step(0.01).converged);
    f->accept_step();
  }
  closed.drive_body(0, block(0.45), still, block(0.52));
  EXPECT_TRUE(closed.solve_step(0.02).converged);
  EXPECT_EQ(closed.oversized_motion(), "");
  moved.drive_body(0, block(0.45), still, block(0.45));
  EXPECT_THROW(moved.solve_step(0.02), StepTooLargeError);
  // After a restart from the closed state the motion is measured from the body's own outline.
  closed.accept_step();
  StateFile state;
  closed.save_state(state);
  FluidField resumed(setup());
  resumed.initialize(0.02);
  resumed.load_state(state);
  // (the moved iterate first: had the state no moving outline, the first iterate would set it)
  resumed.drive_body(0, block(0.45), still, block(0.45));
  EXPECT_THROW(resumed.solve_step(0.03), StepTooLargeError);
  resumed.drive_body(0, block(0.45), still, block(0.52));
  EXPECT_TRUE(resumed.solve_step(0.03).converged);
  EXPECT_EQ(resumed.oversized_motion(), "");
}

TEST(FluidDriven, MotionIsCountedInTheCellsWhereTheBodyMoves) {
  // Cells of 0.005 near the outlet, 0.05 around the block: the block's edge moving 0.03 (0.6 of
  // its cells, 6 of the smallest) is an ordinary step; 0.06 (1.2 of its cells) is refused.
  FluidSetup s = block_channel(0.52, 0.01);
  s.steady = false;
  s.grid.xs.pop_back();
  s.grid.xs.pop_back();
  for (double x : {0.97, 0.985, 0.99, 0.995, 1.0}) s.grid.xs.push_back(x);
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField f(s);
  f.initialize(0);
  f.drive_body(0, block(0.52), still);
  ASSERT_TRUE(f.solve_step(0.01).converged);
  f.accept_step();
  f.drive_body(0, block(0.49), std::vector<Vec2>(4, Vec2(0, -3)));
  EXPECT_TRUE(f.solve_step(0.02).converged);
  EXPECT_EQ(f.oversized_motion(), "");
  f.drive_body(0, block(0.46), std::vector<Vec2>(4, Vec2(0, -6)));
  try {
    f.solve_step(0.02);
    ADD_FAILURE() << "a motion of 1.2 cells was solved";
  } catch (const StepTooLargeError& e) {
    EXPECT_NE(std::string(e.what()).find("moves 0.06 m in the step from t = 0.01 to 0.02, more than one cell "
                                         "(1.2 cells of 0.05 m where it moves); reduce time.step below 0.008333 s"),
              std::string::npos)
        << e.what();
  }
}

TEST(FluidDriven, ABoundaryThatCrossesItselfInAnIterateAsksForASmallerStep) {
  // An overshooting coupling iterate can fold a body's outline: for a coupled body that is a step
  // to retry (StepTooLargeError: the coupling backtracks or cuts back), not a stop on bad input.
  // A plate 0.04 thick whose upper right corner moves below its lower edge: a bow tie.
  const std::vector<Vec2> plate = {{0.25, 0.52}, {0.75, 0.52}, {0.75, 0.56}, {0.25, 0.56}};
  FluidSetup s = block_channel(0.52, 0.01);
  s.steady = false;
  s.bodies[0].vertices = plate;
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField f(s);
  f.initialize(0);
  f.drive_body(0, plate, still);
  ASSERT_TRUE(f.solve_step(0.01).converged);
  f.accept_step();
  std::vector<Vec2> folded = plate;
  folded[2] = {0.75, 0.515};  // 0.045 down (0.9 cells): edge 2-3 now crosses edge 0-1
  f.drive_body(0, folded, still);
  try {
    f.solve_step(0.02);
    ADD_FAILURE() << "a folded outline was solved";
  } catch (const StepTooLargeError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'block': its boundary crosses itself"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(the boundary of a coupling iterate)"), std::string::npos) << e.what();
  }
  // The field is still usable: the unfolded outline solves.
  f.drive_body(0, plate, still);
  EXPECT_TRUE(f.solve_step(0.02).converged);
}

TEST(FluidDriven, AnOutlineThatIsBadWithoutAnIterateMovingItIsBadInput) {
  // Only an iterate that moved a coupled body's outline is a step to retry: a coupled body that
  // starts outside the box, or a prescribed motion that leaves it, stops the run with the error
  // (before, any geometry error of a fluid with a coupled body asked for cut-backs).
  auto is_retry = [](FluidField& f, double t) {
    try {
      f.solve_step(t);
    } catch (const StepTooLargeError&) {
      return true;
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("leaves the fluid box"), std::string::npos) << e.what();
      return false;
    }
    ADD_FAILURE() << "an outline outside the box was solved";
    return true;
  };
  FluidSetup s = block_channel(0.52, 0.01);
  s.steady = false;
  const std::vector<Vec2> still(4, Vec2::Zero());
  FluidField starts_outside(s);
  starts_outside.initialize(0);
  starts_outside.drive_body(0, {{0.25, 0.52}, {1.05, 0.52}, {1.05, 0.8}, {0.25, 0.8}}, still);
  EXPECT_FALSE(is_retry(starts_outside, 0.01));

  EmbeddedBody pushed{"pushed", {{0.1, 0.02}, {0.2, 0.02}, {0.2, 0.12}, {0.1, 0.12}}};
  pushed.offset = [](double t) { return Vec2(0, -2 * t); };  // 0.8 cells down: out of the box
  s.bodies.push_back(pushed);
  FluidField prescribed(s);
  prescribed.initialize(0);
  prescribed.drive_body(0, block(0.52), still);
  EXPECT_FALSE(is_retry(prescribed, 0.02));
  // (An iterate that folds the outline is a retry: the test above.)
}

TEST(FluidDriven, AnOutlineWithOtherVerticesIsCheckedForMotionAgainstTheAcceptedOne) {
  // A solid restarted on a finer mesh sends an outline with more vertices: the one-cell motion
  // check measures each new vertex from the nearest point of the accepted outline.
  FluidSetup s = block_channel(0.52, 0.01);
  s.steady = false;
  FluidField f(s);
  f.initialize(0);
  f.drive_body(0, block(0.52), std::vector<Vec2>(4, Vec2::Zero()));
  ASSERT_TRUE(f.solve_step(0.01).converged);
  f.accept_step();
  auto finer = [](double yb) {  // the block with a vertex in the middle of every edge
    const std::vector<Vec2> c = block(yb);
    std::vector<Vec2> v;
    for (size_t k = 0; k < c.size(); ++k) v.push_back(c[k]), v.push_back(0.5 * (c[k] + c[(k + 1) % c.size()]));
    return v;
  };
  f.drive_body(0, finer(0.50), std::vector<Vec2>(8, Vec2(0, -2)));
  EXPECT_TRUE(f.solve_step(0.02).converged);
  f.drive_body(0, finer(0.45), std::vector<Vec2>(8, Vec2(0, -7)));  // 1.4 cells
  try {
    f.solve_step(0.02);
    ADD_FAILURE() << "a motion of 1.4 cells was solved";
  } catch (const StepTooLargeError& e) {
    EXPECT_NE(std::string(e.what()).find("moves 0.07 m"), std::string::npos) << e.what();
  }
}

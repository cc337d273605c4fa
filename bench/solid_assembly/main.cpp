// Assembly rate of the solid (Jacobian + residual, scatter into PETSc included) and the time split
// of a Newton step on an N x N mesh. Usage: bench_solid_assembly [N=256] [repeats=5]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "base/cli.hpp"
#include "fem/structured_mesh.hpp"
#include "solid_solver/solid_field.hpp"

using namespace asperity;
using namespace asperity::solid;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "bench_solid_assembly", "usage: bench_solid_assembly [options]\n  times the solid's assembly (bench/README.md)\n")) return 0;
  const int n = argc > 1 ? std::atoi(argv[1]) : 256;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::printf("solid assembly benchmark: %d x %d Q1 cells, Neo-Hookean, plane strain, 2x2 Gauss\n", n, n);
  std::printf("%-34s %12s %14s\n", "variant", "seconds", "elements/s");
  for (int variant = 0; variant < 4; ++variant) {
    SolidSetup s;
    s.mesh = make_structured_quad_mesh(rectangle({0, 0}, {1, 1}, n, n));
    s.material = make_neo_hookean({1e6, 0.3});
    s.fbar = variant == 2;
    s.plane_stress = variant == 3;
    s.dynamic = variant == 1;
    s.density = 1000;
    DirichletCondition clamp;
    clamp.boundary = "left";
    clamp.value = {Expression::constant(0), Expression::constant(0)};
    LoadCondition pull;
    pull.boundary = "right";
    pull.value = {Expression::constant(1e4), Expression::constant(2e4)};
    s.dirichlet = {clamp};
    s.loads = {pull};
    const char* name = variant == 0   ? "q1 static"
                       : variant == 1 ? "q1 dynamic (mass)"
                       : variant == 2 ? "fbar static"
                                      : "q1 plane stress";
    SolidField f(std::move(s));
    f.initialize(0);
    f.solve_step(1.0);  // a deformed state
    auto t0 = Clock::now();
    for (int r = 0; r < repeats; ++r) f.assemble(true);
    double tj = since(t0) / repeats;
    t0 = Clock::now();
    for (int r = 0; r < repeats; ++r) f.assemble(false);
    double tr = since(t0) / repeats;
    double cells = double(n) * n;
    std::printf("%-34s %12.4f %14.0f\n", (std::string(name) + ": Jacobian + residual").c_str(), tj, cells / tj);
    std::printf("%-34s %12.4f %14.0f\n", (std::string(name) + ": residual only").c_str(), tr, cells / tr);
    if (variant == 0) {
      // A full Newton solve from the undeformed state: split assembly / linear solve / other.
      SolidField::Checkpoint cp = f.checkpoint();
      cp.u.assign(cp.u.size(), 0.0);
      f.restore(cp);
      auto ts = Clock::now();
      NewtonReport rep = f.solve_step(1.0);
      double total = since(ts);
      std::printf("\nNewton solve of one load step (%d unknowns, direct MUMPS LU): %d iterations, %.3f s\n",
                  f.n_free_dofs(), rep.iterations, total);
      std::printf("  per iteration: assembly %.3f s (%.0f%%), linear solve %.3f s (%.0f%%), other %.3f s (%.0f%%)\n\n",
                  rep.assemble_s / rep.iterations, 100 * rep.assemble_s / total, rep.solve_s / rep.iterations,
                  100 * rep.solve_s / total, (total - rep.assemble_s - rep.solve_s) / rep.iterations,
                  100 * (total - rep.assemble_s - rep.solve_s) / total);
    }
  }
}

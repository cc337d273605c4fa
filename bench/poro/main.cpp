// The poro layer's cost: assembly rate and the time split of a Newton solve on the paper's
// leakage layer (200 x 20 cells), and the cost and accuracy of full layer_squeeze curves for a
// few meshes and time steps. Usage: bench_poro [CASE=cases/verify/layer_squeeze.yaml] [repeats=5]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "base/cli.hpp"
#include "base/log.hpp"
#include "config/case_schema.hpp"
#include "fem/structured_mesh.hpp"
#include "poro_solver/poro_field.hpp"
#include "poro_solver/run_case.hpp"

using namespace asperity;
using namespace asperity::poro;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

static PoroSetup leakage_layer(int nx, int ny) {
  PoroSetup s;
  s.mesh = make_structured_quad_mesh(rectangle({0, 0}, {0.01, 1e-4}, nx, ny));
  PoroMaterial& m = s.material;
  m.E = 0.25e6, m.nu = 0, m.c_tilde = 0.25e6, m.alpha = 8, m.kappa = 0.8e6, m.eta = 1e3;
  m.phi0 = 0.5, m.K0 = 4.6e-10, m.viscosity = 1e-3, m.fluid_density = 1000, m.solid_density = 1000;
  auto c = [](double v) { return Expression::constant(v); };
  DirichletCondition fix{"bottom", DirichletCondition::Components::all, {c(0), c(0)}, {}};
  DirichletCondition left{"left", DirichletCondition::Components::x, {c(0), c(0)}, {}};
  DirichletCondition right{"right", DirichletCondition::Components::x, {c(0), c(0)}, {}};
  s.skeleton_dirichlet = {fix, left, right};
  s.fluid_dirichlet = {{"bottom", DirichletCondition::Components::normal, {c(0), c(0)}, {}}};
  s.loads = {{"top", {c(0), c(-1e5)}, {}, false}};
  s.no_outflow = {"top"};
  s.pressures = {{"left", c(1e4), {}}};
  s.sections = {{"A-A", {0.005, 0}, {0.005, 1e-4}}};
  return s;
}

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "bench_poro", "usage: bench_poro [options]\n  times the poro layer's assembly and solve (bench/README.md)\n")) return 0;
  const std::string case_path = argc > 1 ? argv[1] : "cases/verify/layer_squeeze.yaml";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  LogSinks::set_stderr_level(LogLevel::warn);
  {
    const int nx = 200, ny = 20;
    PoroField f(leakage_layer(nx, ny));
    f.initialize(0);
    auto ts = Clock::now();
    NewtonReport rep = f.solve_step(0.05);
    const double solve_total = since(ts);
    auto t0 = Clock::now();
    for (int r = 0; r < repeats; ++r) f.assemble(true);
    const double tj = since(t0) / repeats;
    t0 = Clock::now();
    for (int r = 0; r < repeats; ++r) f.assemble(false);
    const double tr = since(t0) / repeats;
    const double cells = double(nx) * ny;
    std::printf("poro layer %d x %d cells (%d unknowns), paper's leakage parameters, 100 kPa, 2x2 Gauss\n", nx, ny,
                f.n_free_dofs());
    std::printf("  Jacobian + residual (AD, Dual<20>): %.4f s = %.0f cells/s\n", tj, cells / tj);
    std::printf("  residual only:                      %.4f s = %.0f cells/s\n", tr, cells / tr);
    std::printf(
        "  first step from rest: %d Newton iterations, %.3f s: assembly %.3f s (%.0f %%), "
        "MUMPS %.3f s (%.0f %%), other %.3f s\n",
        rep.iterations, solve_total, rep.assemble_s, 100 * rep.assemble_s / solve_total, rep.solve_s,
        100 * rep.solve_s / solve_total, solve_total - rep.assemble_s - rep.solve_s);
  }
  std::fflush(stdout);
  std::printf("\nfull layer_squeeze curves (13 stress levels, 15 ... 195 kPa), %s\n", case_path.c_str());
  std::printf("%-10s %8s %7s %8s %10s %10s %14s\n", "cells", "dt [s]", "steps", "unknowns", "newton", "wall [s]",
              "leak_rel_err");
  struct Variant {
    const char* cells;
    double dt;
  };
  for (Variant v : {Variant{"[50, 2]", 0.25}, Variant{"[100, 4]", 0.25}, Variant{"[100, 4]", 0.05},
                    Variant{"[200, 4]", 0.25}, Variant{"[100, 20]", 0.25}, Variant{"[200, 20]", 0.25}}) {
    std::vector<std::string> set = {std::string("bodies.layer.mesh.cells=") + v.cells,
                                    "time.step=" + std::to_string(v.dt)};
    cfg::CaseFile c = cfg::CaseFile::load(case_path, set, cfg::case_schema());
    const std::string dir_path = (std::filesystem::temp_directory_path() / "bench_poro_run").string();
    RunDirectory dir(dir_path);
    auto t0 = Clock::now();
    try {
      app::RunResult r = simulate_case(c, dir, "");
      std::printf("%-10s %8.3f %7d %8ld %10d %10.2f %14.3e\n", v.cells, v.dt, r.steps, r.dofs, r.newton_iterations,
                  r.wall_s, r.metrics["leak_rel_err_max"]);
    } catch (const std::exception& e) {
      // A failing variant is a result too (docs/poro.md, limitations): print where it stopped.
      std::string what = e.what();
      std::printf("%-10s %8.3f  failed after %.1f s: %s\n", v.cells, v.dt, since(t0),
                  what.substr(0, what.find('\n')).c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}

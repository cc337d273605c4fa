// The fluid's cost against its accuracy: Schaefer-Turek 2D-1 at several resolutions around the
// cylinder (a work-precision table: unknowns, wall time, drag/lift/dp errors), the split of the
// time into cut geometry, assembly and linear solves, and MUMPS against GMRES + ILU(3).
// Usage: bench_fluid [CASE=cases/verify/schaefer_turek_2d1.yaml] [max_n=160]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "base/cli.hpp"
#include "base/log.hpp"
#include "config/case_schema.hpp"
#include "fluid_solver/run_case.hpp"

using namespace asperity;

namespace {
// The case's grid with n cells across [0.1, 0.35] around the cylinder, graded away from it.
std::vector<std::string> grid_overrides(int n) {
  const int m = n * 4 / 5;
  return {"bodies.fluid.grid.x=[{to: 0.1, cells: " + std::to_string(n / 4) + ", grading: 0.25}, {to: 0.35, cells: " +
              std::to_string(n) + "}, {to: 2.2, cells: " + std::to_string(n * 3 / 2) + ", grading: 16}]",
          "bodies.fluid.grid.y=[{to: 0.1, cells: " + std::to_string(n / 4) + ", grading: 0.25}, {to: 0.3, cells: " +
              std::to_string(m) + "}, {to: 0.41, cells: " + std::to_string(n / 4) + ", grading: 4}]"};
}
}  // namespace

int main(int argc, char** argv) {
  if (asperity::answered_help_or_version(argc, argv, "bench_fluid", "usage: bench_fluid [options]\n  times the CutFEM fluid on Schaefer-Turek 2D-1 (bench/README.md)\n")) return 0;
  const std::string case_path = argc > 1 ? argv[1] : "cases/verify/schaefer_turek_2d1.yaml";
  const int max_n = argc > 2 ? std::atoi(argv[2]) : 160;
  LogSinks::set_stderr_level(LogLevel::warn);
  std::printf("Schaefer-Turek 2D-1 (Re = 20), cylinder cut from the grid; h = 0.25/n around it\n");
  std::printf("%5s %-12s %9s %8s %8s %8s %8s %10s %10s %10s\n", "n", "solver", "unknowns", "wall[s]", "geom[s]",
              "asm[s]", "solve[s]", "drag_err", "lift_err", "dp_err");
  for (int n = 40; n <= max_n; n *= 2) {
    for (const char* solver : {"direct", "gmres+ilu3"}) {
      std::vector<std::string> set = grid_overrides(n);
      if (std::string(solver) != "direct")
        set.insert(set.end(), {"time.linear_solver.method=gmres", "time.linear_solver.preconditioner=ilu",
                               "time.linear_solver.ilu_levels=3", "time.linear_solver.restart=200"});
      try {
        cfg::CaseFile c = cfg::CaseFile::load(case_path, set, cfg::case_schema());
        RunDirectory dir((std::filesystem::temp_directory_path() / "bench_fluid_run").string());
        app::RunResult r = fluid::simulate_case(c, dir, "");
        std::printf("%5d %-12s %9ld %8.2f %8.2f %8.2f %8.2f %10.2e %10.2e %10.2e\n", n, solver, r.dofs, r.wall_s,
                    r.metrics["geometry_s"], r.assemble_s, r.solve_s, r.metrics["drag_rel_error"],
                    r.metrics["lift_rel_error"], r.metrics["dp_rel_error"]);
      } catch (const std::exception& e) {
        std::string what = e.what();
        std::printf("%5d %-12s failed: %s\n", n, solver, what.substr(0, what.find('\n')).c_str());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}

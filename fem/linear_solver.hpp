#pragma once
// Linear solves with PETSc KSP: a direct factorisation (MUMPS LU; symbolic factorisation reused
// while the pattern is unchanged) or a preconditioned Krylov method for large systems.
#include <petscksp.h>

#include <span>
#include <string>
#include <vector>

namespace asperity {

struct LinearSolverOptions {
  std::string method = "direct";        // direct | gmres | cg
  std::string preconditioner = "gamg";  // for Krylov methods: gamg | ilu | jacobi | hypre
  double rtol = 1e-10;
  int max_iterations = 2000;
  int ilu_levels = 0;  // ILU(k) fill levels
  int restart = 30;    // GMRES restart
};

class LinearSolver {
 public:
  explicit LinearSolver(LinearSolverOptions options = {});
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  // Solves A x = b. Throws SolverError with a hint when the solve fails (singular matrix, ...).
  void solve(Mat A, std::span<const double> b, std::span<double> x);
  int last_iterations() const { return iterations_; }
  // A^-1 e_c for the unit vectors of the given unknowns: n x columns.size() values, column-major.
  // Direct: one multi-right-hand-side solve on the factors (BLAS-3 in MUMPS); Krylov: one solve each.
  std::vector<double> solve_unit_columns(Mat A, int n, std::span<const int> columns);

 private:
  LinearSolverOptions options_;
  KSP ksp_ = nullptr;
  Vec b_ = nullptr, x_ = nullptr;
  int n_ = -1, iterations_ = 0;
};

}  // namespace asperity

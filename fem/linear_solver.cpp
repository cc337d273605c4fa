#include "fem/linear_solver.hpp"

#include <algorithm>

#include "fem/petsc.hpp"

namespace asperity {

LinearSolver::LinearSolver(LinearSolverOptions options) : options_(std::move(options)) {
  ensure_petsc();
  ASP_PETSC(KSPCreate(PETSC_COMM_SELF, &ksp_));
  PC pc;
  ASP_PETSC(KSPGetPC(ksp_, &pc));
  if (options_.method == "direct") {
    ASP_PETSC(KSPSetType(ksp_, KSPPREONLY));
    ASP_PETSC(PCSetType(pc, PCLU));
    ASP_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  } else {
    ASP_PETSC(KSPSetType(ksp_, options_.method == "cg" ? KSPCG : KSPGMRES));
    ASP_PETSC(PCSetType(pc, options_.preconditioner.c_str()));
    ASP_PETSC(KSPSetTolerances(ksp_, options_.rtol, 1e-300, PETSC_DEFAULT, options_.max_iterations));
    if (options_.method == "gmres") ASP_PETSC(KSPGMRESSetRestart(ksp_, options_.restart));
    if (options_.preconditioner == "ilu") ASP_PETSC(PCFactorSetLevels(pc, options_.ilu_levels));
  }
  ASP_PETSC(KSPSetErrorIfNotConverged(ksp_, PETSC_FALSE));
  ASP_PETSC(KSPSetFromOptions(ksp_));  // PETSC_OPTIONS may tune the solver (e.g. -mat_mumps_icntl_7 5)
}

LinearSolver::~LinearSolver() {
  if (b_) VecDestroy(&b_);
  if (x_) VecDestroy(&x_);
  if (ksp_) KSPDestroy(&ksp_);
}

void LinearSolver::solve(Mat A, std::span<const double> b, std::span<double> x) {
  int n = int(b.size());
  if (n != n_ && n_ >= 0) {
    // A system of another size (a CutFEM re-cut changed the unknowns): forget the old factors.
    ASP_PETSC(KSPReset(ksp_));
  }
  if (n != n_) {
    if (b_) VecDestroy(&b_);
    if (x_) VecDestroy(&x_);
    ASP_PETSC(VecCreateSeq(PETSC_COMM_SELF, n, &b_));
    ASP_PETSC(VecDuplicate(b_, &x_));
    n_ = n;
  }
  PetscScalar* p;
  ASP_PETSC(VecGetArray(b_, &p));
  std::copy(b.begin(), b.end(), p);
  ASP_PETSC(VecRestoreArray(b_, &p));
  ASP_PETSC(KSPSetOperators(ksp_, A, A));
  PetscErrorCode err = KSPSolve(ksp_, b_, x_);
  KSPConvergedReason reason;
  KSPGetConvergedReason(ksp_, &reason);
  PCFailedReason pc_reason = PC_NOERROR;
  PC pc;
  KSPGetPC(ksp_, &pc);
  PCGetFailedReason(pc, &pc_reason);
  if (err != 0 && pc_reason == PC_NOERROR) petsc_check(err, "KSPSolve", __FILE__, __LINE__);
  if (err != 0 || reason < 0 || pc_reason != PC_NOERROR) {
    if (pc_reason == PC_FACTOR_STRUCT_ZEROPIVOT || pc_reason == PC_FACTOR_NUMERIC_ZEROPIVOT)
      throw SolverError(
          "the linear system is singular (zero pivot in the factorisation); usually a body is not "
          "held against rigid-body motion: add displacement conditions, or a mass (density and a "
          "dynamic time integrator)");
    if (options_.method == "direct")
      throw SolverError("the direct linear solve failed (" + std::string(KSPConvergedReasons[reason]) +
                        ", preconditioner status " + std::to_string(int(pc_reason)) + ")");
    throw SolverError("the iterative linear solver did not converge (" + std::string(KSPConvergedReasons[reason]) +
                      "); try linear_solver: direct, or another preconditioner");
  }
  PetscInt its;
  KSPGetIterationNumber(ksp_, &its);
  iterations_ = int(its);
  const PetscScalar* q;
  ASP_PETSC(VecGetArrayRead(x_, &q));
  std::copy(q, q + n, x.begin());
  ASP_PETSC(VecRestoreArrayRead(x_, &q));
}

std::vector<double> LinearSolver::solve_unit_columns(Mat A, int n, std::span<const int> columns) {
  const size_t m = columns.size();
  std::vector<double> X(size_t(n) * m, 0.0);
  if (m == 0) return X;
  if (options_.method != "direct") {
    std::vector<double> e(size_t(n), 0.0);
    for (size_t c = 0; c < m; ++c) {
      e[size_t(columns[c])] = 1;
      solve(A, e, std::span<double>(X.data() + c * size_t(n), size_t(n)));
      e[size_t(columns[c])] = 0;
    }
    return X;
  }
  std::vector<double> dummy(size_t(n), 0.0), first(dummy.size());
  solve(A, dummy, first);  // sets up (or keeps) the factors of A
  // In blocks of columns: the dense right-hand sides and solutions are n x block each.
  const size_t block = 64;
  for (size_t c0 = 0; c0 < m; c0 += block) {
    const size_t mb = std::min(block, m - c0);
    Mat B, Y;
    ASP_PETSC(MatCreateSeqDense(PETSC_COMM_SELF, n, PetscInt(mb), nullptr, &B));
    ASP_PETSC(MatCreateSeqDense(PETSC_COMM_SELF, n, PetscInt(mb), nullptr, &Y));
    for (size_t c = 0; c < mb; ++c) ASP_PETSC(MatSetValue(B, columns[c0 + c], PetscInt(c), 1.0, INSERT_VALUES));
    ASP_PETSC(MatAssemblyBegin(B, MAT_FINAL_ASSEMBLY));
    ASP_PETSC(MatAssemblyEnd(B, MAT_FINAL_ASSEMBLY));
    const PetscErrorCode err = KSPMatSolve(ksp_, B, Y);
    if (err == 0) {
      const PetscScalar* y;
      ASP_PETSC(MatDenseGetArrayRead(Y, &y));
      std::copy(y, y + size_t(n) * mb, X.begin() + std::ptrdiff_t(c0 * size_t(n)));
      ASP_PETSC(MatDenseRestoreArrayRead(Y, &y));
    }
    MatDestroy(&B);
    MatDestroy(&Y);
    if (err != 0) petsc_check(err, "KSPMatSolve", __FILE__, __LINE__);
  }
  return X;
}

}  // namespace asperity

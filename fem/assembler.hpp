#pragma once
// Scatter of element matrices and vectors into the global system of free unknowns (a PETSc
// sequential AIJ matrix and a residual vector). The sparsity pattern is built once from the cell
// dof lists; element entries of cells whose dofs are all "simple" go straight to precomputed CSR
// positions, so a scatter costs one add per entry. Cells touching mixed-constraint nodes are
// transformed with T (u = T s + g) first.
#include <petscmat.h>

#include <span>
#include <vector>

#include "fem/dof_map.hpp"

namespace asperity {

class Assembler {
 public:
  // cell_dofs[c] lists the physical dofs of patch c: a cell, or any group of dofs that couple
  // (two cells sharing a face, for face terms); patches may differ in length.
  Assembler(const DofMap& dofs, std::vector<std::vector<int>> cell_dofs);
  ~Assembler();
  Assembler(const Assembler&) = delete;
  Assembler& operator=(const Assembler&) = delete;

  int n_free() const { return n_free_; }
  int n_local() const { return n_local_; }  // length of the first patch
  const std::vector<int>& cell_dofs(int c) const { return cell_dofs_[size_t(c)]; }

  // Zeroes the matrix values (if with_matrix) and the residual.
  void begin(bool with_matrix);
  // Ke is n x n row-major for the patch's n dofs (may be null for residual only), Re has n entries.
  void add_cell(int cell, const double* Ke, const double* Re);
  // Adds to arbitrary physical dofs (boundary terms); Ke is n x n row-major or null.
  void add_dofs(std::span<const int> dofs, const double* Ke, const double* Re);
  // Hands the values to PETSc (bumps the matrix state so solvers refactor).
  void end();

  Mat matrix() const { return A_; }
  std::span<const double> residual() const { return residual_; }
  std::span<double> residual_mutable() { return residual_; }
  long nonzeros() const { return long(col_.size()); }

 private:
  void add_general(std::span<const int> dofs, const double* Ke, const double* Re);
  int position(int row, int col) const;  // CSR index of (row, col); -1 if absent

  const DofMap& dofs_;
  std::vector<std::vector<int>> cell_dofs_;
  int n_free_, n_local_;
  std::vector<PetscInt> rowptr_, col_;
  std::vector<int> cell_pos_;       // per simple patch: n^2 CSR positions (-1 = dropped)
  std::vector<size_t> pos_offset_;  // start of each patch's block in cell_pos_
  std::vector<char> cell_simple_;
  std::vector<double> residual_;
  Mat A_ = nullptr;
  PetscScalar* values_ = nullptr;  // valid between begin(true) and end()
  bool with_matrix_ = false;
};

}  // namespace asperity

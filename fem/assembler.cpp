#include "fem/assembler.hpp"

#include <algorithm>

#include "fem/petsc.hpp"

namespace asperity {

Assembler::Assembler(const DofMap& dofs, std::vector<std::vector<int>> cell_dofs)
    : dofs_(dofs), cell_dofs_(std::move(cell_dofs)), n_free_(dofs.n_free()) {
  ensure_petsc();
  n_local_ = cell_dofs_.empty() ? 0 : int(cell_dofs_.front().size());
  // Free unknowns each cell touches, through T.
  std::vector<std::vector<int>> rows{size_t(n_free_)};
  std::vector<std::pair<int, double>> terms;
  std::vector<int> touched;
  cell_simple_.assign(cell_dofs_.size(), 1);
  for (size_t c = 0; c < cell_dofs_.size(); ++c) {
    touched.clear();
    for (int d : cell_dofs_[c]) {
      if (dofs_.free_index(d) == DofMap::kMixed) cell_simple_[c] = 0;
      dofs_.dof_terms(d, terms);
      for (auto [f, w] : terms) touched.push_back(f);
    }
    for (int r : touched) rows[size_t(r)].insert(rows[size_t(r)].end(), touched.begin(), touched.end());
  }
  rowptr_.assign(size_t(n_free_) + 1, 0);
  for (int r = 0; r < n_free_; ++r) {
    auto& row = rows[size_t(r)];
    row.push_back(r);  // keep the diagonal even if nothing couples to it
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    rowptr_[size_t(r) + 1] = rowptr_[size_t(r)] + PetscInt(row.size());
  }
  col_.reserve(size_t(rowptr_.back()));
  for (auto& row : rows) {
    col_.insert(col_.end(), row.begin(), row.end());
    std::vector<int>().swap(row);
  }
  // Precomputed CSR positions of every entry of every simple patch.
  pos_offset_.assign(cell_dofs_.size() + 1, 0);
  for (size_t c = 0; c < cell_dofs_.size(); ++c)
    pos_offset_[c + 1] = pos_offset_[c] + cell_dofs_[c].size() * cell_dofs_[c].size();
  cell_pos_.assign(pos_offset_.back(), -1);
  for (size_t c = 0; c < cell_dofs_.size(); ++c) {
    if (!cell_simple_[c]) continue;
    const auto& cd = cell_dofs_[c];
    const int nl = int(cd.size());
    for (int i = 0; i < nl; ++i) {
      int r = dofs_.free_index(cd[size_t(i)]);
      if (r < 0) continue;
      for (int j = 0; j < nl; ++j) {
        int k = dofs_.free_index(cd[size_t(j)]);
        if (k >= 0) cell_pos_[pos_offset_[c] + size_t(i * nl + j)] = position(r, k);
      }
    }
  }
  ASP_PETSC(MatCreate(PETSC_COMM_SELF, &A_));
  ASP_PETSC(MatSetSizes(A_, n_free_, n_free_, n_free_, n_free_));
  ASP_PETSC(MatSetType(A_, MATSEQAIJ));
  ASP_PETSC(MatSeqAIJSetPreallocationCSR(A_, rowptr_.data(), col_.data(), nullptr));
  ASP_PETSC(MatSetOption(A_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  residual_.assign(size_t(n_free_), 0.0);
}

Assembler::~Assembler() {
  if (A_) MatDestroy(&A_);
}

int Assembler::position(int row, int col) const {
  auto b = col_.begin() + rowptr_[size_t(row)], e = col_.begin() + rowptr_[size_t(row) + 1];
  auto it = std::lower_bound(b, e, col);
  return (it != e && *it == col) ? int(it - col_.begin()) : -1;
}

void Assembler::begin(bool with_matrix) {
  with_matrix_ = with_matrix;
  std::fill(residual_.begin(), residual_.end(), 0.0);
  if (with_matrix) {
    ASP_PETSC(MatSeqAIJGetArray(A_, &values_));
    std::fill(values_, values_ + col_.size(), 0.0);
  }
}

void Assembler::add_cell(int cell, const double* Ke, const double* Re) {
  const auto& cd = cell_dofs_[size_t(cell)];
  if (!cell_simple_[size_t(cell)]) return add_general(cd, Ke, Re);
  const int nl = int(cd.size());
  if (Re)
    for (int i = 0; i < nl; ++i) {
      int r = dofs_.free_index(cd[size_t(i)]);
      if (r >= 0) residual_[size_t(r)] += Re[i];
    }
  if (Ke && with_matrix_) {
    const int* pos = cell_pos_.data() + pos_offset_[size_t(cell)];
    const int nl2 = nl * nl;
    for (int k = 0; k < nl2; ++k)
      if (pos[k] >= 0) values_[pos[k]] += Ke[k];
  }
}

void Assembler::add_dofs(std::span<const int> dofs, const double* Ke, const double* Re) {
  add_general(dofs, Ke, Re);
}

void Assembler::add_general(std::span<const int> dofs, const double* Ke, const double* Re) {
  const size_t n = dofs.size();
  std::vector<std::vector<std::pair<int, double>>> terms(n);
  for (size_t i = 0; i < n; ++i) dofs_.dof_terms(dofs[i], terms[i]);
  for (size_t i = 0; i < n; ++i)
    for (auto [r, wi] : terms[i]) {
      if (Re) residual_[size_t(r)] += wi * Re[i];
      if (!Ke || !with_matrix_) continue;
      for (size_t j = 0; j < n; ++j)
        for (auto [k, wj] : terms[j]) {
          int p = position(r, k);
          if (p < 0) throw std::logic_error("Assembler: entry outside the sparsity pattern");
          values_[p] += wi * wj * Ke[i * n + j];
        }
    }
}

void Assembler::end() {
  if (with_matrix_) {
    ASP_PETSC(MatSeqAIJRestoreArray(A_, &values_));
    values_ = nullptr;
    ASP_PETSC(MatAssemblyBegin(A_, MAT_FINAL_ASSEMBLY));
    ASP_PETSC(MatAssemblyEnd(A_, MAT_FINAL_ASSEMBLY));
  }
  with_matrix_ = false;
}

}  // namespace asperity

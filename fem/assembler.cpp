#include "fem/assembler.hpp"

#include <algorithm>

#include "fem/petsc.hpp"

namespace asperity {

Assembler::Assembler(const DofMap& dofs, std::vector<std::vector<int>> cell_dofs)
    : dofs_(dofs), cell_dofs_(std::move(cell_dofs)), n_free_(dofs.n_free()) {
  ensure_petsc();
  n_local_ = cell_dofs_.empty() ? 0 : int(cell_dofs_.front().size());
  // Free unknowns each patch touches (through T), and for each free unknown the patches that
  // touch it: the rows then come from a marker pass, without sorting all n^2 pairs of a patch.
  const size_t np = cell_dofs_.size();
  std::vector<size_t> touched_ptr(np + 1, 0);
  std::vector<int> touched;
  std::vector<std::pair<int, double>> terms;
  std::vector<int> mark(size_t(n_free_), -1), count(size_t(n_free_) + 1, 0);
  cell_simple_.assign(np, 1);
  for (size_t c = 0; c < np; ++c) {
    for (int d : cell_dofs_[c]) {
      if (dofs_.free_index(d) == DofMap::kMixed) cell_simple_[c] = 0;
      dofs_.dof_terms(d, terms);
      for (auto [f, w] : terms)
        if (mark[size_t(f)] != int(c)) mark[size_t(f)] = int(c), touched.push_back(f), ++count[size_t(f) + 1];
    }
    touched_ptr[c + 1] = touched.size();
  }
  std::vector<size_t> inc_ptr(size_t(n_free_) + 1, 0);
  for (int r = 0; r < n_free_; ++r) inc_ptr[size_t(r) + 1] = inc_ptr[size_t(r)] + size_t(count[size_t(r) + 1]);
  std::vector<int> incident(inc_ptr.back());
  {
    std::vector<size_t> fill(inc_ptr.begin(), inc_ptr.end() - 1);
    for (size_t c = 0; c < np; ++c)
      for (size_t t = touched_ptr[c]; t < touched_ptr[c + 1]; ++t) incident[fill[size_t(touched[t])]++] = int(c);
  }
  std::fill(mark.begin(), mark.end(), -1);
  rowptr_.assign(size_t(n_free_) + 1, 0);
  col_.clear();
  for (int r = 0; r < n_free_; ++r) {
    const size_t begin = col_.size();
    col_.push_back(r);  // keep the diagonal even if nothing couples to it
    mark[size_t(r)] = r;
    for (size_t i = inc_ptr[size_t(r)]; i < inc_ptr[size_t(r) + 1]; ++i) {
      const size_t c = size_t(incident[i]);
      for (size_t t = touched_ptr[c]; t < touched_ptr[c + 1]; ++t)
        if (mark[size_t(touched[t])] != r) mark[size_t(touched[t])] = r, col_.push_back(touched[t]);
    }
    std::sort(col_.begin() + long(begin), col_.end());
    rowptr_[size_t(r) + 1] = PetscInt(col_.size());
  }
  // Precomputed CSR positions of every entry of every simple patch, row by row through a dense
  // map from column to position (every column of a patch touching row r is in row r).
  pos_offset_.assign(np + 1, 0);
  for (size_t c = 0; c < np; ++c) pos_offset_[c + 1] = pos_offset_[c] + cell_dofs_[c].size() * cell_dofs_[c].size();
  cell_pos_.assign(pos_offset_.back(), -1);
  std::vector<int>& position_in_row = mark;
  for (int r = 0; r < n_free_; ++r) {
    for (PetscInt k = rowptr_[size_t(r)]; k < rowptr_[size_t(r) + 1]; ++k)
      position_in_row[size_t(col_[size_t(k)])] = int(k);
    for (size_t i = inc_ptr[size_t(r)]; i < inc_ptr[size_t(r) + 1]; ++i) {
      const size_t c = size_t(incident[i]);
      if (!cell_simple_[c]) continue;
      const auto& cd = cell_dofs_[c];
      const size_t nl = cd.size();
      for (size_t a = 0; a < nl; ++a) {
        if (dofs_.free_index(cd[a]) != r) continue;
        for (size_t b = 0; b < nl; ++b) {
          const int k = dofs_.free_index(cd[b]);
          if (k >= 0) cell_pos_[pos_offset_[c] + a * nl + b] = position_in_row[size_t(k)];
        }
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

void Assembler::add_dofs(std::span<const int> dofs, const double* Ke, const double* Re) { add_general(dofs, Ke, Re); }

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

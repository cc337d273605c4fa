#pragma once
// Q1 (multilinear) shape functions on the reference cell and their physical gradients at the
// quadrature points of one cell.
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "fem/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/quadrature.hpp"

namespace asperity {

template <int dim>
struct Q1 {
  static constexpr int n = 1 << dim;
  using Point = Eigen::Matrix<double, dim, 1>;
  using Values = Eigen::Matrix<double, n, 1>;
  using Gradients = Eigen::Matrix<double, dim, n>;  // column a = grad N_a

  static Values values(const Point& xi) {
    Values N;
    for (int a = 0; a < n; ++a) {
      double v = 1;
      for (int d = 0; d < dim; ++d) v *= 0.5 * (1 + xi[d] * ReferenceCell<dim>::vertex[a][d]);
      N[a] = v;
    }
    return N;
  }
  static Gradients reference_gradients(const Point& xi) {
    Gradients G;
    for (int a = 0; a < n; ++a)
      for (int d = 0; d < dim; ++d) {
        double v = 1;
        for (int e = 0; e < dim; ++e) {
          double s = ReferenceCell<dim>::vertex[a][e];
          v *= e == d ? 0.5 * s : 0.5 * (1 + xi[e] * s);
        }
        G(d, a) = v;
      }
    return G;
  }
};

// Shape data of one cell at every quadrature point: physical gradients and JxW. Reference values
// and gradients are computed once per rule; reinit() maps them to a cell.
template <int dim>
class CellValues {
 public:
  static constexpr int n = Q1<dim>::n;
  using Point = Eigen::Matrix<double, dim, 1>;
  using Coords = Eigen::Matrix<double, dim, n>;  // column a = node a

  explicit CellValues(const QuadratureRule<dim>& rule) : rule_(rule) {
    for (const auto& p : rule.points) {
      N_.push_back(Q1<dim>::values(p));
      dN_ref_.push_back(Q1<dim>::reference_gradients(p));
    }
    dN_.resize(rule.points.size());
    JxW_.resize(rule.points.size());
  }
  // Throws InvertedElementError if the map from the reference cell is not orientation-preserving.
  void reinit(const Coords& X, int cell_id) {
    for (size_t q = 0; q < N_.size(); ++q) {
      Eigen::Matrix<double, dim, dim> J = X * dN_ref_[q].transpose();
      double det = J.determinant();
      if (!(det > 0)) throw InvertedElementError(cell_id, int(q), det);
      dN_[q] = J.transpose().inverse() * dN_ref_[q];
      JxW_[q] = det * rule_.weights[q];
    }
  }
  int n_points() const { return int(N_.size()); }
  const typename Q1<dim>::Values& N(int q) const { return N_[size_t(q)]; }
  const typename Q1<dim>::Gradients& dN(int q) const { return dN_[size_t(q)]; }
  double JxW(int q) const { return JxW_[size_t(q)]; }
  Point point(const Coords& X, int q) const { return X * N_[size_t(q)]; }

 private:
  QuadratureRule<dim> rule_;
  std::vector<typename Q1<dim>::Values> N_;
  std::vector<typename Q1<dim>::Gradients> dN_ref_;
  std::vector<typename Q1<dim>::Gradients> dN_;
  std::vector<double> JxW_;
};

template <int dim>
typename CellValues<dim>::Coords cell_coords(const Mesh<dim>& m, int c) {
  typename CellValues<dim>::Coords X;
  for (int a = 0; a < Q1<dim>::n; ++a) X.col(a) = m.nodes[size_t(m.cells[size_t(c)][size_t(a)])];
  return X;
}

}  // namespace asperity

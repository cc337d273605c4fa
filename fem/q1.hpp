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

// Values and physical gradients at one reference point xi of a cell with nodes X, and the
// Jacobian determinant of the map there. Throws InvertedElementError (cell_id, point) if the map
// is not orientation-preserving at xi.
template <int dim>
struct PointShape {
  typename Q1<dim>::Values N;
  typename Q1<dim>::Gradients dN;
  double det = 0;
};
template <int dim>
PointShape<dim> shape_at(const Eigen::Matrix<double, dim, Q1<dim>::n>& X, const typename Q1<dim>::Point& xi,
                         int cell_id, int point = -1) {
  PointShape<dim> s;
  s.N = Q1<dim>::values(xi);
  const typename Q1<dim>::Gradients G = Q1<dim>::reference_gradients(xi);
  const Eigen::Matrix<double, dim, dim> J = X * G.transpose();
  s.det = J.determinant();
  if (!(s.det > 0)) throw InvertedElementError(cell_id, point, s.det);
  s.dN = J.transpose().inverse() * G;
  return s;
}

// The reference point of physical point P in a convex cell with nodes X (Newton on the Q1 map).
template <int dim>
typename Q1<dim>::Point reference_point(const Eigen::Matrix<double, dim, Q1<dim>::n>& X,
                                        const Eigen::Matrix<double, dim, 1>& P) {
  typename Q1<dim>::Point xi = Q1<dim>::Point::Zero();
  for (int it = 0; it < 30; ++it) {
    const Eigen::Matrix<double, dim, 1> r = X * Q1<dim>::values(xi) - P;
    const Eigen::Matrix<double, dim, dim> J = X * Q1<dim>::reference_gradients(xi).transpose();
    const typename Q1<dim>::Point dx = J.inverse() * r;
    xi -= dx;
    if (dx.norm() < 1e-14) break;
  }
  return xi;
}

// Q1 on an axis-aligned box [lo, hi] (a structured grid's cell) at any physical point x: the
// affine special case, without a Jacobian to invert (the cut fluid's hot path). Nodes
// counter-clockwise from lo.
struct BoxShape {
  double N[4];
  double dN[4][2];
};
inline BoxShape box_shape(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = hi - lo;
  const double s = (x.x() - lo.x()) / d.x(), t = (x.y() - lo.y()) / d.y();
  BoxShape sh;
  const double Ns[4] = {1 - s, s, s, 1 - s}, Nt[4] = {1 - t, 1 - t, t, t};
  const double dNs[4] = {-1, 1, 1, -1}, dNt[4] = {-1, -1, 1, 1};
  for (int a = 0; a < 4; ++a) {
    sh.N[a] = Ns[a] * Nt[a];
    sh.dN[a][0] = dNs[a] * Nt[a] / d.x();
    sh.dN[a][1] = Ns[a] * dNt[a] / d.y();
  }
  return sh;
}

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

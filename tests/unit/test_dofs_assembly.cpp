#include <gtest/gtest.h>

#include <cmath>

#include "fem/assembler.hpp"
#include "fem/dof_map.hpp"
#include "fem/petsc.hpp"

using namespace asperity;

TEST(DofMap, ComponentAndNormalConstraints) {
  DofMap d(3, 2);
  int a = d.constrain_component(0, 0, 1.5);
  d.constrain_component(0, 1, -2.0);
  Eigen::Vector2d n(1, 1);
  int b = d.constrain_direction(1, n, 0.5);  // n . u = 0.5, tangential part free
  d.constrain_component(2, 1, 0.0);
  d.constrain_direction(2, Eigen::Vector2d(0, -1), 3.0);  // same direction: replaces, -u_y = 3
  d.finalize();
  EXPECT_EQ(d.n_free(), 1 + 1);  // node 1 tangential, node 2 x
  std::vector<double> u(6, 0.0);
  u[2] = 4, u[3] = 0;  // node 1 before constraints
  d.apply_constraints(u);
  EXPECT_DOUBLE_EQ(u[0], 1.5);
  EXPECT_DOUBLE_EQ(u[1], -2.0);
  EXPECT_NEAR((u[2] + u[3]) / std::sqrt(2.0), 0.5, 1e-14);                 // normal part prescribed
  EXPECT_NEAR((u[2] - u[3]) / std::sqrt(2.0), 4 / std::sqrt(2.0), 1e-14);  // tangential kept
  EXPECT_DOUBLE_EQ(u[5], -3.0);
  d.set_value(a, 7.0);
  d.set_value(b, 0.0);
  d.apply_constraints(u);
  EXPECT_DOUBLE_EQ(u[0], 7.0);
  EXPECT_NEAR(u[2] + u[3], 0.0, 1e-14);
  // add_free moves only along free directions; restrict is its transpose.
  std::vector<double> s = {1.0, 2.0};
  std::vector<double> u2 = u;
  d.add_free(u2, s);
  EXPECT_NEAR(u2[2] + u2[3] - (u[2] + u[3]), 0.0, 1e-14);
  std::vector<double> r = {1, 2, 3, 4, 5, 6}, rf(2);
  d.restrict(r, rf);
  double lhs = 0, rhs = 0;
  for (int i = 0; i < 6; ++i) lhs += r[size_t(i)] * (u2[size_t(i)] - u[size_t(i)]);
  for (int i = 0; i < 2; ++i) rhs += rf[size_t(i)] * s[size_t(i)];
  EXPECT_NEAR(lhs, rhs, 1e-13);
}

// The CSR fast path and the general (mixed-constraint) path give the same matrix as a dense
// assembly of T^T K T.
TEST(Assembler, MatchesDenseConstrainedAssembly) {
  // 1D chain of 4 nodes, 2 components, three "cells" of two nodes each.
  DofMap d(4, 2);
  d.constrain_component(0, 0);
  d.constrain_component(0, 1);
  d.constrain_direction(2, Eigen::Vector2d(0.6, 0.8));
  d.finalize();
  std::vector<std::vector<int>> cells = {{0, 1, 2, 3}, {2, 3, 4, 5}, {4, 5, 6, 7}};
  Assembler A(d, cells);
  Eigen::Matrix4d Ke;
  Ke << 4, -1, -2, 0.5, -1, 3, 0.25, -1, -2, 0.25, 5, -1, 0.5, -1, -1, 6;
  Eigen::Vector4d Re(1, -2, 3, -4);
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> K = Ke;
  A.begin(true);
  for (int c = 0; c < 3; ++c) A.add_cell(c, K.data(), Re.data());
  A.end();
  // Dense reference: T maps free to physical.
  const int nf = d.n_free();
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(8, nf);
  std::vector<std::pair<int, double>> terms;
  for (int p = 0; p < 8; ++p) {
    d.dof_terms(p, terms);
    for (auto [f, w] : terms) T(p, f) = w;
  }
  Eigen::MatrixXd Kfull = Eigen::MatrixXd::Zero(8, 8);
  Eigen::VectorXd Rfull = Eigen::VectorXd::Zero(8);
  for (const auto& c : cells)
    for (int i = 0; i < 4; ++i) {
      Rfull[c[size_t(i)]] += Re[i];
      for (int j = 0; j < 4; ++j) Kfull(c[size_t(i)], c[size_t(j)]) += Ke(i, j);
    }
  Eigen::MatrixXd Kref = T.transpose() * Kfull * T;
  Eigen::VectorXd Rref = T.transpose() * Rfull;
  for (int i = 0; i < nf; ++i) {
    EXPECT_NEAR(A.residual()[size_t(i)], Rref[i], 1e-13);
    for (int j = 0; j < nf; ++j) {
      PetscScalar v = 0;
      PetscInt r = i, c = j;
      MatGetValues(A.matrix(), 1, &r, 1, &c, &v);
      EXPECT_NEAR(v, Kref(i, j), 1e-13) << i << "," << j;
    }
  }
}

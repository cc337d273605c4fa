#pragma once
// A body's linearised answer on a boundary's nodal vectors (the contact broker's interface
// Newton): C[r][c] = d(displacement r)/d(nodal load c), row-major (2n)^2 over the nodes' two
// components, from the factors of the tangent K of R(x) = internal - loads:
//   K dx = -(dR/df) df,  du = (du/dx) dx,
// with load_rows(node, component) the rows of R a load enters and their d(row)/d(load), and
// free_terms(node, component) the unknowns the displacement is made of with d(u)/d(unknown).
// One multi-right-hand-side solve over the distinct rows the loads enter.
#include <petscmat.h>

#include <functional>
#include <utility>
#include <vector>

#include "fem/linear_solver.hpp"

namespace asperity {

using DofTerms = std::vector<std::pair<int, double>>;  // (unknown, coefficient)

using DofTermsOf = std::function<DofTerms(int node, int component)>;

std::vector<double> boundary_compliance(LinearSolver& solver, Mat K, int n_free, const std::vector<int>& nodes,
                                        const DofTermsOf& load_rows, const DofTermsOf& free_terms);

}  // namespace asperity

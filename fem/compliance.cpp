#include "fem/compliance.hpp"

namespace asperity {

std::vector<double> boundary_compliance(LinearSolver& solver, Mat K, int n_free, const std::vector<int>& nodes,
                                        const DofTermsOf& load_rows, const DofTermsOf& free_terms) {
  const size_t nf = size_t(n_free), n = 2 * nodes.size();
  std::vector<DofTerms> loads(n), responses(n);
  for (size_t k = 0; k < n; ++k) {
    loads[k] = load_rows(nodes[k / 2], int(k % 2));
    for (auto& [f, a] : loads[k]) a = -a;  // the right-hand side of K dx = -(dR/df) df
    responses[k] = free_terms(nodes[k / 2], int(k % 2));
  }
  std::vector<int> units, slot(nf, -1);
  for (const DofTerms& load : loads)
    for (const auto& [f, a] : load)
      if (slot[size_t(f)] < 0) slot[size_t(f)] = int(units.size()), units.push_back(f);
  const std::vector<double> X = solver.solve_unit_columns(K, n_free, units);
  std::vector<double> C(n * n, 0.0);
  for (size_t c = 0; c < n; ++c)
    for (const auto& [f, a] : loads[c]) {
      const double* x = X.data() + size_t(slot[size_t(f)]) * nf;
      for (size_t r = 0; r < n; ++r)
        for (const auto& [g, b] : responses[r]) C[r * n + c] += a * b * x[g];
    }
  return C;
}

}  // namespace asperity

#pragma once
// A body's interface compliance C (row-major, n x n) against central differences of its response
// x(f) to the interface forces around `load`: the largest |entry| and the largest |difference|.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

struct ComplianceCheck {
  double largest = 0, worst = 0;
};

inline ComplianceCheck check_compliance(const std::vector<double>& C, const std::vector<double>& load, double h,
                                        const std::function<std::vector<double>(const std::vector<double>&)>& x) {
  const size_t n = load.size();
  ComplianceCheck out;
  for (size_t c = 0; c < n; ++c) {
    std::vector<double> up = load, down = load;
    up[c] += h, down[c] -= h;
    const std::vector<double> xp = x(up), xm = x(down);
    for (size_t r = 0; r < n; ++r) {
      out.largest = std::max(out.largest, std::abs(C[r * n + c]));
      out.worst = std::max(out.worst, std::abs((xp[r] - xm[r]) / (2 * h) - C[r * n + c]));
    }
  }
  return out;
}

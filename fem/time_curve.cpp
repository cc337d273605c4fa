#include "fem/time_curve.hpp"

#include <algorithm>

namespace asperity {

TimeCurve::TimeCurve(std::vector<std::pair<double, double>> table) : table_(std::move(table)) {
  if (table_.empty()) throw UserError("a time curve table needs at least one (t, value) row");
  for (size_t i = 1; i < table_.size(); ++i)
    if (!(table_[i].first > table_[i - 1].first))
      throw UserError("time curve table: t must increase strictly (row " + std::to_string(i + 1) +
                      " has t = " + std::to_string(table_[i].first) + ")");
}

double TimeCurve::operator()(double t) const {
  if (table_.empty()) return expr_({t});
  if (t <= table_.front().first) return table_.front().second;
  if (t >= table_.back().first) return table_.back().second;
  auto hi = std::upper_bound(table_.begin(), table_.end(), t, [](double v, const auto& row) { return v < row.first; });
  auto lo = hi - 1;
  double w = (t - lo->first) / (hi->first - lo->first);
  return (1 - w) * lo->second + w * hi->second;
}

}  // namespace asperity

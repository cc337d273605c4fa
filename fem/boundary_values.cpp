#include "fem/boundary_values.hpp"

#include "base/errors.hpp"

namespace asperity {

std::vector<double> boundary_vectors(const Mesh<2>& m, const std::string& boundary, std::span<const double> v,
                                     int stride, int offset) {
  std::vector<double> out;
  for (int n : m.boundary_nodes(boundary))
    out.insert(out.end(), {v[size_t(stride * n + offset)], v[size_t(stride * n + offset + 1)]});
  return out;
}

void set_coupled_values(std::map<std::string, std::vector<double>>& coupled, const std::string& who,
                        const std::string& boundary, std::span<const double> values) {
  auto it = coupled.find(boundary);
  if (it == coupled.end()) throw UserError(who + ": boundary '" + boundary + "' does not take coupled displacements");
  if (values.size() != it->second.size())
    throw UserError("interface displacements on '" + boundary + "': expected " + std::to_string(it->second.size()) +
                    " values, got " + std::to_string(values.size()));
  it->second.assign(values.begin(), values.end());
}

}  // namespace asperity

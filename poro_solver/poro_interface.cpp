// The layer's coupling interface: the loads and prescribed values it takes on a boundary, the
// reactions it gives back, and its linearised answer there (for drivers with their own Newton and
// the contact broker's interface Newton).
#include "fem/boundary_values.hpp"
#include "fem/compliance.hpp"
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

std::vector<std::pair<int, double>> PoroField::free_terms(int node, int component) const {
  std::vector<std::pair<int, double>> t;
  dofs_.dof_terms(5 * node + component, t);
  for (auto& [f, w] : t) w *= free_col_scale_[size_t(f)];
  return t;
}

std::vector<std::pair<int, double>> PoroField::load_rows(int node, int component) const {
  // assemble: R_free += row scale * T^T (theta * (-load) + ...)
  std::vector<std::pair<int, double>> t;
  dofs_.dof_terms(5 * node + component, t);
  for (auto& [f, w] : t) w *= -row_theta(component) * free_row_scale_[size_t(f)];
  return t;
}

std::vector<double> PoroField::interface_compliance(const std::string& boundary) {
  assemble(true);  // the tangent at the converged state
  return boundary_compliance(
      solver_, assembler_->matrix(), dofs_.n_free(), setup_.mesh.boundary_nodes(boundary),
      [&](int node, int c) { return load_rows(node, c); }, [&](int node, int c) { return free_terms(node, c); });
}

void PoroField::set_interface_forces(const std::string& boundary, const std::string& source, Phase phase,
                                     std::span<const double> forces) {
  size_t n = setup_.mesh.boundary_nodes(boundary).size();
  if (forces.size() != 2 * n)
    throw UserError("interface forces on '" + boundary + "': expected " + std::to_string(2 * n) +
                    " values (2 per node), got " + std::to_string(forces.size()));
  interface_forces_[source] = {boundary, phase, std::vector<double>(forces.begin(), forces.end())};
}

void PoroField::set_interface_displacements(const std::string& boundary, std::span<const double> values) {
  set_coupled_values(external_values_, "layer '" + setup_.name + "'", boundary, values);
}

std::vector<double> PoroField::interface_reactions(const std::string& boundary) const {
  return boundary_vectors(setup_.mesh, boundary, G_global(t_new_), 5);
}

}  // namespace asperity::poro

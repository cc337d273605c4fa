// The poro layer's restart state: the accepted state of every unknown and quadrature point.
#include "poro_solver/poro_field.hpp"

namespace asperity::poro {

void PoroField::save_state(StateFile& s) const {
  s.put("t", t_);
  s.put("nodes", double(setup_.mesh.n_nodes()));
  s.put("mesh.nodes", flatten_points(setup_.mesh.nodes));
  s.put("x", x_old_);
  s.put("vs", vs_old_);
  s.put("G", G_old_);
  s.put("Jphi", Jphi_old_);
}

void PoroField::load_state(const StateFile& s) {
  const Mesh<2>& m = setup_.mesh;
  const std::vector<Vec2> xy = s.points<Vec2>("mesh.nodes");
  bool same = xy.size() == m.nodes.size();
  for (size_t n = 0; same && n < xy.size(); ++n) same = (xy[n] - m.nodes[n]).norm() <= 1e-12 * (1 + m.nodes[n].norm());
  if (!same)
    throw UserError("layer '" + setup_.name + "': the state file '" + s.path() + "' was written on another mesh (" +
                    std::to_string(xy.size()) + " nodes, this one has " + std::to_string(m.n_nodes()) +
                    "); a poro layer restarts on the mesh it stopped on");
  auto sized = [&](const char* name, size_t n) -> const std::vector<double>& {
    const std::vector<double>& v = s.get(name);
    if (v.size() != n) s.damaged(name, "holds " + std::to_string(v.size()) + " values, expected " + std::to_string(n));
    return v;
  };
  Checkpoint c{s.scalar("t"), sized("x", x_old_.size()), sized("vs", vs_old_.size()), sized("G", G_old_.size()),
               sized("Jphi", Jphi_old_.size())};
  restore(c);
}

}  // namespace asperity::poro

// The solid's restart state, and moving it onto another mesh of the same body.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solid_solver/solid_field.hpp"
#include "solid_solver/state_transfer.hpp"

namespace asperity::solid {
namespace {

// Boundary segments as node pairs, and the boundary's nodes in the order interface data use
// (Mesh::boundary_nodes: sorted), with the segments renumbered into it.
struct Segments {
  std::vector<int> nodes;
  std::vector<std::array<int, 2>> local;
};

Segments segments_of(const std::vector<std::array<int, 2>>& global) {
  Segments s;
  for (const auto& f : global) s.nodes.insert(s.nodes.end(), {f[0], f[1]});
  std::sort(s.nodes.begin(), s.nodes.end());
  s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
  auto index = [&](int n) { return int(std::lower_bound(s.nodes.begin(), s.nodes.end(), n) - s.nodes.begin()); };
  for (const auto& f : global) s.local.push_back({index(f[0]), index(f[1])});
  return s;
}

std::vector<std::array<int, 2>> facet_pairs(const Mesh<2>& m, const std::string& boundary) {
  std::vector<std::array<int, 2>> out;
  for (const auto& f : m.boundary(boundary)) {
    const auto n = m.facet_nodes(f);
    out.push_back({n[0], n[1]});
  }
  return out;
}

}  // namespace

void SolidField::save_state(StateFile& s) const {
  const Mesh<2>& m = setup_.mesh;
  s.put("t", t_);
  s.put("nodes", double(m.n_nodes()));
  s.put("u", u_old_);
  s.put("v", v_old_);
  s.put("g", g_old_);
  if (!u_before_.empty()) {  // BDF2's step before
    s.put("t.before", t_before_);
    s.put("u.before", u_before_);
    s.put("v.before", v_before_);
  }
  // The mesh and the interface forces of the accepted step: what a restart on another mesh needs.
  std::vector<double> cells;
  for (const auto& c : m.cells) cells.insert(cells.end(), c.begin(), c.end());
  s.put("mesh.nodes", flatten_points(m.nodes));
  s.put("mesh.cells", cells);
  for (const auto& [boundary, forces] : interface_forces_) {
    std::vector<double> pairs;
    for (const auto& f : facet_pairs(m, boundary)) pairs.insert(pairs.end(), {double(f[0]), double(f[1])});
    s.put("interface." + boundary + ".facets", pairs);
    s.put("interface." + boundary + ".force", forces);
  }
}

void SolidField::load_state(const StateFile& s) {
  const Mesh<2>& m = setup_.mesh;
  const double nodes = s.scalar("nodes");
  bool same = nodes == m.n_nodes();
  if (same && s.has("mesh.nodes")) {
    const std::vector<Vec2> xy = s.points<Vec2>("mesh.nodes");
    if (xy.size() != m.nodes.size())
      s.damaged("mesh.nodes",
                "holds " + std::to_string(xy.size()) + " points for " + std::to_string(int(nodes)) + " nodes");
    for (size_t n = 0; same && n < xy.size(); ++n)
      same = (xy[n] - m.nodes[n]).norm() <= 1e-12 * (1 + m.nodes[n].norm());
  }
  if (!same) {
    if (!s.has("mesh.nodes"))
      throw UserError("body '" + setup_.name + "': the state file '" + s.path() + "' was written on a mesh of " +
                      std::to_string(int(nodes)) + " nodes, this one has " + std::to_string(m.n_nodes()) +
                      ", and it has no mesh to move the state from (written by an older version); restart on "
                      "the mesh it stopped on");
    try {
      move_state_from(s);
    } catch (const UserError& e) {
      throw UserError("body '" + setup_.name + "': moving the state of '" + s.path() + "' onto this mesh: " + e.what());
    }
    return;
  }
  for (const char* name : {"u", "v", "g"})
    if (s.get(name).size() != u_old_.size())
      throw UserError("state file '" + s.path() + "': entry '" + std::string(name) + "' has " +
                      std::to_string(s.get(name).size()) + " values, expected " + std::to_string(u_old_.size()));
  Checkpoint c{s.scalar("t"), s.get("u"), s.get("v"), s.get("g")};
  if (setup_.bdf2 && s.has("u.before")) {
    for (const char* name : {"u.before", "v.before"})
      if (s.get(name).size() != u_old_.size())
        s.damaged(name,
                  "holds " + std::to_string(s.get(name).size()) + " values, expected " + std::to_string(u_old_.size()));
    c.t_before = s.scalar("t.before");
    c.u_before = s.get("u.before");
    c.v_before = s.get("v.before");
  }
  restore(c);
  iterate_from_ = iterate_to_ = -1;
}

namespace {

// Node indices in fours (cells) or twos (facets), each checked against the old mesh.
template <size_t N>
std::vector<std::array<int, N>> node_tuples(const StateFile& s, const std::string& name, size_t n_nodes) {
  const std::vector<double>& v = s.grouped(name, N);
  std::vector<std::array<int, N>> out(v.size() / N);
  for (size_t i = 0; i < v.size(); ++i) {
    if (!(v[i] >= 0 && v[i] < double(n_nodes) && v[i] == std::floor(v[i]))) {
      char node[32];
      std::snprintf(node, sizeof node, "%g", v[i]);
      s.damaged(name, "refers to node " + std::string(node) + " of a mesh of " + std::to_string(n_nodes));
    }
    out[i / N][i % N] = int(v[i]);
  }
  return out;
}

}  // namespace

void SolidField::move_state_from(const StateFile& s) {
  const Mesh<2>& m = setup_.mesh;
  QuadMesh old;
  old.nodes = s.points<Vec2>("mesh.nodes");
  if (double(old.nodes.size()) != s.scalar("nodes") || old.nodes.empty())
    s.damaged("mesh.nodes", "holds " + std::to_string(old.nodes.size()) + " points for a mesh of " +
                                std::to_string(int(s.scalar("nodes"))) + " nodes");
  old.cells = node_tuples<4>(s, "mesh.cells", old.nodes.size());
  if (old.cells.empty()) s.damaged("mesh.cells", "holds no cells");
  for (const char* name : {"u", "v"})
    if (s.get(name).size() != 2 * old.nodes.size())
      s.damaged(name, "holds " + std::to_string(s.get(name).size()) + " values for " +
                          std::to_string(old.nodes.size()) + " nodes");
  // Nodes may miss the old mesh by a fraction of a cell where a curved boundary was meshed twice.
  double diag = 0;
  for (const auto& c : old.cells) diag += (old.nodes[size_t(c[2])] - old.nodes[size_t(c[0])]).norm();
  const double max_gap = 0.5 * diag / double(old.cells.size());
  std::vector<Vec2> points(m.nodes.begin(), m.nodes.end());
  const std::vector<double> u = interpolate_nodal(old, s.get("u"), 2, points, max_gap);
  const std::vector<double> v = interpolate_nodal(old, s.get("v"), 2, points, max_gap);
  const bool before = setup_.bdf2 && s.has("u.before");
  if (before)
    for (const char* name : {"u.before", "v.before"})
      if (s.get(name).size() != 2 * old.nodes.size())
        s.damaged(name, "holds " + std::to_string(s.get(name).size()) + " values for " +
                            std::to_string(old.nodes.size()) + " nodes");
  // The interface forces of the accepted step, as traction onto this mesh's boundary nodes.
  const std::string pre = "interface.", post = ".force";
  for (const std::string& name : s.names()) {
    if (name.size() <= pre.size() + post.size() || name.compare(0, pre.size(), pre) != 0 ||
        name.compare(name.size() - post.size(), post.size(), post) != 0)
      continue;
    const std::string boundary = name.substr(pre.size(), name.size() - pre.size() - post.size());
    if (!m.has_boundary(boundary))  // its load would be lost, and the run would drift (docs/solid.md)
      throw UserError("the state holds the interface forces on boundary '" + boundary +
                      "', which this mesh does not have; give the new mesh the boundary names of the old one");
    const Segments from = segments_of(node_tuples<2>(s, "interface." + boundary + ".facets", old.nodes.size()));
    const std::vector<double>& force = s.get(name);
    if (force.size() != 2 * from.nodes.size())
      s.damaged(name, "holds " + std::to_string(force.size()) + " values for the " + std::to_string(from.nodes.size()) +
                          " nodes of the interface's facets");
    BoundaryLoad load;
    for (size_t k = 0; k < from.nodes.size(); ++k) {
      load.nodes.push_back(old.nodes[size_t(from.nodes[k])]);
      load.force.push_back({force[2 * k], force[2 * k + 1]});
    }
    load.facets = from.local;
    const Segments to = segments_of(facet_pairs(m, boundary));
    std::vector<Vec2> to_nodes;
    for (int n : to.nodes) to_nodes.push_back(m.nodes[size_t(n)]);
    interface_forces_[boundary] = flatten_points(transfer_boundary_forces(load, to_nodes, to.local, max_gap));
  }
  t_ = t_new_ = s.scalar("t");
  u_old_ = u_ = u;
  v_old_ = v_ = v;
  g_old_ = net_force(t_);  // the theta scheme's old force, of this mesh's state and loads
  u_before_.clear(), v_before_.clear();
  if (before) {
    t_before_ = s.scalar("t.before");
    u_before_ = interpolate_nodal(old, s.get("u.before"), 2, points, max_gap);
    v_before_ = interpolate_nodal(old, s.get("v.before"), 2, points, max_gap);
  }
  iterate_from_ = iterate_to_ = -1;
  char buf[200];
  std::snprintf(buf, sizeof buf, "body '%s': the state of a mesh of %zu nodes moved onto this one of %d nodes",
                setup_.name.c_str(), old.nodes.size(), m.n_nodes());
  log_.info(buf);
}

}  // namespace asperity::solid

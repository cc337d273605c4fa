#include "fluid_solver/cut_topology.hpp"

#include <algorithm>
#include <cmath>

#include "base/errors.hpp"

namespace asperity::fluid {

int side_index(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  if (s == "bottom") return 2;
  if (s == "top") return 3;
  throw UserError("unknown side '" + s + "' of the fluid box; use left, right, bottom or top");
}

bool CutTopology::update(StepRetention& retention) {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<char> active_node(size_t(g.n_nodes()), 0), active_cell(size_t(g.n_cells()), 0);
  std::vector<int> hosts = host_cells(retention);
  for (int c = 0; c < g.n_cells(); ++c)
    if (cut_.active(c)) {
      active_cell[size_t(c)] = 1;
      for (int n : g.cell_nodes(hosts[size_t(c)])) active_node[size_t(n)] = 1;
    }
  if (assembler_ && active_cell == active_cell_ && hosts == host_) {
    // The same cells are active: unknowns, constraints and the sparsity pattern stay; only which
    // faces get the ghost penalty may have changed.
    set_ghost_faces(retention);
    return false;
  }
  ++rebuilds_;
  active_node_ = active_node;
  active_cell_ = active_cell;
  host_ = std::move(hosts);
  dofs_ = std::make_unique<DofMap>(g.n_nodes(), 3);
  for (int n = 0; n < g.n_nodes(); ++n)
    if (!active_node[size_t(n)])
      for (int k = 0; k < 3; ++k) dofs_->constrain_component(n, k, 0);
  constrain_sides(active_node);
  pin_closed_regions();
  dofs_->finalize();
  std::vector<std::vector<int>> p = patches();
  set_ghost_faces(retention);
  assembler_ = std::make_unique<Assembler>(*dofs_, std::move(p));
  return true;
}

// The box sides' velocity conditions on the active nodes.
void CutTopology::constrain_sides(const std::vector<char>& active_node) {
  const cut::BackgroundGrid& g = setup_.grid;
  constraints_.clear();
  auto side_nodes = [&](int side) {
    std::vector<int> nodes;
    if (side < 2)
      for (int j = 0; j <= g.ny(); ++j) nodes.push_back(g.node(side == 0 ? 0 : g.nx(), j));
    else
      for (int i = 0; i <= g.nx(); ++i) nodes.push_back(g.node(i, side == 2 ? 0 : g.ny()));
    return nodes;
  };
  for (size_t s = 0; s < setup_.sides.size(); ++s) {
    const SideCondition& sc = setup_.sides[s];
    const bool traction_normal =
        sc.type == SideCondition::Type::traction && sc.components == SideCondition::Components::normal;
    if (sc.type != SideCondition::Type::velocity && !traction_normal) continue;
    const int side = side_index(sc.side);
    const int normal_k = side < 2 ? 0 : 1;  // the box is axis-aligned
    for (int n : side_nodes(side))
      if (active_node[size_t(n)])
        for (int k = 0; k < 2; ++k) {
          if (sc.components == SideCondition::Components::normal && k != normal_k && !traction_normal) continue;
          if ((sc.components == SideCondition::Components::tangential || traction_normal) && k == normal_k) continue;
          // a traction side's tangential velocity is zero (side -1 - s: no value of its own)
          constraints_.push_back({traction_normal ? -2 - int(s) : int(s), n, k, dofs_->constrain_component(n, k, 0)});
        }
  }
}

// Each fluid region without an outflow side (traction, do-nothing, or a free normal velocity)
// gets its pressure pinned at one node.
void CutTopology::pin_closed_regions() {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<char> neumann_side(4, 0);
  for (const SideCondition& sc : setup_.sides)
    if (sc.type != SideCondition::Type::velocity || sc.components == SideCondition::Components::tangential)
      neumann_side[size_t(side_index(sc.side))] = 1;
  pressure_pin_ = -1;
  std::vector<char> region_open(size_t(cut_.statistics().regions), 0);
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    const int i = c % g.nx(), j = c / g.nx(), r = cut_.cell(c).region;
    if ((i == 0 && neumann_side[0]) || (i == g.nx() - 1 && neumann_side[1]) || (j == 0 && neumann_side[2]) ||
        (j == g.ny() - 1 && neumann_side[3]))
      region_open[size_t(r)] = 1;
  }
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    const int r = cut_.cell(c).region;
    if (region_open[size_t(r)]) continue;
    region_open[size_t(r)] = 1;
    const int n = g.cell_nodes(host(c))[0];
    const int id = dofs_->constrain_component(n, 2, 0);
    constraints_.push_back({-1, n, 2, id});
    pressure_pin_ = id;
  }
}

// The assembler's patches: every active cell's host unknowns, then every face with terms of its
// own (one polynomial on both sides has no jump; between two aggregated cells their hosts' own
// face carries the penalty: an extra one here would switch on and off with the slivers).
std::vector<std::vector<int>> CutTopology::patches() {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<std::vector<int>> patches;
  patch_of_cell_.assign(size_t(g.n_cells()), -1);
  patch_of_face_.assign(cut_.faces().size(), -1);
  for (int c = 0; c < g.n_cells(); ++c) {
    if (!cut_.active(c)) continue;
    std::vector<int> d;
    for (int n : g.cell_nodes(host(c)))
      for (int k = 0; k < 3; ++k) d.push_back(3 * n + k);
    patch_of_cell_[size_t(c)] = int(patches.size());
    patches.push_back(std::move(d));
  }
  for (int f : cut_.active_faces()) {
    const cut::GridFace& gf = cut_.faces()[size_t(f)];
    if (host(gf.first) == host(gf.second) || (host(gf.first) != gf.first && host(gf.second) != gf.second)) continue;
    std::vector<int> d = patches[size_t(patch_of_cell_[size_t(gf.first)])];
    const auto& d2 = patches[size_t(patch_of_cell_[size_t(gf.second)])];
    d.insert(d.end(), d2.begin(), d2.end());
    patch_of_face_[size_t(f)] = int(patches.size());
    patches.push_back(std::move(d));
  }
  return patches;
}

std::vector<char> CutTopology::ghost_pattern() const {
  std::vector<char> on(ghost_weight_.size());
  for (size_t f = 0; f < on.size(); ++f) on[f] = ghost_weight_[f] > 0;
  return on;
}

void CutTopology::set_ghost_faces(StepRetention& retention) {
  const std::vector<cut::GridFace>& faces = cut_.faces();
  ghost_weight_.assign(faces.size(), 0.0);
  const double full = setup_.stabilisation.ghost_full_below;
  if (full >= 1) {
    for (int f : cut_.ghost_faces()) ghost_weight_[size_t(f)] = 1;
    // A cell that hosts an aggregated cut cell is treated as cut: a body edge sliding across a
    // grid line then leaves the penalised faces as they were.
    std::vector<char> hosting(size_t(setup_.grid.n_cells()), 0);
    for (size_t c = 0; c < host_.size(); ++c)
      if (host_[c] != int(c)) hosting[size_t(host_[c])] = 1;
    for (int f : cut_.active_faces()) {
      const cut::GridFace& gf = faces[size_t(f)];
      if (hosting[size_t(gf.first)] || hosting[size_t(gf.second)]) ghost_weight_[size_t(f)] = 1;
    }
  } else {
    // Faded: full weight next to a cut cell with less fluid than `full`, fading linearly to zero
    // as its fluid fraction reaches 1, so that a body edge entering a fluid cell switches nothing
    // on (a covered cell kept active counts as fraction 0). A host needs no penalty of its own:
    // when its aggregated cell empties, it becomes a nearly full cut cell, weight ~0.
    auto weight = [&](int c) {
      const cut::CellCut& cc = cut_.cell(c);
      if (cc.kind != cut::CellKind::cut) return 0.0;
      const double phi = cc.ghost_only ? 0.0 : cc.fluid_fraction;
      return std::clamp((1 - phi) / (1 - full), 0.0, 1.0);
    };
    for (int f : cut_.ghost_faces()) {
      const cut::GridFace& gf = faces[size_t(f)];
      ghost_weight_[size_t(f)] = std::max(weight(gf.first), weight(gf.second));
    }
  }
  // Retaining: a face keeps the largest ghost weight it had in a solve of this step (its cells
  // are kept active too), so that switching a cell between fluid and cut cannot flip it either.
  retention.merge_ghost(ghost_weight_,
                        [&](size_t f) { return cut_.active(faces[f].first) && cut_.active(faces[f].second); });
}

std::vector<int> CutTopology::host_cells(const StepRetention& retention) const {
  const cut::BackgroundGrid& g = setup_.grid;
  std::vector<int> hosts(size_t(g.n_cells()));
  for (int c = 0; c < g.n_cells(); ++c) hosts[size_t(c)] = c;
  const double theta = setup_.aggregate_fraction;
  if (theta <= 0) return hosts;
  auto has_fluid = [&](int c) {
    const cut::CellCut& cc = cut_.cell(c);
    return cc.kind != cut::CellKind::outside && !cc.ghost_only;
  };
  // Retaining: a cell aggregated in a solve of this step stays aggregated (the aggregated set only
  // grows, like the active set), so that a fraction crossing the threshold back and forth between
  // coupling iterations cannot flip the operator.
  std::vector<char> frozen(size_t(g.n_cells()), 0);
  for (int c = 0; c < g.n_cells(); ++c) frozen[size_t(c)] = retention.frozen_host(c) >= 0 && has_fluid(c);
  auto healthy = [&](int c) { return has_fluid(c) && !frozen[size_t(c)] && cut_.cell(c).fluid_fraction >= theta; };
  for (int c = 0; c < g.n_cells(); ++c) {
    const cut::CellCut& cc = cut_.cell(c);
    if (frozen[size_t(c)]) {
      const int h = retention.frozen_host(c);
      if (healthy(h) && cut_.cell(h).region == cc.region) {
        hosts[size_t(c)] = h;
        continue;
      }
    } else if (cc.kind != cut::CellKind::cut || cc.ghost_only || cc.fluid_fraction >= theta) {
      continue;
    }
    // The host is the healthy neighbour the sliver's fluid touches along the longest stretch of
    // their shared side: the fluid there is the same fluid (a corner sliver goes to the cell
    // beside its fluid, not to the one across the body's corner).
    const Vec2 lo = g.lower(c), hi = g.upper(c);
    double wet[4] = {0, 0, 0, 0};  // left, right, bottom, top sides
    const double tol = 1e-12 * g.h(c);
    for (const std::vector<Vec2>& ring : cc.polygons)
      for (size_t k = 0; k < ring.size(); ++k) {
        const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
        const double len = (b - a).norm();
        if (std::abs(a.x() - lo.x()) <= tol && std::abs(b.x() - lo.x()) <= tol) wet[0] += len;
        if (std::abs(a.x() - hi.x()) <= tol && std::abs(b.x() - hi.x()) <= tol) wet[1] += len;
        if (std::abs(a.y() - lo.y()) <= tol && std::abs(b.y() - lo.y()) <= tol) wet[2] += len;
        if (std::abs(a.y() - hi.y()) <= tol && std::abs(b.y() - hi.y()) <= tol) wet[3] += len;
      }
    const int i = c % g.nx(), j = c / g.nx();
    const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    double best = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& q = nb[k];
      if (q[0] < 0 || q[1] < 0 || q[0] >= g.nx() || q[1] >= g.ny()) continue;
      const int r = g.cell(q[0], q[1]);
      if (!healthy(r) || cut_.cell(r).region != cc.region) continue;
      if (wet[k] > best) best = wet[k], hosts[size_t(c)] = r;
    }
  }
  return hosts;
}

}  // namespace asperity::fluid

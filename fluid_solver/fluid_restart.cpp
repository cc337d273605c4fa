// Restart files of the fluid (FluidField::save_state / load_state): the accepted state, on the
// grid it was computed on or interpolated onto another one (grid sequencing: a periodic state
// reached on a coarse grid continued on a finer one).
#include <limits>

#include "fem/errors.hpp"
#include "fluid_solver/fluid_field.hpp"

namespace asperity::fluid {
namespace {

std::vector<char> mask(const std::vector<double>& v) { return std::vector<char>(v.begin(), v.end()); }

// The old cell whose bilinear field gives the old solution at p: the one containing p if all its
// nodes were active, else the nearest such cell within two cells (extrapolated, as the
// exposed-node extension does); -1 if there is none.
int source_cell(const cut::BackgroundGrid& grid, const std::vector<char>& active_node, const Vec2& p) {
  auto usable = [&](int c) {
    for (int n : grid.cell_nodes(c))
      if (!active_node[size_t(n)]) return false;
    return true;
  };
  const int home = grid.locate(p), hi = home % grid.nx(), hj = home / grid.nx();
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  if (usable(home)) {
    best = home;
  } else {
    for (int j = std::max(hj - 2, 0); j <= std::min(hj + 2, grid.ny() - 1); ++j)
      for (int i = std::max(hi - 2, 0); i <= std::min(hi + 2, grid.nx() - 1); ++i) {
        const int c = grid.cell(i, j);
        const double d = (0.5 * (grid.lower(c) + grid.upper(c)) - p).norm();
        if (usable(c) && d < best_d) best = c, best_d = d;
      }
  }
  return best;
}

}  // namespace

void FluidField::save_state(StateFile& s) const {
  s.put("t", t_);
  s.put("dt_old", dt_old_);
  s.put("have_older", have_older_ ? 1.0 : 0.0);
  s.put("grid_x", setup_.grid.xs);
  s.put("grid_y", setup_.grid.ys);
  s.put("x_old", x_old_);
  s.put("x_older", x_older_);
  s.put("active_node", std::vector<double>(accepted_active_node_.begin(), accepted_active_node_.end()));
  s.put("active_cell", std::vector<double>(accepted_active_cell_.begin(), accepted_active_cell_.end()));
  for (const EmbeddedBody& b : setup_.bodies) {
    if (!b.driven) continue;  // a rigid body's motion is a function of time
    s.put("body." + b.name + ".vertices", flatten_points(b.accepted_vertices));
    // Before a contact closure moved it: the motion limit of the first step after a restart
    // measures from there (body_motion).
    s.put("body." + b.name + ".moving_vertices", flatten_points(b.accepted_moving_vertices));
    std::vector<Vec2> w = b.driven_velocities;  // none before the body was first driven: at rest
    if (w.size() != b.accepted_vertices.size()) w.assign(b.accepted_vertices.size(), Vec2::Zero());
    s.put("body." + b.name + ".velocities", flatten_points(w));
  }
}

void FluidField::load_state(const StateFile& s) {
  for (EmbeddedBody& b : setup_.bodies) {
    if (!b.driven) continue;
    const std::string key = "body." + b.name + ".vertices";
    if (!s.has(key))
      throw UserError("state file '" + s.path() + "' has no boundary of the coupled body '" + b.name +
                      "': it was written by another case");
    std::vector<Vec2> v = s.points<Vec2>(key);
    std::vector<Vec2> w = s.points<Vec2>("body." + b.name + ".velocities");
    if (w.size() != v.size() || v.size() < 3)
      s.damaged(key, "holds " + std::to_string(v.size()) + " vertices of the body, with " + std::to_string(w.size()) +
                         " velocities");
    // Another vertex count: the solid restarts on another mesh (its state moved onto it). The old
    // outline is the body at t for this state; the first coupling iterate brings the new one.
    if (v.size() != b.vertices.size())
      log_.info("body '" + b.name + "': the state has " + std::to_string(v.size()) +
                " boundary vertices, the "
                "coupled solid now " +
                std::to_string(b.vertices.size()) + " (restarted on another mesh)");
    b.vertices = b.accepted_vertices = v;
    // A state of an earlier version (or of a body not yet driven) has no moving outline: the
    // closed one stands in for it.
    const std::string moving = "body." + b.name + ".moving_vertices";
    b.accepted_moving_vertices = s.has(moving) ? s.points<Vec2>(moving) : std::vector<Vec2>{};
    if (b.accepted_moving_vertices.empty()) b.accepted_moving_vertices = v;
    b.driven_velocities = w;
  }
  t_ = t_new_ = s.scalar("t");
  dt_old_ = s.scalar("dt_old");
  have_older_ = s.scalar("have_older") != 0;
  retention_.forget();
  iterate_from_ = iterate_to_ = -1;
  update_geometry(t_);  // the active cells of this grid, cut by the bodies at t
  cut::BackgroundGrid old{s.get("grid_x"), s.get("grid_y")};
  const std::vector<double>& x_old = s.get("x_old");
  const std::vector<double>& x_older = s.get("x_older");
  const std::vector<char> old_node = mask(s.get("active_node"));
  if (x_old.size() != size_t(3 * old.n_nodes()) || x_older.size() != x_old.size() ||
      old_node.size() != size_t(old.n_nodes()))
    throw UserError("state file '" + s.path() + "' is damaged: its arrays do not fit its grid");
  if (old.xs == setup_.grid.xs && old.ys == setup_.grid.ys) {
    x_old_ = x_old;
    x_older_ = x_older;
    accepted_active_node_ = old_node;
    accepted_active_cell_ = mask(s.get("active_cell"));
  } else {
    const cut::BackgroundGrid& g = setup_.grid;
    std::fill(x_old_.begin(), x_old_.end(), 0.0);
    std::fill(x_older_.begin(), x_older_.end(), 0.0);
    for (int n = 0; n < g.n_nodes(); ++n) {
      if (!topo_.active_nodes()[size_t(n)]) continue;
      const Vec2 p = g.node_point(n);
      const int c = source_cell(old, old_node, p);
      if (c < 0)
        throw UserError("state file '" + s.path() + "': the fluid at node (" + std::to_string(p.x()) + ", " +
                        std::to_string(p.y()) +
                        ") of the new grid has no fluid cell of the old grid within two "
                        "cells; the new grid must cover the old fluid domain");
      const BoxShape sh = box_shape(old.lower(c), old.upper(c), p);
      const auto nodes = old.cell_nodes(c);
      for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 4; ++a) {
          const size_t i = size_t(3 * nodes[size_t(a)] + k);
          x_old_[size_t(3 * n + k)] += sh.N[a] * x_old[i];
          x_older_[size_t(3 * n + k)] += sh.N[a] * x_older[i];
        }
    }
    accepted_active_node_ = topo_.active_nodes();
    accepted_active_cell_ = topo_.active_cells();
  }
  x_ = x_old_;
  set_dirichlet_values(t_);  // the boundary data of this grid's nodes at t
  x_old_ = x_;
}

}  // namespace asperity::fluid

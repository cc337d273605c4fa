#include "poro_solver/poro_field.hpp"

#include <chrono>
#include <cmath>
#include <map>

#include <Eigen/Sparse>

#include "fem/boundary_loads.hpp"
#include "fem/boundary_values.hpp"
#include "fem/dual.hpp"
#include "fem/q1.hpp"
#include "poro_solver/manufactured.hpp"

namespace asperity::poro {

using kernels::kLocal;
using kernels::PointShape;
using LocalDual = Dual<kLocal>;

struct PoroField::FacetRef {
  int face = 0;
  std::array<PointShape, 2> points;
  std::array<Vec2, 2> X;            // reference positions of the points
  std::vector<int> pressures;       // indices into setup.pressures
  bool no_outflow = false;          // a no-outflow boundary condition
  std::array<int, 2> nodes{};       // mesh nodes of the face
  std::array<double, 2> contact{};  // contact flags at the face's two nodes (coupling input)
  double inv_gamma = 0;
  double robin = 0;  // the pore-pressure condition's Robin weight (fpi boundaries)
};

struct PoroField::CellGeometry {
  std::vector<PointShape> points;
  std::vector<kernels::PointSources> sources;  // manufactured solution only
  double X[4][2] = {};
  double h = 0, tau_u = 0;
  std::vector<FacetRef> facets;
};

struct PoroField::SectionPoint {
  int cell = 0;
  PointShape shape;
  Vec2 NdA;  // reference normal times length weight
};

namespace {

int kind_of_component(int comp) { return comp < 2 ? 0 : comp < 4 ? 1 : 2; }

std::vector<std::vector<int>> cell_dof_lists(const Mesh<2>& m) {
  std::vector<std::vector<int>> out(size_t(m.n_cells()));
  for (int c = 0; c < m.n_cells(); ++c)
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 5; ++i) out[size_t(c)].push_back(5 * m.cells[size_t(c)][size_t(a)] + i);
  return out;
}

// The kernels' shape data at a point: the FE core's values and gradients with a weight.
PointShape point_shape(const asperity::PointShape<2>& s, double w) { return {s.N, s.dN, w}; }
PointShape point_shape(const CellValues<2>& cv, int q) { return {cv.N(q), cv.dN(q), cv.JxW(q)}; }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

PoroField::PoroField(PoroSetup setup)
    : setup_(std::move(setup)), dofs_(setup_.mesh.n_nodes(), 5), solver_(setup_.linear), log_("poro:" + setup_.name) {
  const PoroMaterial& m = setup_.material;
  if (setup_.steady) setup_.theta = 1;
  precompute();
  setup_constraints();
  assembler_ = std::make_unique<Assembler>(dofs_, cell_dof_lists(setup_.mesh));
  // Scales: stress E, length h (mean cell size), Darcy velocity K0 E / (mu h).
  double area = 0;
  for (const auto& g : cells_)
    for (const auto& p : g.points) area += p.w;
  const double h = std::sqrt(area / std::max(1, setup_.mesh.n_cells()));
  const double S = m.E, V = m.K0 * S / (m.viscosity * h);
  row_scale_of_kind_ = {1 / (S * h), 1 / (S * h), 1 / (V * h)};
  col_scale_of_kind_ = {h, V, S};
  free_col_scale_.assign(size_t(dofs_.n_free()), 1.0);
  free_row_scale_.assign(size_t(dofs_.n_free()), 1.0);
  std::vector<std::pair<int, double>> terms;
  for (int d = 0; d < dofs_.n_dofs(); ++d) {
    dofs_.dof_terms(d, terms);
    int k = kind_of_component(d % 5);
    for (auto [f, w] : terms) {
      free_col_scale_[size_t(f)] = col_scale_of_kind_[size_t(k)];
      free_row_scale_[size_t(f)] = row_scale_of_kind_[size_t(k)];
    }
  }
  const size_t n = size_t(dofs_.n_dofs());
  x_.assign(n, 0.0);
  vs_.assign(2 * size_t(setup_.mesh.n_nodes()), 0.0);
}

PoroField::~PoroField() = default;

void PoroField::precompute() {
  const Mesh<2>& mesh = setup_.mesh;
  const PoroMaterial& m = setup_.material;
  CellValues<2> cv(gauss<2>(setup_.quadrature));
  cells_.resize(size_t(mesh.n_cells()));
  // Drained constrained modulus of the skeleton for the undrained-limit stabilisation.
  const double lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu)), G = m.E / (2 * (1 + m.nu));
  const double Md = lambda + 2 * G;
  for (int c = 0; c < mesh.n_cells(); ++c) {
    CellGeometry& g = cells_[size_t(c)];
    auto X = cell_coords(mesh, c);
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 2; ++i) g.X[a][i] = X(i, a);
    try {
      cv.reinit(X, c);
    } catch (const InvertedElementError&) {
      throw UserError("mesh cell " + std::to_string(c) + " of layer '" + setup_.name +
                      "' has a non-positive Jacobian in the reference configuration; fix the "
                      "mesh (nodes counter-clockwise, cells convex)");
    }
    double area = 0;
    for (int q = 0; q < cv.n_points(); ++q) {
      g.points.push_back(point_shape(cv, q));
      area += g.points.back().w;
    }
    g.h = std::sqrt(area);
    g.tau_u = setup_.stabilisation.undrained * g.h * g.h / (4 * Md);
    if (setup_.manufactured)
      for (const PointShape& ps : g.points)
        g.sources.push_back(manufactured_sources(m, *setup_.manufactured, Vec2(X * ps.N)));
  }
  // Boundary facets found topologically (faces of exactly one cell), conditions by name.
  std::map<std::pair<int, int>, std::pair<int, int>> faces;  // sorted nodes -> (cell, face) or -1
  std::map<std::pair<int, int>, int> count;
  for (int c = 0; c < mesh.n_cells(); ++c)
    for (int f = 0; f < 4; ++f) {
      int a = mesh.cells[size_t(c)][size_t(f)], b = mesh.cells[size_t(c)][size_t((f + 1) % 4)];
      auto key = std::minmax(a, b);
      faces[key] = {c, f};
      ++count[key];
    }

  const double gp = 1 / std::sqrt(3.0);
  for (const auto& [key, cf] : faces) {
    if (count[key] != 1) continue;
    auto [c, f] = cf;
    CellGeometry& g = cells_[size_t(c)];
    auto X = cell_coords(mesh, c);
    FacetRef fr;
    fr.face = f;
    const auto& v = ReferenceCell<2>::vertex;
    Eigen::Vector2d A(v[f][0], v[f][1]), B(v[(f + 1) % 4][0], v[(f + 1) % 4][1]);
    for (int k = 0; k < 2; ++k) {
      double s = k == 0 ? -gp : gp;
      Eigen::Vector2d xi = 0.5 * (1 - s) * A + 0.5 * (1 + s) * B;
      fr.points[size_t(k)] = point_shape(shape_at<2>(X, xi, c), 1.0);
      fr.X[size_t(k)] = X * fr.points[size_t(k)].N;
    }
    fr.nodes = {mesh.cells[size_t(c)][size_t(f)], mesh.cells[size_t(c)][size_t((f + 1) % 4)]};
    double length = (mesh.nodes[size_t(fr.nodes[1])] - mesh.nodes[size_t(fr.nodes[0])]).norm();
    fr.inv_gamma = setup_.stabilisation.nitsche * m.viscosity * m.phi0 * length / m.K0;
    g.facets.push_back(fr);
  }
  for (size_t c = 0; c < cells_.size(); ++c)
    for (size_t k = 0; k < cells_[c].facets.size(); ++k) facet_index_[{int(c), cells_[c].facets[k].face}] = int(k);
  auto facet_of = [&](const Mesh<2>::Facet& f) -> FacetRef& {
    auto it = facet_index_.find({f.cell, f.face});
    if (it == facet_index_.end())
      throw UserError("layer '" + setup_.name + "': a named boundary facet of cell " + std::to_string(f.cell) +
                      " is shared by two cells (an interior line); "
                      "conditions go on the outer boundary");
    return cells_[size_t(f.cell)].facets[size_t(it->second)];
  };
  for (size_t k = 0; k < setup_.pressures.size(); ++k)
    for (const auto& f : mesh.boundary(setup_.pressures[k].boundary)) facet_of(f).pressures.push_back(int(k));
  for (const std::string& b : setup_.no_outflow)
    for (const auto& f : mesh.boundary(b)) facet_of(f).no_outflow = true;
  for (const auto& [b, beta] : setup_.fluid_robin)
    for (const auto& f : mesh.boundary(b)) facet_of(f).robin = beta;

  // Sections: clip the segment against every cell; pieces along a cell edge shared by two cells
  // count half from each side.
  const QuadratureRule<1> line = gauss_1d(3);
  for (const Section& s : setup_.sections) {
    std::vector<SectionPoint> pts;
    const Vec2 P0 = s.from, D = s.to - s.from;
    const double L = D.norm();
    const Vec2 NdA_unit(D.y() / L, -D.x() / L);  // right-hand normal
    for (int c = 0; c < mesh.n_cells(); ++c) {
      auto X = cell_coords(mesh, c);
      double t0 = 0, t1 = 1;
      bool on_edge = false;
      for (int f = 0; f < 4 && t0 < t1; ++f) {
        Vec2 A = X.col(f), B = X.col((f + 1) % 4);
        // inside: cross(B - A, P(t) - A) >= 0, linear in t: a0 + a1 t >= 0
        double a0 = cross(B - A, P0 - A), a1 = cross(B - A, D);
        double scale = (B - A).norm() * L;
        if (std::abs(a1) <= 1e-12 * scale) {
          if (a0 < -1e-12 * scale) t1 = -1;
          else if (std::abs(a0) <= 1e-12 * scale) on_edge = true;
          continue;
        }
        double t = -a0 / a1;
        if (a1 > 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
      }
      if (!(t1 - t0 > 1e-12)) continue;
      double weight = 1;
      if (on_edge) weight = 0.5;  // corrected below if the edge is on the boundary
      for (size_t q = 0; q < line.points.size(); ++q) {
        double t = t0 + (t1 - t0) * 0.5 * (line.points[q][0] + 1);
        Vec2 P = P0 + t * D;
        SectionPoint sp;
        sp.cell = c;
        sp.shape = point_shape(shape_at<2>(X, reference_point<2>(X, P), c), 1.0);
        sp.NdA = weight * NdA_unit * (L * (t1 - t0) * 0.5 * line.weights[q]);
        pts.push_back(sp);
      }
    }
    if (pts.empty()) throw UserError("layer '" + setup_.name + "': section '" + s.name + "' does not cross the mesh");
    sections_.push_back(std::move(pts));
  }
}

void PoroField::setup_constraints() {
  const Mesh<2>& m = setup_.mesh;
  std::vector<char> used(size_t(m.n_nodes()), 0);
  for (const auto& c : m.cells)
    for (int n : c) used[size_t(n)] = 1;
  for (int n = 0; n < m.n_nodes(); ++n)
    if (!used[size_t(n)])
      for (int i = 0; i < 5; ++i) dofs_.constrain_component(n, i);
  auto add = [&](const std::vector<DirichletCondition>& list, bool fluid) {
    const int off = fluid ? 2 : 0;
    for (size_t k = 0; k < list.size(); ++k) {
      const DirichletCondition& bc = list[k];
      std::vector<int> nodes;
      if (auto it = m.node_sets.find(bc.boundary); it != m.node_sets.end() && !m.has_boundary(bc.boundary))
        nodes = it->second;
      else nodes = m.boundary_nodes(bc.boundary);
      std::vector<Vec2> normals;
      using C = DirichletCondition::Components;
      if (bc.components == C::normal) normals = m.boundary_node_normals(bc.boundary, nodes);
      for (size_t j = 0; j < nodes.size(); ++j) {
        int n = nodes[j];
        const Vec2& X = m.nodes[size_t(n)];
        switch (bc.components) {
          case C::all:
            for (int i = 0; i < 2; ++i)
              constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, off + i), i, fluid, X});
            break;
          case C::x:
            constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, off), 0, fluid, X});
            break;
          case C::y:
            constraint_refs_.push_back({int(k), n, dofs_.constrain_component(n, off + 1), 1, fluid, X});
            break;
          case C::normal: {
            Eigen::VectorXd dir = Eigen::VectorXd::Zero(5);
            dir[off] = normals[j].x();
            dir[off + 1] = normals[j].y();
            constraint_refs_.push_back({int(k), n, dofs_.constrain_direction(n, dir), -1, fluid, X});
            break;
          }
        }
      }
    }
  };
  add(setup_.skeleton_dirichlet, false);
  add(setup_.fluid_dirichlet, true);
  for (const std::string& b : setup_.coupled_dirichlet) {
    auto nodes = m.boundary_nodes(b);
    external_values_[b].assign(2 * nodes.size(), 0.0);
    for (size_t j = 0; j < nodes.size(); ++j)
      for (int i = 0; i < 2; ++i) external_refs_.push_back({b, int(2 * j) + i, dofs_.constrain_component(nodes[j], i)});
  }
  for (const std::string& b : setup_.rigid_plates) {
    auto nodes = m.boundary_nodes(b);
    for (size_t j = 1; j < nodes.size(); ++j) dofs_.tie(dofs_.dof(nodes[0], 1), dofs_.dof(nodes[j], 1));
  }
  try {
    dofs_.finalize();
  } catch (const std::logic_error& e) {
    throw UserError("layer '" + setup_.name +
                    "': a rigid plate boundary also carries a normal "
                    "(direction) condition; give the plate's nodes x/y conditions only (" +
                    e.what() + ")");
  }
}

void PoroField::set_dirichlet_values(double t) {
  for (const ConstraintRef& r : constraint_refs_) {
    const DirichletCondition& bc = (r.fluid ? setup_.fluid_dirichlet : setup_.skeleton_dirichlet)[size_t(r.condition)];
    int which = r.component == 1 && bc.components == DirichletCondition::Components::all ? 1 : 0;
    dofs_.set_value(r.id, bc.value[size_t(which)]({r.position.x(), r.position.y(), t}) * bc.curve(t));
  }
  for (const ExternalRef& r : external_refs_)
    dofs_.set_value(r.id, external_values_[r.boundary][size_t(r.value_index)]);
  dofs_.apply_constraints(x_);
}

kernels::StepParameters PoroField::step_parameters() const {
  kernels::StepParameters sp;
  sp.theta = setup_.theta;
  sp.dt = dt_;
  sp.steady = setup_.steady;
  sp.inertia = setup_.inertia;
  sp.pspg = setup_.stabilisation.pspg;
  return sp;
}

kernels::CellOld PoroField::cell_old(int c) const {
  kernels::CellOld o;
  for (int a = 0; a < 4; ++a) {
    size_t n = size_t(setup_.mesh.cells[size_t(c)][size_t(a)]);
    for (int i = 0; i < 2; ++i) {
      o.d[a][i] = x_old_[5 * n + size_t(i)];
      o.v[a][i] = x_old_[5 * n + 2 + size_t(i)];
      o.vs[a][i] = vs_old_[2 * n + size_t(i)];
    }
    o.p[a] = x_old_[5 * n + 4];
  }
  return o;
}

std::vector<double> PoroField::gather_x(int c) const {
  std::vector<double> x(kLocal);
  for (int a = 0; a < 4; ++a) {
    size_t n = size_t(setup_.mesh.cells[size_t(c)][size_t(a)]);
    for (int i = 0; i < 5; ++i) x[size_t(5 * a + i)] = x_[5 * n + size_t(i)];
  }
  return x;
}

template <class T>
void PoroField::cell_parts(int c, const T* x, double t, T* rate, T* G) const {
  const CellGeometry& g = cells_[size_t(c)];
  const kernels::StepParameters sp = step_parameters();
  const kernels::CellOld old = cell_old(c);
  const kernels::CellUnknowns<T> u = kernels::cell_unknowns(x, old, sp);
  std::vector<T> scratch;
  if (!rate) {
    scratch.assign(kLocal, T(0.0));
    rate = scratch.data();
  }
  const size_t nq = g.points.size();
  const kernels::PointSources none;
  for (size_t q = 0; q < nq; ++q) {
    kernels::PointState0 s0{Jphi_old_.empty() ? 0.0 : Jphi_old_[size_t(c) * nq + q]};
    kernels::volume_point(setup_.material, sp, u, old, g.points[q], s0, g.sources.empty() ? none : g.sources[q],
                          g.tau_u, c, int(q), rate, G);
  }
  for (const FacetRef& fr : g.facets) {
    for (int k = 0; k < 2; ++k) {
      kernels::FacetConditions fc;
      const Vec2& X = fr.X[size_t(k)];
      for (int pi : fr.pressures) {
        const PressureCondition& pc = setup_.pressures[size_t(pi)];
        fc.has_pressure = true;
        fc.pressure = pc.value({X.x(), X.y(), t}) * pc.curve(t);
      }
      const PointShape& ps = fr.points[size_t(k)];
      // Flags interpolated along the face from its two nodes.
      const double flag = ps.N[fr.face] * fr.contact[0] + ps.N[(fr.face + 1) % 4] * fr.contact[1];
      fc.no_outflow = fr.no_outflow ? 1.0 : std::clamp(flag, 0.0, 1.0);
      fc.inv_gamma = fr.inv_gamma;
      fc.robin = fr.robin;
      kernels::facet_point(setup_.material, u, g.X, fr.face, ps, fc, c, 100 + k, G);
    }
  }
}

double PoroField::row_theta(int component) const {
  // Equations without a time derivative hold at the new time (theta = 1): mixture and fluid
  // momentum without inertia; theta on a row without a rate would only average the constraint.
  if (setup_.steady) return 1;
  if (!setup_.inertia && component < 4) return 1;
  return setup_.theta;
}

void PoroField::cell_residual(int c, std::vector<double>& R, std::vector<double>* K) const {
  std::vector<double> x = gather_x(c);
  R.assign(kLocal, 0.0);
  double th[kLocal];
  for (int i = 0; i < kLocal; ++i) th[i] = row_theta(i % 5);
  if (!K) {
    std::vector<double> rate(kLocal, 0.0), G(kLocal, 0.0);
    cell_parts<double>(c, x.data(), t_new_, rate.data(), G.data());
    for (int i = 0; i < kLocal; ++i) R[size_t(i)] = rate[size_t(i)] + th[i] * G[size_t(i)];
    return;
  }
  std::vector<LocalDual> xd(kLocal), rate(kLocal), G(kLocal);
  for (int i = 0; i < kLocal; ++i) xd[size_t(i)] = LocalDual::variable(x[size_t(i)], i);
  cell_parts<LocalDual>(c, xd.data(), t_new_, rate.data(), G.data());
  K->assign(size_t(kLocal * kLocal), 0.0);
  for (int i = 0; i < kLocal; ++i) {
    LocalDual r = rate[size_t(i)] + th[i] * G[size_t(i)];
    R[size_t(i)] = r.v;
    for (int j = 0; j < kLocal; ++j) (*K)[size_t(i * kLocal + j)] = r.d[j];
  }
}

void PoroField::initialize(double t0) {
  t_ = t_new_ = t0;
  dt_ = 1;
  std::fill(x_.begin(), x_.end(), 0.0);
  std::fill(vs_.begin(), vs_.end(), 0.0);
  if (setup_.manufactured) {
    // Newton starts from the interpolant (the discrete solution does not depend on the start; a
    // zero start with the exact boundary values would invert the cells along the boundary).
    for (int n = 0; n < setup_.mesh.n_nodes(); ++n) {
      ManufacturedPoint e = manufactured_point(*setup_.manufactured, setup_.mesh.nodes[size_t(n)]);
      for (int i = 0; i < 2; ++i) {
        x_[size_t(5 * n + i)] = e.d[i];
        x_[size_t(5 * n + 2 + i)] = e.v[i];
      }
      x_[size_t(5 * n + 4)] = e.p;
    }
  }
  set_dirichlet_values(t0);
  x_old_ = x_;
  vs_old_ = vs_;
  // J phi of the initial state at every volume point.
  Jphi_old_.clear();
  const kernels::StepParameters sp = step_parameters();
  try {
    for (int c = 0; c < setup_.mesh.n_cells(); ++c) {
      std::vector<double> x = gather_x(c);
      auto u = kernels::cell_unknowns(x.data(), cell_old(c), sp);
      for (size_t q = 0; q < cells_[size_t(c)].points.size(); ++q)
        Jphi_old_.push_back(kernels::point_fields(setup_.material, u, cells_[size_t(c)].points[q], c, int(q)).Jphi);
    }
    G_old_ = G_global(t0);
  } catch (const LocalStateError& e) {
    throw SolverError("layer '" + setup_.name + "': the initial state is inadmissible: " + e.what() +
                      "\n  hint: the prescribed displacements at t = 0 deform the cells along the "
                      "boundary this much; ramp them in with a curve that is 0 at t = 0");
  }
}

void PoroField::update_skeleton_velocity() {
  if (setup_.steady) return;
  const double th = setup_.theta;
  for (size_t n = 0; n < size_t(setup_.mesh.n_nodes()); ++n)
    for (size_t i = 0; i < 2; ++i)
      vs_[2 * n + i] = (x_[5 * n + i] - x_old_[5 * n + i]) / (th * dt_) - (1 - th) / th * vs_old_[2 * n + i];
}

void PoroField::begin_step(double t_new) {
  t_new_ = t_new;
  dt_ = t_new - t_;
  x_ = x_old_;
  set_dirichlet_values(t_new);
  update_skeleton_velocity();
}

NewtonReport PoroField::solve_step(double t_new) {
  begin_step(t_new);
  assemble_s_ = 0;
  NewtonReport rep = solve_newton(*this, solver_, setup_.newton, log_);
  return rep;
}

void PoroField::accept_step() {
  // J phi of the new state, then the new state becomes the old one.
  std::vector<double> Jphi;
  const kernels::StepParameters sp = step_parameters();
  for (int c = 0; c < setup_.mesh.n_cells(); ++c) {
    std::vector<double> x = gather_x(c);
    auto u = kernels::cell_unknowns(x.data(), cell_old(c), sp);
    for (size_t q = 0; q < cells_[size_t(c)].points.size(); ++q)
      Jphi.push_back(kernels::point_fields(setup_.material, u, cells_[size_t(c)].points[q], c, int(q)).Jphi);
  }
  std::vector<double> G = G_global(t_new_);
  t_ = t_new_;
  x_old_ = x_;
  vs_old_ = vs_;
  Jphi_old_ = std::move(Jphi);
  G_old_ = std::move(G);
}

void PoroField::restore(const Checkpoint& c) {
  t_ = t_new_ = c.t;
  x_old_ = x_ = c.x;
  vs_old_ = vs_ = c.vs;
  G_old_ = c.G;
  Jphi_old_ = c.Jphi;
}

void PoroField::update(std::span<const double> delta, double alpha) {
  std::vector<double> scaled(delta.begin(), delta.end());
  for (size_t i = 0; i < scaled.size(); ++i) scaled[i] *= free_col_scale_[i];
  dofs_.add_free(x_, scaled, alpha);
  update_skeleton_velocity();
}

double PoroField::state_norm() const {
  double s = 0;
  for (size_t d = 0; d < x_.size(); ++d) {
    if (dofs_.is_fixed(int(d))) continue;
    double v = x_[d] / col_scale_of_kind_[size_t(kind_of_component(int(d % 5)))];
    s += v * v;
  }
  return std::sqrt(s);
}



void PoroField::add_external(double t, double weight, std::vector<double>& f) const {
  // Nominal tractions on the mixture, and interface forces on the skeleton or the fluid phase.
  add_traction_loads(setup_.mesh, setup_.loads, t, weight, 5, f);
  for (const auto& [source, inf] : interface_forces_)
    add_nodal_forces(setup_.mesh, inf.boundary, inf.forces, weight, 5, inf.phase == Phase::skeleton ? 0 : 2, f);
}

std::vector<double> PoroField::G_global(double t) const {
  std::vector<double> G(size_t(dofs_.n_dofs()), 0.0), Gc(kLocal);
  const Mesh<2>& m = setup_.mesh;
  for (int c = 0; c < m.n_cells(); ++c) {
    std::fill(Gc.begin(), Gc.end(), 0.0);
    std::vector<double> x = gather_x(c);
    cell_parts<double>(c, x.data(), t, nullptr, Gc.data());
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 5; ++i) G[size_t(5 * m.cells[size_t(c)][size_t(a)] + i)] += Gc[size_t(5 * a + i)];
  }
  add_external(t, -1.0, G);
  return G;
}

void PoroField::assemble(bool with_jacobian) {
  auto t0 = std::chrono::steady_clock::now();
  const Mesh<2>& m = setup_.mesh;
  assembler_->begin(with_jacobian);
  std::vector<double> Re(kLocal), Ke(size_t(kLocal * kLocal));
  std::vector<double> rs(kLocal), cs(kLocal);
  for (int i = 0; i < kLocal; ++i) {
    rs[size_t(i)] = row_scale_of_kind_[size_t(kind_of_component(i % 5))];
    cs[size_t(i)] = col_scale_of_kind_[size_t(kind_of_component(i % 5))];
  }
  for (int c = 0; c < m.n_cells(); ++c) {
    cell_residual(c, Re, with_jacobian ? &Ke : nullptr);
    for (int i = 0; i < kLocal; ++i) {
      Re[size_t(i)] *= rs[size_t(i)];
      if (with_jacobian)
        for (int j = 0; j < kLocal; ++j) Ke[size_t(i * kLocal + j)] *= rs[size_t(i)] * cs[size_t(j)];
    }
    assembler_->add_cell(c, with_jacobian ? Ke.data() : nullptr, Re.data());
  }
  // External loads at t_new (theta-weighted) and the old G (1 - theta weighted).
  std::vector<double> extra(size_t(dofs_.n_dofs()), 0.0);
  add_external(t_new_, -1.0, extra);
  for (size_t i = 0; i < extra.size(); ++i) {
    const double th = row_theta(int(i % 5));
    extra[i] = th * extra[i] + (1 - th) * G_old_[i];
  }
  std::vector<double> extra_free(size_t(dofs_.n_free()));
  dofs_.restrict(extra, extra_free);
  auto R = assembler_->residual_mutable();
  for (size_t i = 0; i < extra_free.size(); ++i) R[i] += free_row_scale_[i] * extra_free[i];
  assembler_->end();
  assemble_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PoroField::Projected PoroField::projected() const {
  const Mesh<2>& m = setup_.mesh;
  const size_t nn = size_t(m.n_nodes());
  Projected out;
  out.porosity.assign(nn, 0.0);
  out.permeability.assign(nn, 0.0);
  out.seepage.assign(2 * nn, 0.0);
  std::vector<double> mass(nn, 0.0);
  const kernels::StepParameters sp = step_parameters();
  for (int c = 0; c < m.n_cells(); ++c) {
    std::vector<double> x = gather_x(c);
    auto u = kernels::cell_unknowns(x.data(), cell_old(c), sp);
    for (size_t q = 0; q < cells_[size_t(c)].points.size(); ++q) {
      const PointShape& ps = cells_[size_t(c)].points[q];
      auto f = kernels::point_fields(setup_.material, u, ps, c, int(q));
      for (int a = 0; a < 4; ++a) {
        size_t n = size_t(m.cells[size_t(c)][size_t(a)]);
        double w = ps.N[a] * ps.w;
        mass[n] += w;
        out.porosity[n] += w * f.phi;
        out.permeability[n] += w * f.K;
        out.seepage[2 * n] += w * f.phi * (f.v.x - f.vs.x);
        out.seepage[2 * n + 1] += w * f.phi * (f.v.y - f.vs.y);
      }
    }
  }
  for (size_t n = 0; n < nn; ++n) {
    if (!(mass[n] > 0)) continue;
    out.porosity[n] /= mass[n];
    out.permeability[n] /= mass[n];
    out.seepage[2 * n] /= mass[n];
    out.seepage[2 * n + 1] /= mass[n];
  }
  return out;
}

PoroField::BoundaryValues PoroField::boundary_values(const std::string& boundary) const {
  const Mesh<2>& m = setup_.mesh;
  const std::vector<int> nodes = m.boundary_nodes(boundary);
  std::map<int, int> index;
  for (size_t j = 0; j < nodes.size(); ++j) index[nodes[j]] = int(j);
  const int nb = int(nodes.size());
  std::vector<Eigen::Triplet<double>> mass;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nb, 3);  // seepage x, y, permeability
  const kernels::StepParameters sp = step_parameters();
  for (const auto& f : m.boundary(boundary)) {
    const FacetRef& fr = cells_[size_t(f.cell)].facets[size_t(facet_index_.at({f.cell, f.face}))];
    const std::vector<double> x = gather_x(f.cell);
    const auto u = kernels::cell_unknowns(x.data(), cell_old(f.cell), sp);
    const int A = fr.face, B = (fr.face + 1) % 4;
    const Vec2 xa = m.nodes[size_t(fr.nodes[0])] + nodal_displacement(fr.nodes[0]);
    const Vec2 xb = m.nodes[size_t(fr.nodes[1])] + nodal_displacement(fr.nodes[1]);
    const int ja = index.at(fr.nodes[0]), jb = index.at(fr.nodes[1]);
    for (int k = 0; k < 2; ++k) {
      const PointShape& ps = fr.points[size_t(k)];
      const auto pf = kernels::point_fields(setup_.material, u, ps, f.cell, 100 + k);
      const double da = 0.5 * ps.w * (xb - xa).norm();  // current length of the point's share
      const double Na = ps.N[A], Nb = ps.N[B];
      mass.emplace_back(ja, ja, Na * Na * da);
      mass.emplace_back(ja, jb, Na * Nb * da);
      mass.emplace_back(jb, ja, Nb * Na * da);
      mass.emplace_back(jb, jb, Nb * Nb * da);
      const double value[3] = {pf.phi * (pf.v.x - pf.vs.x), pf.phi * (pf.v.y - pf.vs.y), pf.K};
      for (int i = 0; i < 3; ++i) {
        rhs(ja, i) += Na * value[i] * da;
        rhs(jb, i) += Nb * value[i] * da;
      }
    }
  }
  Eigen::SparseMatrix<double> M(nb, nb);
  M.setFromTriplets(mass.begin(), mass.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
  if (solver.info() != Eigen::Success)
    throw SolverError("layer '" + setup_.name + "': the mass matrix of boundary '" + boundary + "' is singular");
  const Eigen::MatrixXd values = solver.solve(rhs);
  BoundaryValues out;
  for (int j = 0; j < nb; ++j) {
    out.seepage.insert(out.seepage.end(), {values(j, 0), values(j, 1)});
    out.permeability.push_back(values(j, 2));
  }
  return out;
}

double PoroField::leak_rate(const std::string& section) const {
  size_t k = 0;
  while (k < setup_.sections.size() && setup_.sections[k].name != section) ++k;
  if (k == setup_.sections.size()) throw UserError("layer '" + setup_.name + "' has no section '" + section + "'");
  const kernels::StepParameters sp = step_parameters();
  double q = 0;
  for (const SectionPoint& p : sections_[k]) {
    std::vector<double> x = gather_x(p.cell);
    auto u = kernels::cell_unknowns(x.data(), cell_old(p.cell), sp);
    auto f = kernels::point_fields(setup_.material, u, p.shape, p.cell, -1);
    // phi (v - v_s) . n da with n da = J F^-T N dA (Nanson)
    V2<double> NdA = {p.NdA.x(), p.NdA.y()};
    V2<double> nda = f.J * (transpose(f.Fi) * NdA);
    q += f.phi * ((f.v.x - f.vs.x) * nda.x + (f.v.y - f.vs.y) * nda.y);
  }
  return q;
}

Vec2 PoroField::reaction(const std::string& boundary) const {
  std::vector<double> G = G_global(t_);
  Vec2 sum = Vec2::Zero();
  for (int n : setup_.mesh.boundary_nodes(boundary)) sum += Vec2(G[size_t(5 * n)], G[size_t(5 * n + 1)]);
  return sum;
}

PoroErrors PoroField::manufactured_errors() const {
  const Mesh<2>& m = setup_.mesh;
  CellValues<2> cv(gauss<2>(4));
  PoroErrors e;
  for (int c = 0; c < m.n_cells(); ++c) {
    auto X = cell_coords(m, c);
    cv.reinit(X, c);
    std::vector<double> x = gather_x(c);
    for (int q = 0; q < cv.n_points(); ++q) {
      PointShape ps = point_shape(cv, q);
      Vec2 P = X * ps.N;
      ManufacturedPoint ex = manufactured_point(*setup_.manufactured, P);
      Vec2 d = Vec2::Zero(), v = Vec2::Zero();
      Eigen::Matrix2d Gd = Eigen::Matrix2d::Zero();
      double p = 0;
      Vec2 Gp = Vec2::Zero();
      for (int a = 0; a < 4; ++a) {
        Vec2 da(x[size_t(5 * a)], x[size_t(5 * a + 1)]), va(x[size_t(5 * a + 2)], x[size_t(5 * a + 3)]);
        double pa = x[size_t(5 * a + 4)];
        d += ps.N[a] * da;
        v += ps.N[a] * va;
        p += ps.N[a] * pa;
        Gd += da * ps.dN.col(a).transpose();
        Gp += pa * ps.dN.col(a);
      }
      e.d_l2 += (d - ex.d).squaredNorm() * ps.w;
      e.d_h1 += (Gd - ex.grad_d).squaredNorm() * ps.w;
      e.v_l2 += (v - ex.v).squaredNorm() * ps.w;
      e.p_l2 += std::pow(p - ex.p, 2) * ps.w;
      e.p_h1 += (Gp - ex.grad_p).squaredNorm() * ps.w;
    }
  }
  e.d_l2 = std::sqrt(e.d_l2);
  e.d_h1 = std::sqrt(e.d_h1);
  e.v_l2 = std::sqrt(e.v_l2);
  e.p_l2 = std::sqrt(e.p_l2);
  e.p_h1 = std::sqrt(e.p_h1);
  return e;
}

std::vector<OutputField> PoroField::output_fields() const {
  const Mesh<2>& m = setup_.mesh;
  using C = OutputField::Center;
  OutputField disp{"displacement", C::node, 3, {}}, vel{"fluid_velocity", C::node, 3, {}},
      pres{"pressure", C::node, 1, {}}, svel{"skeleton_velocity", C::node, 3, {}}, por{"porosity", C::node, 1, {}},
      perm{"permeability", C::node, 1, {}}, seep{"seepage", C::node, 3, {}};
  Projected pr = projected();
  for (int n = 0; n < m.n_nodes(); ++n) {
    Vec2 d = nodal_displacement(n), v = nodal_fluid_velocity(n), s = nodal_skeleton_velocity(n);
    disp.values.insert(disp.values.end(), {d.x(), d.y(), 0.0});
    vel.values.insert(vel.values.end(), {v.x(), v.y(), 0.0});
    svel.values.insert(svel.values.end(), {s.x(), s.y(), 0.0});
    pres.values.push_back(nodal_pressure(n));
    por.values.push_back(pr.porosity[size_t(n)]);
    perm.values.push_back(pr.permeability[size_t(n)]);
    seep.values.insert(seep.values.end(), {pr.seepage[size_t(2 * n)], pr.seepage[size_t(2 * n + 1)], 0.0});
  }
  // Cell averages of J and of the total Cauchy stress of the mixture.
  OutputField jac{"J", C::cell, 1, {}}, stress{"cauchy_stress", C::cell, 9, {}};
  const kernels::StepParameters sp = step_parameters();
  for (int c = 0; c < m.n_cells(); ++c) {
    std::vector<double> x = gather_x(c);
    auto u = kernels::cell_unknowns(x.data(), cell_old(c), sp);
    double wsum = 0, Jsum = 0;
    Eigen::Matrix3d sig = Eigen::Matrix3d::Zero();
    for (size_t q = 0; q < cells_[size_t(c)].points.size(); ++q) {
      const PointShape& ps = cells_[size_t(c)].points[q];
      auto f = kernels::point_fields(setup_.material, u, ps, c, int(q));
      M2<double> Cm = transpose(f.F) * f.F, Ci = f.Fi * transpose(f.Fi);
      M2<double> S = mixture_stress(setup_.material, Cm, Ci, f.J, f.Jphi, f.p);
      M2<double> s = (1 / f.J) * (f.F * S * transpose(f.F));
      // Out of plane (plane strain, F33 = 1): S33 = s33 J.
      const PoroMaterial& mat = setup_.material;
      double iso = 2 * mat.c() + 2.0 * mat.alpha * mat.c_tilde * std::pow(trace(Cm) - 2.0, mat.alpha - 1);
      double vol = (mat.eta * (1 / mat.phi0 - 1 / f.Jphi) - f.p) * f.J -
                   2 * mat.c() * (mat.beta() == 0 ? 1.0 : std::pow(f.J, -2 * mat.beta()));
      double s33 = (iso + vol) / f.J;
      Eigen::Matrix3d sc;
      sc << s.a, s.b, 0, s.c, s.d, 0, 0, 0, s33;
      sig += ps.w * sc;
      Jsum += ps.w * f.J;
      wsum += ps.w;
    }
    sig /= wsum;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) stress.values.push_back(sig(i, j));
    jac.values.push_back(Jsum / wsum);
  }
  return {disp, vel, pres, svel, por, perm, seep, jac, stress};
}

void PoroField::set_contact_flags(const std::string& boundary, std::span<const double> flags) {
  auto nodes = setup_.mesh.boundary_nodes(boundary);
  if (flags.size() != nodes.size())
    throw UserError("contact flags on '" + boundary + "': expected " + std::to_string(nodes.size()) +
                    " values (1 per node), got " + std::to_string(flags.size()));
  std::map<int, double> of_node;
  for (size_t j = 0; j < nodes.size(); ++j) of_node[nodes[j]] = std::clamp(flags[j], 0.0, 1.0);
  for (const auto& f : setup_.mesh.boundary(boundary)) {
    FacetRef& fr = cells_[size_t(f.cell)].facets[size_t(facet_index_.at({f.cell, f.face}))];
    for (int k = 0; k < 2; ++k) fr.contact[size_t(k)] = of_node.at(fr.nodes[size_t(k)]);
  }
}


template void PoroField::cell_parts<double>(int, const double*, double, double*, double*) const;
template void PoroField::cell_parts<LocalDual>(int, const LocalDual*, double, LocalDual*, LocalDual*) const;

}  // namespace asperity::poro

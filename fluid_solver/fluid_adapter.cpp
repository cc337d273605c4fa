#include "fluid_solver/fluid_adapter.hpp"

#include <numeric>

#include "coupling_lib/binding/body_binding.hpp"
#include "fluid_solver/fluid_case.hpp"

namespace asperity::fluid {
using app::Quantity;

namespace {

// The order of the interface-mesh nodes along the boundary: a closed loop, or an open chain
// (its closing segment then runs inside another body, e.g. a flag's end inside its cylinder).
std::vector<int> boundary_loop(const coupling::MeshView& m, const std::string& name) {
  const int n = m.n_nodes();
  std::vector<std::vector<int>> next(static_cast<size_t>(n));
  for (const auto& sg : m.segments) {
    next[size_t(sg[0])].push_back(sg[1]);
    next[size_t(sg[1])].push_back(sg[0]);
  }
  int start = 0;
  for (int i = 0; i < n; ++i) {
    if (next[size_t(i)].size() > 2 || next[size_t(i)].empty())
      throw UserError("interface mesh '" + name + "' is not a simple curve (node " + std::to_string(i) + " has " +
                      std::to_string(next[size_t(i)].size()) + " neighbours)");
    if (next[size_t(i)].size() == 1) start = i;
  }
  std::vector<int> loop{start};
  std::vector<char> seen(size_t(n), 0);
  seen[size_t(start)] = 1;
  while (true) {
    int cur = loop.back(), nxt = -1;
    for (int k : next[size_t(cur)])
      if (!seen[size_t(k)]) nxt = k;
    if (nxt < 0) break;
    seen[size_t(nxt)] = 1;
    loop.push_back(nxt);
  }
  if (int(loop.size()) != n)
    throw UserError("interface mesh '" + name + "' has " + std::to_string(n) + " nodes but one curve through only " +
                    std::to_string(loop.size()) + ": it must be one connected boundary");
  return loop;
}

}  // namespace

FluidAdapter::FluidAdapter(const app::ParticipantContext& ctx)
    : ctx_(ctx),
      log_("fluid:" + ctx.name),
      bindings_(coupling::body_bindings(ctx.c, ctx.config, ctx.name)),
      setup_(fluid_setup_from_case(ctx.c, coupling::case_body(ctx.c, ctx.name, "fluid", "fluid body"))),
      step_(ctx.c.root()["time"]["step"].as<double>()) {
  coupling::check_quantities(bindings_, program,
                             {Quantity::displacement, Quantity::velocity, Quantity::seepage, Quantity::permeability},
                             {Quantity::force, Quantity::fluid_force});
  for (size_t b = 0; b < setup_.bodies.size(); ++b) body_of_[setup_.bodies[b].name] = int(b);
  for (const app::BodyBinding& b : bindings_) {
    auto it = body_of_.find(b.boundary);
    if (it == body_of_.end() || !setup_.bodies[size_t(it->second)].driven)
      throw UserError("coupling data '" + b.data + "' lives on '" + b.boundary +
                      "', which is not a wetted "
                      "solid boundary of the fluid (an fsi interface side fluid." +
                      b.boundary + ")");
  }
}

void FluidAdapter::start(double t0, const std::optional<StateFile>& restart) {
  t0_ = t0;  // the field starts in connect, once the bodies' meshes are known
  restart_ = restart;
}

void FluidAdapter::connect(app::Participant& p) {
  for (app::BodyBinding& b : bindings_) {
    const int body = body_of_.at(b.boundary);
    const coupling::MeshView& m = p.mesh(b.mesh);
    b.to_mesh.resize(size_t(m.n_nodes()));
    std::iota(b.to_mesh.begin(), b.to_mesh.end(), 0);  // values in mesh order
    Driven& d = driven_[body];
    if (!d.loop.empty()) continue;
    d.loop = boundary_loop(m, b.mesh);
    for (int k : d.loop) d.reference.push_back({m.coords[size_t(2 * k)], m.coords[size_t(2 * k + 1)]});
    d.displacement.assign(d.loop.size(), Vec2::Zero());
    d.velocity.assign(d.loop.size(), Vec2::Zero());
    d.seepage.assign(d.loop.size(), Vec2::Zero());
    d.permeability.assign(d.loop.size(), 0.0);
  }
  find_shared_vertices();
  field_ = std::make_unique<FluidField>(std::move(setup_));
  field_->retain_cells_within_step(true);
  field_->set_motion_limit(2);
  for (const auto& [b, d] : driven_) drive(b);
  field_->initialize(t0_);
  if (restart_) field_->load_state(*restart_);
  restart_.reset();
  rebuilds_ = field_->topology_rebuilds();
  monitors_ = read_monitors(ctx_.c, *field_);
}

void FluidAdapter::find_shared_vertices() {
  double size = 0;
  for (const auto& [b, d] : driven_)
    for (const Vec2& v : d.reference) size = std::max(size, v.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * size, h = setup_.grid.min_h();
  for (auto a = driven_.begin(); a != driven_.end(); ++a) {
    const std::vector<Vec2>& ra = a->second.reference;
    const double area = cut::polygon_area(ra);  // the orientation of a's loop
    for (auto b = std::next(a); b != driven_.end(); ++b)
      for (size_t i = 0; i < ra.size(); ++i)
        for (size_t j = 0; j < b->second.reference.size(); ++j) {
          if ((ra[i] - b->second.reference[j]).norm() > tol) continue;
          // a's inward direction at vertex i: its two edges' inward normals, averaged
          const Vec2 prev = ra[i] - ra[(i + ra.size() - 1) % ra.size()], next = ra[(i + 1) % ra.size()] - ra[i];
          auto inward = [&](const Vec2& e) { return Vec2(area > 0 ? -e.y() : e.y(), area > 0 ? e.x() : -e.x()); };
          const Vec2 n = (inward(prev).normalized() + inward(next).normalized()).normalized();
          shared_.push_back({a->first, int(i), b->first, int(j), 1e-3 * h * n});
        }
  }
}

NewtonReport FluidAdapter::solve_step(double t) {
  for (const auto& [b, d] : driven_) drive(b);
  return field_->solve_step(t);
}

void FluidAdapter::drive(int body) {
  const Driven& d = driven_.at(body);
  std::vector<Vec2> x(d.loop.size()), v = d.velocity;
  for (size_t k = 0; k < x.size(); ++k) x[k] = d.reference[k] + d.displacement[k];
  for (const SharedVertex& s : shared_) {
    if (s.body_a != body && s.body_b != body) continue;
    const Driven &da = driven_.at(s.body_a), &db = driven_.at(s.body_b);
    const size_t k = size_t(s.body_a == body ? s.k_a : s.k_b);
    x[k] = da.reference[size_t(s.k_a)] + 0.5 * (da.displacement[size_t(s.k_a)] + db.displacement[size_t(s.k_b)]);
    if (s.body_b == body) x[k] += s.into_a;
    v[k] = 0.5 * (da.velocity[size_t(s.k_a)] + db.velocity[size_t(s.k_b)]);
  }
  field_->drive_body(body, x, v);
  if (field_->setup().bodies[size_t(body)].porous) field_->drive_porous(body, d.seepage, d.permeability);
}

void FluidAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  const int body = body_of_.at(b.boundary);
  Driven& d = driven_.at(body);
  if (b.quantity == Quantity::permeability) {
    for (size_t k = 0; k < d.loop.size(); ++k) d.permeability[k] = values[size_t(d.loop[k])];
  } else {
    std::vector<Vec2>& target = b.quantity == Quantity::displacement ? d.displacement
                                : b.quantity == Quantity::velocity   ? d.velocity
                                                                     : d.seepage;
    for (size_t k = 0; k < d.loop.size(); ++k)
      target[k] = {values[size_t(2 * d.loop[k])], values[size_t(2 * d.loop[k] + 1)]};
  }
}

std::vector<double> FluidAdapter::write(const app::BodyBinding& b) const {
  const int body = body_of_.at(b.boundary);
  const Driven& d = driven_.at(body);
  const std::vector<Vec2> F =
      b.quantity == Quantity::fluid_force ? field_->body_nodal_fluid_forces(body) : field_->body_nodal_forces(body);
  std::vector<double> v(2 * d.loop.size(), 0.0);
  for (size_t k = 0; k < d.loop.size(); ++k) {
    v[size_t(2 * d.loop[k])] = F[k].x();
    v[size_t(2 * d.loop[k] + 1)] = F[k].y();
  }
  return v;
}

std::vector<double> FluidAdapter::monitor_values() const {
  std::vector<double> v;
  for (const FluidMonitor& m : monitors_) v.push_back(monitor_value(m, *field_));
  return v;
}

void FluidAdapter::on_iteration(int w, int i) {
  // A change of the active cells inside a window makes the fluid's response jump: worth knowing
  // when the coupling iterations stall.
  const bool changed = field_->topology_rebuilds() != rebuilds_;
  if (changed) rebuilds_ = field_->topology_rebuilds(), ++topology_changes_;
  const cut::CutStatistics& cs = field_->cut_mesh().statistics();
  log_.debug("window " + std::to_string(w + 1) + ", iteration " + std::to_string(i + 1) + ": " +
             (changed ? "the active cells changed, " : "") + std::to_string(field_->n_free_dofs()) + " unknowns, " +
             std::to_string(cs.cut) + " cut cells (smallest fraction " + std::to_string(cs.smallest_fraction) + "), " +
             std::to_string(cs.retained) + " retained, " + std::to_string(cs.ghost_faces) + " ghost faces");
}

void FluidAdapter::report(nlohmann::json& extra) const {
  if (field_->setup().exact) {  // a manufactured coupled run: its errors (tests/tools/check_fpi_mms.py)
    const FlowErrors e = field_->errors();
    extra["vel_l2_error"] = e.vel_l2;
    extra["vel_h1_error"] = e.vel_h1;
    extra["p_l2_error"] = e.p_l2;
  }
  extra["cut_cells"] = field_->cut_mesh().statistics().cut;
  extra["exposed_nodes"] = field_->exposed_nodes();
  extra["topology_changes"] = topology_changes_;
  for (size_t b = 0; b < field_->setup().bodies.size(); ++b) {  // final forces, rigid and driven bodies
    const Vec2 F = field_->body_force(int(b));
    extra[field_->setup().bodies[b].name + "_fx"] = F.x();
    extra[field_->setup().bodies[b].name + "_fy"] = F.y();
  }
}

}  // namespace asperity::fluid

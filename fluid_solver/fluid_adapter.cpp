#include "fluid_solver/fluid_adapter.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "coupling_lib/binding/body_binding.hpp"
#include "config/case_mesh.hpp"
#include "config/contact_gap.hpp"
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

// The case bodies behind the fluid's embedded bodies and how they meet each other: tied bodies
// share material points; bodies in contact slide, touch and lift off.
struct WettedPairs {
  std::map<std::string, std::string> solid_of;  // embedded name -> case body
  std::set<std::pair<std::string, std::string>> tied, contact;

  WettedPairs(const cfg::CaseFile& c, const std::string& fluid) {
    for (const YAML::Node& in : c.root()["interfaces"]) {
      const std::string type = in["type"].as<std::string>();
      const std::string s0 = in["between"][0].as<std::string>(), s1 = in["between"][1].as<std::string>();
      const std::string b0 = s0.substr(0, s0.find('.')), b1 = s1.substr(0, s1.find('.'));
      if ((type == "fsi" || type == "fpi") && b0 == fluid) solid_of[s0.substr(s0.find('.') + 1)] = b1;
      if (type == "tied") tied.insert(std::minmax(b0, b1));
      if (type == "contact") contact.insert(std::minmax(b0, b1));
    }
  }
  bool in(const std::set<std::pair<std::string, std::string>>& pairs, const std::string& a,
          const std::string& b) const {
    if (!solid_of.count(a) || !solid_of.count(b)) return false;
    return pairs.count(std::minmax(solid_of.at(a), solid_of.at(b))) > 0;
  }
};

bool is_contact_interface(const cfg::CaseFile& c, const std::string& name) {
  for (const YAML::Node& in : c.root()["interfaces"])
    if (in["name"].as<std::string>() == name) return in["type"].as<std::string>() == "contact";
  return false;
}

// The fluid's bindings: its wetted bodies' data, and the contact broker's active flags on a
// contact pair's slave mesh (boundary "contact:<interface>"), which close active zones.
std::vector<app::BodyBinding> fluid_bindings(const app::ParticipantContext& ctx) {
  coupling::CouplingConfig wetted = ctx.config;
  std::vector<app::BodyBinding> flags;
  wetted.data.clear();
  for (const auto& d : ctx.config.data) {
    const std::string& iface = ctx.config.mesh_config(d.mesh).interface;
    const bool reads = std::count(d.readers.begin(), d.readers.end(), ctx.name) > 0;
    if (!is_contact_interface(ctx.c, iface)) {
      wetted.data.push_back(d);
      continue;
    }
    if (!reads) continue;
    if (d.meaning() != "active")
      throw UserError("coupling data '" + d.name + "' on contact interface '" + iface + "' goes to fluid '" +
                      ctx.name + "': a fluid reads only the broker's active flags there (quantity: active)");
    flags.push_back({d.name, d.mesh, "contact:" + iface, Quantity::active, 1, true, {}});
  }
  std::vector<app::BodyBinding> out = coupling::body_bindings(ctx.c, wetted, ctx.name);
  out.insert(out.end(), flags.begin(), flags.end());
  return out;
}

}  // namespace

FluidAdapter::FluidAdapter(const app::ParticipantContext& ctx)
    : ctx_(ctx),
      log_("fluid:" + ctx.name),
      bindings_(fluid_bindings(ctx)),
      setup_(fluid_setup_from_case(ctx.c, coupling::case_body(ctx.c, ctx.name, "fluid", "fluid body"))),
      step_(ctx.c.root()["time"]["step"].as<double>()) {
  coupling::check_quantities(bindings_, program,
                             {Quantity::displacement, Quantity::velocity, Quantity::seepage, Quantity::permeability,
                              Quantity::active},
                             {Quantity::force, Quantity::fluid_force});
  for (size_t b = 0; b < setup_.bodies.size(); ++b) body_of_[setup_.bodies[b].name] = int(b);
  for (const app::BodyBinding& b : bindings_) {
    if (b.quantity == Quantity::active) continue;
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
    if (b.quantity == Quantity::active) {
      b.to_mesh.resize(size_t(p.mesh(b.mesh).n_nodes()));
      std::iota(b.to_mesh.begin(), b.to_mesh.end(), 0);
      continue;
    }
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
  find_contact_closures(p);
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
  const WettedPairs pairs(ctx_.c, ctx_.name);
  for (auto a = driven_.begin(); a != driven_.end(); ++a) {
    const std::vector<Vec2>& ra = a->second.reference;
    const double area = cut::polygon_area(ra);  // the orientation of a's loop
    for (auto b = std::next(a); b != driven_.end(); ++b) {
      if (!pairs.in(pairs.tied, setup_.bodies[size_t(a->first)].name, setup_.bodies[size_t(b->first)].name)) continue;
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
}

// Contact pairs of two wetted bodies: the slave's contact-boundary vertices strictly inside the
// boundary (matched to the case mesh by reference position), closed toward the master.
void FluidAdapter::find_contact_closures(const app::Participant& p) {
  const WettedPairs pairs(ctx_.c, ctx_.name);
  std::map<std::string, int> embedded_of;  // case body -> embedded body index
  for (const auto& [e, body] : pairs.solid_of)
    if (body_of_.count(e) && driven_.count(body_of_.at(e))) embedded_of[body] = body_of_.at(e);
  for (const YAML::Node& in : ctx_.c.root()["interfaces"]) {
    if (in["type"].as<std::string>() != "contact") continue;
    const std::string s0 = in["between"][0].as<std::string>(), s1 = in["between"][1].as<std::string>();
    const std::string slave = s0.substr(0, s0.find('.')), master = s1.substr(0, s1.find('.'));
    if (!embedded_of.count(slave) || !embedded_of.count(master)) continue;
    ContactClosure cc;
    cc.interface = in["name"].as<std::string>();
    cc.slave = embedded_of.at(slave), cc.master = embedded_of.at(master);
    cc.reach = cfg::contact_closing_gap(ctx_.c, in);
    cc.end_overlap = kEndOverlap * setup_.grid.min_h();
    YAML::Node body;
    for (const YAML::Node& b : ctx_.c.root()["bodies"])
      if (b["name"].as<std::string>() == slave) body = b;
    const Mesh<2> mesh = cfg::mesh_from_case(ctx_.c, body["mesh"]);
    const std::vector<Vec2>& ref = driven_.at(cc.slave).reference;
    double size = 0;
    for (const Vec2& v : ref) size = std::max(size, v.cwiseAbs().maxCoeff());
    std::vector<char> on(ref.size(), 0);
    for (int node : mesh.boundary_nodes(s0.substr(s0.find('.') + 1)))
      for (size_t k = 0; k < ref.size(); ++k)
        if ((ref[k] - mesh.nodes[size_t(node)]).norm() <= 1e-12 * size) on[k] = 1;
    const size_t n = ref.size();
    for (size_t k = 0; k < n; ++k)
      if (on[k] && (on[(k + 1) % n] || on[(k + n - 1) % n])) cc.vertices.push_back(int(k));
    // The broker's flags, if the fluid reads them: their mesh's nodes on the slave's outline.
    for (const app::BodyBinding& b : bindings_) {
      if (b.boundary != "contact:" + cc.interface) continue;
      const coupling::MeshView& m = p.mesh(b.mesh);
      cc.vertex_of_node.assign(size_t(m.n_nodes()), -1);
      for (int j = 0; j < m.n_nodes(); ++j)
        for (size_t k = 0; k < ref.size(); ++k)
          if ((ref[k] - Vec2(m.coords[size_t(2 * j)], m.coords[size_t(2 * j + 1)])).norm() <= 1e-12 * size)
            cc.vertex_of_node[size_t(j)] = int(k);
      cc.active.assign(ref.size(), 0);
    }
    closures_.push_back(std::move(cc));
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
  const std::vector<Vec2> moving = x;
  for (const ContactClosure& cc : closures_) {
    if (cc.slave != body) continue;
    const Driven& m = driven_.at(cc.master);
    std::vector<Vec2> xm(m.reference.size());
    for (size_t k = 0; k < xm.size(); ++k) xm[k] = m.reference[k] + m.displacement[k];
    close_contact_gap(cc, x, xm);
  }
  for (const SharedVertex& s : shared_) {
    if (s.body_a != body && s.body_b != body) continue;
    const Driven &da = driven_.at(s.body_a), &db = driven_.at(s.body_b);
    const size_t k = size_t(s.body_a == body ? s.k_a : s.k_b);
    x[k] = da.reference[size_t(s.k_a)] + 0.5 * (da.displacement[size_t(s.k_a)] + db.displacement[size_t(s.k_b)]);
    if (s.body_b == body) x[k] += s.into_a;
    v[k] = 0.5 * (da.velocity[size_t(s.k_a)] + db.velocity[size_t(s.k_b)]);
  }
  field_->drive_body(body, x, v, moving);
  if (field_->setup().bodies[size_t(body)].porous) field_->drive_porous(body, d.seepage, d.permeability);
}

void FluidAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  if (b.quantity == Quantity::active) {
    for (ContactClosure& cc : closures_) {
      if (b.boundary != "contact:" + cc.interface) continue;
      cc.flags_known = true;
      for (size_t j = 0; j < values.size() && j < cc.vertex_of_node.size(); ++j)
        if (cc.vertex_of_node[j] >= 0) cc.active[size_t(cc.vertex_of_node[j])] = values[j] > 0.5;
    }
    return;
  }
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

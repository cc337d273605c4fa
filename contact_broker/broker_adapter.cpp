#include "contact_broker/broker_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "base/run_context.hpp"
#include "config/contact_gap.hpp"
#include "config/contact_monitors.hpp"
#include "contact_broker/interface_newton.hpp"

namespace asperity::contact {
using app::Quantity;

namespace {

const std::vector<std::string>& kMonitored = cfg::contact_monitor_names();

Surface surface(const coupling::MeshView& m, const std::vector<double>& x) {
  Surface s;
  for (int i = 0; i < m.n_nodes(); ++i) s.x.emplace_back(x[size_t(2 * i)], x[size_t(2 * i + 1)]);
  for (const auto& seg : m.segments) s.segments.push_back(seg);
  return s;
}

// The binding's key of a pair's side: "<pair>:slave" or "<pair>:master".
std::string side_key(const std::string& pair, bool slave) { return pair + (slave ? ":slave" : ":master"); }

}  // namespace

BrokerAdapter::BrokerAdapter(const app::ParticipantContext& ctx) : ctx_(ctx) {
  read_pairs(ctx);
  if (pairs_.empty()) throw UserError("the case has no contact interface: no broker is needed");
}

void BrokerAdapter::read_pairs(const app::ParticipantContext& ctx) {
  const std::string& name = ctx.name;
  for (const YAML::Node& in : ctx.c.root()["interfaces"]) {
    if (in["type"].as<std::string>() != "contact") continue;
    Pair p;
    p.name = in["name"].as<std::string>();
    auto side_of = [](const std::string& s) {
      Side side;
      side.body = s.substr(0, s.find('.'));
      side.boundary = s.substr(s.find('.') + 1);
      return side;
    };
    p.slave = side_of(in["between"][0].as<std::string>());
    p.master = side_of(in["between"][1].as<std::string>());
    p.search = in["search_distance"].as<double>();
    // Coupling names: the meshes on this interface, owned by the bodies; data by quantity.
    for (const auto& m : ctx.config.meshes) {
      if (m.interface != p.name) continue;
      Side* s = m.owner == p.slave.body ? &p.slave : m.owner == p.master.body ? &p.master : nullptr;
      if (!s)
        throw UserError("coupling mesh '" + m.name + "' of interface '" + p.name + "' is owned by '" + m.owner +
                        "', which is neither side of it");
      s->mesh = m.name;
    }
    for (const Side* s : {&p.slave, &p.master})
      if (s->mesh.empty())
        throw UserError("interface '" + p.name + "': no coupling mesh of body '" + s->body +
                        "' (add meshes: [{name: ..., owner: " + s->body + ", interface: " + p.name + "}])");
    for (const auto& d : ctx.config.data) {
      const bool reads = std::count(d.readers.begin(), d.readers.end(), name) > 0;
      for (Side* s : {&p.slave, &p.master}) {
        if (d.mesh != s->mesh) continue;
        if (d.writer == s->body && d.meaning() == "position") s->position = d.name;
        if (d.writer == name && d.meaning() == "force") s->force = d.name, s->force_read_back = reads;
        if (d.writer == s->body && d.meaning() == "compliance" && reads) s->compliance = d.name;
      }
      if (d.mesh == p.slave.mesh && d.writer == name && d.meaning() == "multiplier") p.lambda = d.name;
      if (d.mesh == p.slave.mesh && d.writer == name && d.meaning() == "active") p.active_flags = d.name;
      if (d.mesh == p.slave.mesh && d.writer == p.slave.body && d.meaning() == "pressure") p.pore_pressure = d.name;
    }
    for (const Side* s : {&p.slave, &p.master})
      if (s->position.empty() || s->force.empty())
        throw UserError("interface '" + p.name + "': body '" + s->body +
                        "' needs a 'position' data set from it "
                        "and a 'force' data set from '" +
                        name + "' on mesh '" + s->mesh + "'");
    if (p.lambda.empty())
      throw UserError("interface '" + p.name + "': the broker needs a 'multiplier' data set on mesh '" + p.slave.mesh +
                      "' written and read by '" + name + "'");
    check_newton(p, ctx);
    p.closing = cfg::contact_closing_gap(ctx.c, in);
    p.c_n = cfg::contact_c_n(ctx.c, in);
    // What the broker exchanges, as bindings on the pair's sides (values in mesh order).
    const std::string slave = side_key(p.name, true), master = side_key(p.name, false);
    bindings_.push_back({p.slave.position, p.slave.mesh, slave, Quantity::position, 2, true, {}});
    bindings_.push_back({p.master.position, p.master.mesh, master, Quantity::position, 2, true, {}});
    bindings_.push_back({p.lambda, p.slave.mesh, slave, Quantity::multiplier, 1, true, {}});
    bindings_.push_back({p.lambda, p.slave.mesh, slave, Quantity::multiplier, 1, false, {}});
    bindings_.push_back({p.slave.force, p.slave.mesh, slave, Quantity::force, 2, false, {}});
    bindings_.push_back({p.master.force, p.master.mesh, master, Quantity::force, 2, false, {}});
    if (!p.active_flags.empty())
      bindings_.push_back({p.active_flags, p.slave.mesh, slave, Quantity::active, 1, false, {}});
    if (!p.pore_pressure.empty())
      bindings_.push_back({p.pore_pressure, p.slave.mesh, slave, Quantity::pressure, 1, true, {}});
    if (p.newton())
      for (const Side* s : {&p.slave, &p.master}) {
        const std::string key = s == &p.slave ? slave : master;
        bindings_.push_back({s->compliance, s->mesh, key, Quantity::compliance, 2, true, {}});
        bindings_.push_back({s->force, s->mesh, key, Quantity::force, 2, true, {}});
      }
    pairs_.push_back(std::move(p));
  }
}

// The interface Newton needs both bodies' compliances and the forces they solved with, and is
// itself the acceleration: a quasi-Newton method on top would break the pairing of the forces
// with the positions they produced.
void BrokerAdapter::check_newton(const Pair& p, const app::ParticipantContext& ctx) {
  if (p.slave.compliance.empty() && p.master.compliance.empty()) return;
  const coupling::CouplingConfig& config = ctx.config;
  const std::string where = "interface '" + p.name + "': the broker's interface Newton (docs/contact.md) ";
  for (const Side* s : {&p.slave, &p.master}) {
    if (s->compliance.empty())
      throw UserError(where + "needs the compliance of both bodies; add {name: " + s->body + "_compliance, mesh: " +
                      s->mesh + ", components: 2, from: " + s->body + ", to: [" + ctx.name + "], quantity: compliance}");
    if (!s->force_read_back)
      throw UserError(where + "needs the forces the bodies solved with: add the broker to the readers of '" +
                      s->force + "' (to: [" + s->body + ", " + ctx.name + "])");
    if (config.data_config(s->compliance).components != 2)
      throw UserError(where + "reads compliance '" + s->compliance + "' with " +
                      std::to_string(config.data_config(s->compliance).components) +
                      " components per node: a compliance over nodal forces has components: 2");
  }
  if (config.acceleration.kind != coupling::AccelerationConfig::Kind::none)
    throw UserError(where + "is the coupling's acceleration itself: set coupling.acceleration.type: none");
  // It pairs the forces it sent with the positions they produced: a backtracked iterate (moved
  // halfway back by the controller) or several body steps per window would break the pairing.
  if (config.iterate_backtracks > 0)
    throw UserError(where + "pairs the forces it sent with the positions they produced, which a backtracked "
                    "iterate breaks: set coupling.iterate_backtracks: 0");
  if (ctx.c.root()["time"]["step"].as<double>() < config.window_size * (1 - 1e-9))
    throw UserError(where + "needs one body step per coupling window (its compliance is a step's): set time.step "
                    "to coupling.window");
  // In a parallel scheme the bodies answer a multiplier one iteration later, so the multipliers
  // and the positions change in alternate iterations: each alone is unchanged every other time.
  for (const Side* s : {&p.slave, &p.master})
    if (std::none_of(config.convergence.begin(), config.convergence.end(),
                     [&](const coupling::MeasureConfig& m) { return m.data == s->position; }))
      throw UserError(where + "needs a convergence measure on '" + s->position +
                      "': the multipliers alone stop changing every other iteration (the bodies answer them one "
                      "iteration later); add {data: " + s->position + ", absolute: ...} to coupling.convergence");
}

void BrokerAdapter::start(double t0, const std::optional<StateFile>& restart) {
  t_ = t_new_ = t0;
  if (!restart) return;
  for (Pair& p : pairs_) {
    const std::string key = "pair." + p.name;
    if (!restart->has(key + ".multipliers"))
      throw UserError("the broker's state file '" + restart->path() + "' has no contact pair '" + p.name +
                      "': it was written for another scene");
    p.restored = restart->get(key + ".multipliers");
    const std::vector<double>& flags = restart->grouped(key + ".active", 1);
    if (flags.size() != p.restored.size()) restart->damaged(key + ".active", "does not match the multipliers");
    p.active.assign(flags.size(), 0);
    for (size_t j = 0; j < flags.size(); ++j) p.active[j] = flags[j] > 0.5;
    p.closed = p.active;
    if (restart->has(key + ".closed")) {
      const std::vector<double>& closed = restart->grouped(key + ".closed", 1);
      if (closed.size() != flags.size()) restart->damaged(key + ".closed", "does not match the multipliers");
      for (size_t j = 0; j < closed.size(); ++j) p.closed[j] = closed[j] > 0.5;
    }
    // The output's reference surface goes on, so that a joined series shows one displacement.
    if (restart->has(key + ".reference")) p.x0 = restart->grouped(key + ".reference", 2);
  }
}

void BrokerAdapter::connect(app::Participant& p) {
  participant_ = &p;
  for (app::BodyBinding& b : bindings_) {
    b.to_mesh.resize(size_t(p.mesh(b.mesh).n_nodes()));
    for (size_t k = 0; k < b.to_mesh.size(); ++k) b.to_mesh[k] = int(k);
  }
  for (Pair& pair : pairs_) {
    const size_t ns = size_t(p.mesh(pair.slave.mesh).n_nodes());
    if (!pair.restored.empty() && pair.restored.size() != ns)
      throw UserError("the broker's state of pair '" + pair.name + "' has " + std::to_string(pair.restored.size()) +
                      " slave nodes, the interface mesh " + std::to_string(ns) + ": restart on the same meshes");
    pair.multipliers.assign(ns, 0.0);
    pair.slave_forces.assign(2 * ns, 0.0);
    // The output's reference surface: the slave mesh as its owner defined it (a restart keeps
    // the one of the run it continues). Not the first positions read: in a parallel scheme those
    // are the controller's initial values, zero.
    if (pair.x0.empty()) pair.x0 = p.mesh(pair.slave.mesh).coords;
    pair.master_forces.assign(size_t(2 * p.mesh(pair.master.mesh).n_nodes()), 0.0);
    pair.monitored.assign(kMonitored.size(), 0.0);
  }
  check_initial_surfaces(p);
}

// The surfaces as received (reference configuration): sane, and not already inside each other.
void BrokerAdapter::check_initial_surfaces(const app::Participant& part) const {
  for (const Pair& p : pairs_) {
    for (const Side* s : {&p.slave, &p.master}) {
      const auto& m = part.mesh(s->mesh);
      auto x = self_intersection(surface(m, m.coords));
      if (x[0] >= 0)
        throw UserError("interface '" + p.name + "': the surface of '" + s->body + "." + s->boundary +
                        "' crosses itself (segments " + std::to_string(x[0]) + " and " + std::to_string(x[1]) +
                        "): check the mesh and the boundary's definition");
    }
    const auto& ms = part.mesh(p.slave.mesh);
    const auto& mm = part.mesh(p.master.mesh);
    MortarCoupling mc0 = mortar_coupling(surface(ms, ms.coords), surface(mm, mm.coords), p.search);
    double worst = 0;
    int at = -1;
    for (size_t j = 0; j < mc0.gap.size(); ++j)
      if (mc0.D[j] > 0 && mc0.gap[j] / mc0.D[j] < worst) worst = mc0.gap[j] / mc0.D[j], at = int(j);
    double size = 0;
    for (const auto& seg : ms.segments)
      size = std::max(size, std::hypot(ms.coords[size_t(2 * seg[1])] - ms.coords[size_t(2 * seg[0])],
                                       ms.coords[size_t(2 * seg[1] + 1)] - ms.coords[size_t(2 * seg[0] + 1)]));
    if (at >= 0 && worst < -1e-6 * size)
      throw UserError("interface '" + p.name + "': '" + p.slave.body + "' and '" + p.master.body +
                      "' interpenetrate at the start by up to " + std::to_string(-worst) + " near (" +
                      std::to_string(ms.coords[size_t(2 * at)]) + ", " + std::to_string(ms.coords[size_t(2 * at + 1)]) +
                      "): move the bodies apart (or let them touch) in the initial configuration");
  }
}

void BrokerAdapter::read(const app::BodyBinding& b, std::span<const double> values) {
  for (Pair& p : pairs_) {
    const bool slave = b.boundary == side_key(p.name, true);
    if (!slave && b.boundary != side_key(p.name, false)) continue;
    Side& s = slave ? p.slave : p.master;
    if (b.quantity == Quantity::multiplier) p.multipliers.assign(values.begin(), values.end());
    else if (b.quantity == Quantity::pressure) p.pressure.assign(values.begin(), values.end());
    else if (b.quantity == Quantity::compliance) s.C.assign(values.begin(), values.end());
    else if (b.quantity == Quantity::force) {
      s.f_used = std::move(s.f_in);
      s.f_in.assign(values.begin(), values.end());
    } else s.x.assign(values.begin(), values.end());
  }
}

std::vector<double> BrokerAdapter::write(const app::BodyBinding& b) const {
  for (const Pair& p : pairs_) {
    const bool slave = b.boundary == side_key(p.name, true);
    if (!slave && b.boundary != side_key(p.name, false)) continue;
    if (b.quantity == Quantity::multiplier) return p.multipliers;
    if (b.quantity == Quantity::force) return slave ? p.slave_forces : p.master_forces;
    std::vector<double> flags(p.closed.size());  // active: where the fluid has no film
    for (size_t j = 0; j < flags.size(); ++j) flags[j] = p.closed[j] ? 1.0 : 0.0;
    return flags;
  }
  throw UserError("the broker has no data '" + b.data + "'");
}

NewtonReport BrokerAdapter::solve_step(double t) {
  t_new_ = t;
  int changes = 0;
  for (Pair& p : pairs_) {
    const int ch = update(p, *participant_);
    if (RunContext::get().contact_trace)
      std::fprintf(stderr, "trace window %d iteration %d: %d active, %d closed, %d changed\n",
                   participant_->window() + 1, participant_->iteration() + 1,
                   int(std::count(p.active.begin(), p.active.end(), 1)),
                   int(std::count(p.closed.begin(), p.closed.end(), 1)), ch);
    changes += ch;
  }
  changed_ = changes > 0;
  changes_in_window_ += changes;
  if (changes > 0) last_change_ = participant_->iteration() + 1;
  NewtonReport rep;
  rep.converged = true;
  return rep;
}

// One complementarity update of a pair at the positions and multipliers read, its forces and
// monitored values. Returns the number of slave nodes whose contact status changed.
int BrokerAdapter::update(Pair& p, const app::Participant& part) {
  const auto& ms = part.mesh(p.slave.mesh);
  const auto& mm = part.mesh(p.master.mesh);
  if (!p.restored.empty()) {  // a restart: the first update starts from the multipliers it stopped with
    p.multipliers = p.restored;
    p.restored.clear();
  }
  MortarCoupling mc = mortar_coupling(surface(ms, p.slave.x), surface(mm, p.master.x), p.search);
  // The pore-pressure offset on the closed part as it stands (from the last update): zero for a
  // dry pair. Closed but not active (opening, or not yet touching) the multiplier is f: the pore
  // pressure acts where the fluid has no film (eq:int_dyneq), so the load passes on continuously.
  const Surface slave = surface(ms, p.slave.x);
  p.active.resize(p.multipliers.size(), 0);
  p.closed.resize(p.multipliers.size(), 0);
  p.offset = p.pressure.empty() ? std::vector<double>(p.multipliers.size(), 0.0)
                                : pore_pressure_offset(slave, mc.normal, p.pressure, p.closed);
  int changes = 0;
  const bool newton = newton_update(p, mc, changes);
  if (!newton) changes = update_multipliers(mc, p.c_n, p.offset, p.multipliers, p.active);
  ++(newton ? newton_updates_ : plain_updates_);
  for (size_t j = 0; j < p.closed.size(); ++j)
    p.closed[j] = p.active[j] || (mc.projected[j] && mc.D[j] > 0 && mc.gap[j] / mc.D[j] < p.closing);
  contact_forces(mc, p.multipliers, p.slave_forces, p.master_forces, mm.n_nodes());
  // Monitored (config/contact_monitors.hpp): force, peak, active nodes and extent, spread, offset,
  // effective force.
  double force = 0, peak = 0, xmin = 1e300, xmax = -1e300, lo = 1e300, hi = -1e300;
  double offset = 0, active_weight = 0, effective = 0;
  int active = 0;
  const std::vector<double>& lambda = p.multipliers;
  const std::vector<double>& xs = p.slave.x;
  for (size_t j = 0; j < lambda.size(); ++j) {
    force += mc.D[j] * lambda[j];
    peak = std::max(peak, lambda[j]);
    effective += mc.D[j] * (lambda[j] - p.offset[j]);
    if (!p.active[j]) continue;
    offset += mc.D[j] * p.offset[j], active_weight += mc.D[j];
    ++active, xmin = std::min(xmin, xs[2 * j]), xmax = std::max(xmax, xs[2 * j]);
    lo = std::min(lo, lambda[j]), hi = std::max(hi, lambda[j]);
  }
  p.monitored = {force, peak, double(active), active ? xmax - xmin : 0.0,
                 active ? (hi - lo) / std::max(1e-300, 0.5 * (hi + lo)) : 0.0,
                 active_weight > 0 ? offset / active_weight : 0.0, effective};
  p.gap.assign(lambda.size(), 0.0);
  for (size_t j = 0; j < lambda.size(); ++j) p.gap[j] = mc.D[j] > 0 ? mc.gap[j] / mc.D[j] : 0.0;
  p.state_csv = "x,y,lambda,active,weight,offset,gap,closed\n";
  for (size_t j = 0; j < lambda.size(); ++j) {
    char row[200];
    std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%d,%.12g,%.12g,%.12g,%d\n", xs[2 * j], xs[2 * j + 1],
                  lambda[j], int(p.active[j]), mc.D[j], p.offset[j], p.gap[j], int(p.closed[j]));
    p.state_csv += row;
  }
  return changes;
}

bool BrokerAdapter::newton_update(Pair& p, const MortarCoupling& mc, int& changes) const {
  if (!p.newton()) return false;
  // The positions read were solved with the forces of the iteration before; in a window's first
  // iteration they are the last window's, which its converged forces produced (to the tolerance).
  const bool first = participant_->iteration() == 0;
  const std::vector<double>& fs = first ? p.slave.f_in : p.slave.f_used;
  const std::vector<double>& fm = first ? p.master.f_in : p.master.f_used;
  auto zero = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
  };
  // No answer from a body yet (its compliance is the zero initial value before its first solve).
  if (zero(p.slave.C) || zero(p.master.C) || fs.size() != p.slave.x.size() || fm.size() != p.master.x.size())
    return false;
  const CondensedContact model = condense(mc, p.slave.C, p.master.C, fs, fm);
  std::vector<double> lambda = p.multipliers;
  std::vector<char> active = p.active;
  const ActiveSetSolve s = solve_condensed(model, mc, p.c_n, p.offset, lambda, active);
  // A singular active block (nodes whose surface components are all prescribed): the plain update.
  if (!std::all_of(lambda.begin(), lambda.end(), [](double l) { return std::isfinite(l); })) return false;
  if (!s.settled && RunContext::get().contact_trace)
    std::fprintf(stderr, "trace: interface '%s': the active set did not settle in %d model iterations\n",
                 p.name.c_str(), s.iterations);
  p.multipliers = std::move(lambda);
  p.active = std::move(active);
  changes = s.changes;
  return true;
}

void BrokerAdapter::save_state(StateFile& s) const {
  s.put("t", t_);
  for (const Pair& p : pairs_) {
    s.put("pair." + p.name + ".multipliers", p.multipliers);
    std::vector<double> flags(p.active.size());
    for (size_t j = 0; j < flags.size(); ++j) flags[j] = p.active[j] ? 1.0 : 0.0;
    s.put("pair." + p.name + ".active", flags);
    for (size_t j = 0; j < flags.size(); ++j) flags[j] = p.closed[j] ? 1.0 : 0.0;
    s.put("pair." + p.name + ".closed", flags);
    if (!p.x0.empty()) s.put("pair." + p.name + ".reference", p.x0);
  }
}

long BrokerAdapter::n_free_dofs() const {
  long n = 0;
  for (const Pair& p : pairs_) n += long(p.multipliers.size());
  return n;
}

std::vector<std::string> BrokerAdapter::monitor_names() const {
  std::vector<std::string> names;
  for (const Pair& p : pairs_)
    for (const std::string& k : kMonitored) names.push_back(p.name + "_" + k);
  return names;
}

std::vector<double> BrokerAdapter::monitor_values() const {
  std::vector<double> v;
  for (const Pair& p : pairs_) v.insert(v.end(), p.monitored.begin(), p.monitored.end());
  return v;
}

void BrokerAdapter::on_iteration(int, int) {}

void BrokerAdapter::write_interface_fields(Pair& p) {
  const size_t n = p.multipliers.size();
  if (p.gap.size() != n || p.slave.x.size() != 2 * n || p.x0.size() != 2 * n) return;  // no update yet
  if (!p.out) {
    const std::string dir = RunContext::get().path("results");
    if (dir.empty()) return;
    std::filesystem::create_directories(dir);
    const Surface s = surface(participant_->mesh(p.slave.mesh), p.x0);
    const std::string base = dir + "/contact_" + p.name;
    p.out = std::make_unique<XdmfWriter>(base + ".h5", base + ".xdmf", s.x, s.segments, "contact_" + p.name);
  }
  auto scalar = [&](const std::string& name, auto value) {
    OutputField f{name, OutputField::Center::node, 1, std::vector<double>(n)};
    for (size_t j = 0; j < n; ++j) f.values[j] = double(value(j));
    return f;
  };
  OutputField u{"displacement", OutputField::Center::node, 3, std::vector<double>(3 * n, 0.0)};
  for (size_t j = 0; j < n; ++j)
    for (int d = 0; d < 2; ++d) u.values[3 * j + d] = p.slave.x[2 * j + d] - p.x0[2 * j + d];
  p.out->write_step(t_, {scalar("contact_pressure", [&](size_t j) { return p.multipliers[j]; }),
                         scalar("gap", [&](size_t j) { return p.gap[j]; }),
                         scalar("active", [&](size_t j) { return p.active[j]; }),
                         scalar("closed", [&](size_t j) { return p.closed[j]; }),
                         scalar("pore_pressure_offset", [&](size_t j) { return p.offset[j]; }), u});
}

void BrokerAdapter::on_window() {
  for (Pair& p : pairs_) write_interface_fields(p);
  changes_per_window_.push_back(changes_in_window_);
  last_change_per_window_.push_back(last_change_);
  changes_in_window_ = 0;
  last_change_ = 0;
}

void BrokerAdapter::report(nlohmann::json& extra) const {
  extra["active_set_changes"] = changes_per_window_;
  extra["interface_newton_updates"] = newton_updates_;  // the others: plain complementarity updates
  extra["plain_updates"] = plain_updates_;
  extra["active_set_last_change_iteration"] = last_change_per_window_;
  // The last state of every pair per slave node, for plots and checks.
  const std::string run = RunContext::get().run_dir;
  if (!run.empty())
    for (const Pair& p : pairs_) std::ofstream(run + "/contact_" + p.name + ".csv") << p.state_csv;
}

}  // namespace asperity::contact

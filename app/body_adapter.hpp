#pragma once
// What the coupling adapters of mesh-owning bodies (a solid, a poro layer) share: the bindings
// on the body's boundaries, the interface meshes it defines, its start and restart, and the
// field's stepping, output and monitors. A solver's adapter adds its setup and read/write.
// Monitor: the solver's monitor type, with monitor_value(m, field) and monitor_names(monitors)
// found by argument-dependent lookup.
#include <map>
#include <string>
#include <vector>

#include "app/coupled_field.hpp"

namespace asperity::app {

namespace detail {
// The solver's monitor functions, found by argument-dependent lookup (outside the classes, whose
// members of the same name would hide them).
template <class Monitor>
std::vector<std::string> names_of(const std::vector<Monitor>& ms) {
  return monitor_names(ms);
}
template <class Monitor, class Field>
double value_of(const Monitor& m, const Field& f) {
  return monitor_value(m, f);
}
}  // namespace detail

// A body's setup as its participant plays it: named like the participant, and every boundary
// whose displacement it reads a Dirichlet side.
template <class Setup>
Setup as_participant(Setup s, const std::vector<BodyBinding>& bindings, const std::string& name) {
  for (const auto& b : bindings)
    if (b.read && !b.read_back && b.quantity == Quantity::displacement) s.coupled_dirichlet.push_back(b.boundary);
  s.name = name;
  return s;
}

template <class Field, class Monitor>
class BodyAdapter {
 public:
  using Checkpoint = typename Field::Checkpoint;

  std::vector<BodyBinding>& bindings() { return bindings_; }
  double max_step() const { return step_; }
  void define_meshes(Participant& p) {
    coupling::set_owned_meshes(p, ctx_.c, ctx_.config, ctx_.name, field_.mesh());
    coupling::match_nodes(bindings_, p, field_.mesh(), ctx_.name);
  }
  void start(double t0, const std::optional<StateFile>& restart) {
    field_.initialize(t0);
    if (restart) field_.load_state(*restart);
  }
  void connect(Participant& p) { coupling::match_nodes(bindings_, p, field_.mesh(), ctx_.name); }

  Checkpoint checkpoint() const { return field_.checkpoint(); }
  void restore(const Checkpoint& c) { field_.restore(c); }
  // The field's step; a compliance it writes (the contact broker's interface Newton) is computed
  // at the window's first solve (its tangent then) and sent unchanged for the window's other
  // iterations.
  NewtonReport solve_step(double t) {
    NewtonReport rep = field_.solve_step(t);
    if (!rep.converged || t == compliance_t_) return rep;
    if constexpr (requires(Field& f, const std::string& b) { f.interface_compliance(b); })
      for (const BodyBinding& b : bindings_)
        if (!b.read && b.quantity == Quantity::compliance) compliance_[b.boundary] = field_.interface_compliance(b.boundary);
    compliance_t_ = t;
    return rep;
  }
  void accept_step() { field_.accept_step(); }
  double time() const { return field_.time(); }
  StepVerdict verdict() const { return {}; }
  void save_state(StateFile& s) const { field_.save_state(s); }
  long n_free_dofs() const { return field_.n_free_dofs(); }

  std::vector<std::string> monitor_names() const { return detail::names_of(monitors_); }
  std::vector<double> monitor_values() const {
    std::vector<double> v;
    for (const Monitor& m : monitors_) v.push_back(detail::value_of(m, field_));
    return v;
  }
  const Mesh<2>* output_mesh() const { return &field_.mesh(); }
  std::vector<OutputField> output_fields() const { return field_.output_fields(); }
  void on_iteration(int, int) {}
  void on_window() {}
  void report(nlohmann::json&) const {}

 protected:
  // The body's bindings are read before its setup (a displacement it reads makes a Dirichlet
  // side); make_setup(bindings) returns the field's setup.
  template <class MakeSetup, class ReadMonitors>
  BodyAdapter(const ParticipantContext& ctx, MakeSetup make_setup, ReadMonitors read_monitors)
      : ctx_(ctx),
        bindings_(coupling::body_bindings(ctx.c, ctx.config, ctx.name)),
        field_(make_setup(bindings_)),
        monitors_(read_monitors(field_)),
        step_(ctx.c.root()["time"]["step"].as<double>()) {}

  // What write() sends for a compliance binding: zero before the first solve (the broker then
  // makes a plain update).
  std::vector<double> compliance(const BodyBinding& b) const {
    auto c = compliance_.find(b.boundary);
    const size_t n = 2 * field_.mesh().boundary_nodes(b.boundary).size();
    return c != compliance_.end() ? c->second : std::vector<double>(n * n, 0.0);
  }

  const ParticipantContext& ctx_;
  std::vector<BodyBinding> bindings_;
  Field field_;
  std::map<std::string, std::vector<double>> compliance_;  // per boundary
  double compliance_t_ = -1e300;
  std::vector<Monitor> monitors_;
  double step_;
};

}  // namespace asperity::app

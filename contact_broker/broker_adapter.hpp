#pragma once
// The contact broker as a coupling participant (app::CoupledField). For every contact interface
// of the case it reads the current positions of both surfaces (slave = first side, master =
// second side) and its normal multipliers lambda, computes the dual mortar coupling and weighted
// gaps, applies the complementarity update of eq:w_KKT,
//     lambda <- f_n + max(0, lambda - f_n - c_n g),
// and, for a poro layer as the slave, its pore pressure (the offset f_n of eq:w_KKT, integrated
// over the contacting part of the surface), and writes lambda back (it reads its own multipliers: the coupling accelerates them with the
// rest), the consistent nodal contact forces of both bodies and, where asked, the active-set
// flags. An active-set change is a topology change for the coupling (the accelerator drops the
// secants spanning it). Its "solve" is that update. Its field output is per pair, on the slave
// surface: results/contact_<pair>.xdmf with the contact pressure, gap, active and closed sets and
// the pore-pressure offset after every window, on the deformed surface.
#include <map>
#include <memory>

#include "app/coupled_field.hpp"
#include "contact_broker/mortar.hpp"

namespace asperity::contact {

class BrokerAdapter {
 public:
  static constexpr const char* program = "contact_broker";
  static constexpr const char* kind = "broker";
  struct Checkpoint {
    double t;
  };

  explicit BrokerAdapter(const app::ParticipantContext& ctx);

  std::vector<app::BodyBinding>& bindings() { return bindings_; }
  double max_step() const { return 1e300; }  // one update per coupling iteration
  void define_meshes(app::Participant&) {}
  void start(double t0, const std::optional<StateFile>& restart);
  void connect(app::Participant& p);

  void read(const app::BodyBinding& b, std::span<const double> values);
  std::vector<double> write(const app::BodyBinding& b) const;
  Checkpoint checkpoint() const { return {t_}; }
  // The active set is kept across iterations and windows: it is where the next update starts.
  void restore(const Checkpoint& c) { t_ = t_new_ = c.t; }
  NewtonReport solve_step(double t);
  void accept_step() { t_ = t_new_; }
  double time() const { return t_; }
  app::StepVerdict verdict() const { return {"", changed_}; }
  void save_state(StateFile& s) const;
  long n_free_dofs() const;

  std::vector<std::string> monitor_names() const;
  std::vector<double> monitor_values() const;
  const Mesh<2>* output_mesh() const { return nullptr; }
  std::vector<OutputField> output_fields() const { return {}; }
  void on_iteration(int, int iteration);
  void on_window();
  void report(nlohmann::json& extra) const;

 private:
  struct Side {
    std::string body, boundary;
    std::string mesh, position, force;  // coupling names
    std::vector<double> x;              // positions as last read
    // The interface Newton (interface_newton.hpp): the body's compliance, and the forces it
    // solved with in this iteration (read back) and in the one before (which produced x).
    std::string compliance;
    bool force_read_back = false;
    std::vector<double> C, f_in, f_used;
  };
  struct Pair {
    std::string name;
    Side slave, master;
    std::string lambda;        // data of the multipliers (on the slave mesh)
    std::string active_flags;  // optional: 1 on active slave nodes (a poro layer's no-outflow terms)
    std::string pore_pressure;  // optional: the slave layer's pore pressure, for the offset f_n
    double c_n = 0, search = 0.1;
    bool newton() const { return !slave.compliance.empty(); }
    std::vector<double> multipliers;  // as read, then updated
    std::vector<double> pressure;     // the slave's pore pressure as read (empty: a dry pair)
    std::vector<double> offset;       // f_n of the last update
    std::vector<double> slave_forces, master_forces;
    std::vector<char> active;
    // Closed: active, or closer than `closing` (no fluid film there): where f_n is integrated,
    // what the layer makes impermeable and the fluid closes (the flags written).
    std::vector<char> closed;
    double closing = 0;
    std::vector<double> restored;   // a restart's multipliers, for the first update
    std::vector<double> monitored;  // force, peak_pressure, active_nodes, active_width, pressure_spread
    std::string state_csv;          // the last update, per slave node
    std::vector<double> gap;        // weighted gap / D of the last update, per slave node
    std::unique_ptr<XdmfWriter> out;  // the interface's fields per window
    std::vector<double> x0;           // the output's reference: the slave mesh as defined
  };
  void read_pairs(const app::ParticipantContext& ctx);
  void check_initial_surfaces(const app::Participant& p) const;
  int update(Pair& pair, const app::Participant& p);
  // The update by the interface Newton, or false when the bodies' answers are not there yet.
  bool newton_update(Pair& pair, const MortarCoupling& mc, int& changes) const;
  static void check_newton(const Pair& pair, const app::ParticipantContext& ctx);
  void write_interface_fields(Pair& pair);

  const app::ParticipantContext& ctx_;
  std::vector<Pair> pairs_;
  std::vector<app::BodyBinding> bindings_;
  const app::Participant* participant_ = nullptr;
  double t_ = 0, t_new_ = 0;
  bool changed_ = false;
  int changes_in_window_ = 0, last_change_ = 0, newton_updates_ = 0, plain_updates_ = 0;
  std::vector<int> changes_per_window_, last_change_per_window_;
};

}  // namespace asperity::contact

#pragma once
// The participant API, in the style preCICE users know:
//
//   Participant p("fluid", config, options);
//   p.set_mesh("interface", coords, segments);   // meshes this participant owns
//   p.initialize();                              // meets the peers, exchanges meshes
//   while (p.is_coupling_ongoing()) {
//     if (p.requires_writing_checkpoint()) save();
//     double dt = std::min(my_dt, p.max_time_step_size());
//     p.read_data("interface", "displacement", values);
//     solve(dt);
//     p.write_data("interface", "force", forces);
//     p.advance(dt);
//     if (p.requires_reading_checkpoint()) restore();
//   }
//   p.finalize();
//
// Beyond preCICE: mark_topology_changed() (e.g. the contact active set changed in this
// iteration: the quasi-Newton secants spanning it are dropped) and request_window_cutback()
// (restart the window with a smaller size).
//
// The header shows no transport, wire format or FE type: the library's own users see only this
// file, config.hpp, records.hpp and errors.hpp.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coupling_lib/core/config.hpp"
#include "coupling_lib/core/errors.hpp"
#include "coupling_lib/core/records.hpp"

namespace asperity::coupling {

struct ParticipantOptions {
  std::string run_id;       // default: $ASPERITY_RUN_ID
  bool in_process = false;  // in-process transport and discovery (unit tests)
  std::string host = "127.0.0.1";
  double discovery_timeout_s = 60;
};

struct MeshView {
  int dim = 2;
  std::vector<double> coords;  // node-major
  std::vector<std::array<int, 2>> segments;
  int n_nodes() const { return int(coords.size()) / dim; }
};

struct ParticipantReport {
  int windows = 0, iterations_total = 0, iterations_max = 0;
  std::vector<int> iterations;        // per window
  std::vector<WindowRecord> records;  // controller only: measures, columns, acceleration time
  double coupling_s = 0;              // time inside advance() (exchange + acceleration + waiting)
  double solver_s = 0;                // time between advance() calls
  std::size_t bytes_sent = 0;
};

// One coupling iteration as the controller decided it (see Participant::set_iteration_observer).
struct IterationEvent {
  bool window_done = false;       // the window converged (or the scheme is explicit)
  bool converged = false;         // ... without a warning (allow_unconverged windows are not)
  int window = 0, iteration = 0;  // 1-based
  double t = 0, end = 0;          // the window's end when done, else its start; the run's end time
  std::vector<std::pair<std::string, double>> residuals;  // per measured data: |change| / |value|
  std::map<std::string, double> solve_s;                  // every participant's solve time in this iteration
  double acceleration_s = 0, wall_s = 0;                  // the acceleration; the wall time since the last decision
};

class Participant {
 public:
  Participant(std::string name, CouplingConfig config, ParticipantOptions options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  void set_mesh(const std::string& mesh, std::span<const double> coords,
                std::span<const std::array<int, 2>> segments = {});
  void initialize();
  // Restarts (before initialize): the values every data set had at the end of the window the run
  // restarts from, as window_values() gave them; the controller starts the first window from
  // them where the writer sends no initial data (a participant's data on a mesh it does not own).
  void set_restart_values(std::map<std::string, std::vector<double>> values);
  // The controller: every data set's value at the end of the last completed window; others: empty.
  std::map<std::string, std::vector<double>> window_values() const;
  // After initialize: every mesh, own or received (before: the own ones set so far).
  const MeshView& mesh(const std::string& name) const;
  bool knows_mesh(const std::string& name) const;

  bool is_coupling_ongoing() const;
  double max_time_step_size() const;
  bool is_time_window_complete() const;
  bool requires_writing_checkpoint() const;
  bool requires_reading_checkpoint() const;

  void write_data(const std::string& mesh, const std::string& data, std::span<const double> values);
  void read_data(const std::string& mesh, const std::string& data, std::span<double> values) const;
  void advance(double dt);
  void finalize();
  // Ends the coupling because this participant failed; peers stop with `reason`.
  void abort(const std::string& reason);

  void mark_topology_changed();
  void request_window_cutback(double factor, const std::string& reason);
  // This iteration's solve is good enough to iterate on but not to end the window with (e.g. the
  // fluid's interface moved more than a cell): should the window converge on it, it is redone at
  // half size instead; otherwise the iterations go on as usual.
  void reject_if_converged(const std::string& reason);

  double time() const;
  int window() const;
  int iteration() const;
  // (The controller's window records are copied here when asked, not after every iteration:
  // that copy grew with the run and was most of the coupling overhead of long runs.)
  const ParticipantReport& report() const;
  bool is_controller() const;
  const std::string& name() const;
  const CouplingConfig& config() const;
  // Called on the controller after every decision (other participants never call it): where a
  // driver shows progress. The library itself writes nothing but its log.
  void set_iteration_observer(std::function<void(const IterationEvent&)> observer);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A run id for this process's coupled run: $ASPERITY_RUN_ID, or an error telling how to set it.
std::string run_id_from_environment();

}  // namespace asperity::coupling

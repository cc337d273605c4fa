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
#include <Eigen/Dense>

#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "coupling_lib/channel.hpp"
#include "coupling_lib/config.hpp"
#include "coupling_lib/controller.hpp"

namespace asperity::coupling {

struct ParticipantOptions {
  std::string run_id;           // default: $ASPERITY_RUN_ID
  bool in_process = false;      // in-process transport and discovery (unit tests)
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
  std::vector<int> iterations;       // per window
  std::vector<WindowRecord> records;  // controller only: measures, columns, acceleration time
  double coupling_s = 0;              // time inside advance() (exchange + acceleration + waiting)
  double solver_s = 0;                // time between advance() calls
  std::size_t bytes_sent = 0;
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
  // After initialize: every mesh, own or received.
  const MeshView& mesh(const std::string& name) const;

  bool is_coupling_ongoing() const { return ongoing_; }
  double max_time_step_size() const;
  bool is_time_window_complete() const { return window_complete_; }
  bool requires_writing_checkpoint() const { return write_checkpoint_; }
  bool requires_reading_checkpoint() const { return read_checkpoint_; }

  void write_data(const std::string& mesh, const std::string& data, std::span<const double> values);
  void read_data(const std::string& mesh, const std::string& data, std::span<double> values) const;
  void advance(double dt);
  void finalize();
  // Ends the coupling because this participant failed; peers stop with `reason`.
  void abort(const std::string& reason);

  void mark_topology_changed() { topology_changed_ = true; }
  void request_window_cutback(double factor, const std::string& reason);
  // This iteration's solve is good enough to iterate on but not to end the window with (e.g. the
  // fluid's interface moved more than a cell): should the window converge on it, it is redone at
  // half size instead; otherwise the iterations go on as usual.
  void reject_if_converged(const std::string& reason);

  double time() const { return t_; }
  int window() const { return window_; }
  int iteration() const { return iteration_; }
  // (The controller's window records are copied here when asked, not after every iteration:
  // that copy grew with the run and was most of the coupling overhead of long runs.)
  const ParticipantReport& report() const {
    if (controller_) report_.records = controller_->records();
    return report_;
  }
  bool is_controller() const { return name_ == config_.controller_name(); }
  const std::string& name() const { return name_; }

 private:
  const DataConfig& checked_data(const std::string& mesh, const std::string& data) const;
  std::vector<std::string> peers() const;
  void controller_initialize();
  void member_initialize();
  void complete_window_controller();
  void complete_window_member();
  void apply(const wire::Status& s);
  void receive_first_data();  // serial controller: the first participant's outputs
  wire::DataExchange my_exchange();

  std::string name_;
  CouplingConfig config_;
  ParticipantOptions options_;
  std::unique_ptr<Channel> channel_;
  std::unique_ptr<Controller> controller_;
  std::map<std::string, MeshView> meshes_;
  std::map<std::string, Eigen::VectorXd> read_, written_;
  std::map<std::string, Eigen::VectorXd> member_outputs_;  // serial controller: first's outputs
  bool initialized_ = false, finalized_ = false, ongoing_ = true;
  bool write_checkpoint_ = false, read_checkpoint_ = false, window_complete_ = false;
  bool topology_changed_ = false;
  double cutback_factor_ = 0;
  std::string cutback_reason_, unacceptable_reason_;
  double t_ = 0, window_start_ = 0, window_size_ = 0;
  int window_ = 0, iteration_ = 0;
  mutable ParticipantReport report_;
  double last_advance_end_ = -1;
  double iteration_solve_s_ = 0;                 // this participant's solver time in this iteration
  std::map<std::string, double> peer_solve_s_;   // controller: every participant's, this iteration
  double last_decision_ = -1;                    // controller: when the previous iteration was decided
  Logger log_;
};

// A run id for this process's coupled run: $ASPERITY_RUN_ID, or an error telling how to set it.
std::string run_id_from_environment();

}  // namespace asperity::coupling

#pragma once
// The coupling configuration every participant of a run shares (from the case's `coupling:`
// section, or built in code). A digest of it is compared at the handshake.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace asperity::coupling {

enum class SchemeKind { serial_explicit, parallel_explicit, serial_implicit, parallel_implicit };

struct MeshConfig {
  std::string name;
  std::string owner;  // the participant that defines its nodes
  int dim = 2;
  // For body participants: the case interface whose sides are the mesh (each body uses its side).
  std::string interface;
};

struct DataConfig {
  std::string name;
  std::string mesh;
  int components = 1;  // 1 = scalar, dim = vector per node
  std::string writer;
  // May include the writer: it then reads back the accelerated value, i.e. state it carries
  // through the coupling iteration (the contact broker's multipliers).
  std::vector<std::string> readers;
  // What the values mean to field solvers: displacement, velocity, position, force, ... (empty:
  // the data's name).
  std::string quantity;
  const std::string& meaning() const { return quantity.empty() ? name : quantity; }
  // A compliance is a square matrix over the mesh's nodal vectors (row-major, (n c)^2 values):
  // how the writer's displacements answer its forces, for the contact broker's interface Newton.
  bool square() const { return meaning() == "compliance"; }
  long values(int n_nodes) const {
    const long n = long(n_nodes) * components;
    return square() ? n * n : n;
  }
};

// Square data is dense and held several times by the controller (inputs, outputs, the window's
// start): at most kMaxSquareRows rows (1500 nodes x 2 components, 72 MB); throws CouplingError
// saying so (and what to use instead) above that.
constexpr long kMaxSquareRows = 3000;
void check_square_size(const DataConfig& d, int n_nodes);

struct MeasureConfig {
  std::string data;
  std::optional<double> relative;  // ||x_out - x_in|| <= relative * ||x_out||
  std::optional<double> absolute;  // ||x_out - x_in|| <= absolute
};

struct AccelerationConfig {
  enum class Kind { none, constant, aitken, iqn_ils, iqn_imvj } kind = Kind::iqn_ils;
  double initial_relaxation = 0.1;  // constant omega, Aitken's first omega, IQN's first step
  int reuse = 8;                    // IQN-ILS: past windows whose columns are kept
  double filter = 1e-4;             // IQN-ILS QR2 filter: drop columns with |R_jj| < eps ||v_j||
  int max_columns = 100;
  // IQN-ILS: a residual growing more than this factor in one iteration drops the columns of
  // earlier windows (0 = never)
  double drop_reused_above = 0;
  int imvj_max_size = 4000;  // IQN-IMVJ: most accelerated values (its matrix is n^2 doubles)
  // Accelerated data; empty = serial: the data the first participant reads; parallel: all.
  std::vector<std::string> data;
  enum class Scaling { none, value } scaling = Scaling::value;  // per-data-set preconditioning
  // After a topology change: drop only the secant across it, or every stored secant.
  enum class TopologyChange { drop_spanning, drop_all } on_topology_change = TopologyChange::drop_all;
};

struct CouplingConfig {
  std::vector<std::string> participants;
  SchemeKind scheme = SchemeKind::serial_implicit;
  std::string first;       // serial schemes: who solves first (the other one is the controller)
  std::string controller;  // parallel schemes: who accelerates (default: the last participant)
  double window_size = 0.1;
  double start_time = 0;  // the first window starts here (a restart: the checkpoint's time)
  double end_time = 1.0;
  int min_iterations = 1;
  int max_iterations = 50;
  bool allow_unconverged = false;  // reaching max_iterations otherwise stops the run
  // A window whose residual grows by this factor over its first iteration diverged.
  double divergence_factor = 1e8;
  bool cutback_on_divergence = false;  // ... then restart it at half size instead of stopping
  // A window not converged after max_iterations is restarted at half size with a fresh
  // quasi-Newton history instead of stopping the run (or going on, allow_unconverged).
  bool cutback_on_max_iterations = false;
  int max_cutbacks = 4;
  // A participant that cannot solve an iterate after the window's first (a quasi-Newton step that
  // overshot) gets it moved halfway back to the last iterate everybody solved, up to this many
  // times per window, before the window is cut back (0 = cut back at once; docs/coupling.md).
  int iterate_backtracks = 0;
  double peer_timeout_s = 600;  // a peer silent this long while awaited has stopped answering
  // The values a window starts from: 0 = the last window's converged ones, 1 = extrapolated
  // linearly from the last two windows (a better first iterate when the interface moves).
  int extrapolation = 0;
  std::vector<MeshConfig> meshes;
  std::vector<DataConfig> data;
  std::vector<MeasureConfig> convergence;
  AccelerationConfig acceleration;

  bool implicit() const { return scheme == SchemeKind::serial_implicit || scheme == SchemeKind::parallel_implicit; }
  bool serial() const { return scheme == SchemeKind::serial_explicit || scheme == SchemeKind::serial_implicit; }
  // The participant that collects all data, decides and accelerates.
  const std::string& controller_name() const;
  const DataConfig& data_config(const std::string& name) const;
  const MeshConfig& mesh_config(const std::string& name) const;
  // Checks names and roles; throws CouplingError saying what to fix.
  void validate() const;
  std::uint64_t digest() const;
};

const char* to_string(SchemeKind k);
SchemeKind scheme_from_string(const std::string& s);

}  // namespace asperity::coupling

#pragma once
// The one standalone driver: the time loop of a field solver run on its own over the bodies of
// its type in a case, with field output, monitors, progress and the metrics epilogue. Each solver
// supplies its bodies as a StandaloneFields (how to step them, what to monitor, what it adds).
#include <map>
#include <string>
#include <vector>

#include "app/standalone_main.hpp"
#include "app/stepping.hpp"
#include "base/log.hpp"
#include "config/case_file.hpp"
#include "config/run_dir.hpp"
#include "fem/mesh.hpp"
#include "fem/xdmf_writer.hpp"

namespace asperity::app {

class StandaloneFields {
 public:
  virtual ~StandaloneFields() = default;
  // The bodies whose fields are written to results/<prefix><name>.h5 + .xdmf.
  virtual std::vector<std::string> output_names() const = 0;
  virtual const Mesh<2>& output_mesh(size_t body) const = 0;
  virtual std::vector<OutputField> output_fields(size_t body) const = 0;
  // What the start line says after the prefix ("2 bodies, 1234 unknowns"; the steps follow).
  virtual std::string describe() const = 0;
  virtual long dofs() const = 0;
  // Whether the state before the first step is one to write and monitor (the fluid's is not: its
  // pressure exists only once a step is solved).
  virtual bool initial_state_is_solution() const { return true; }
  // Advances every body from t_from to t_to; returns the most Newton iterations of any body.
  virtual int step(int s, double t_from, double t_to, SteppingStats& stats) = 0;
  virtual std::vector<std::string> monitor_names() const = 0;
  virtual std::vector<double> monitor_values() const = 0;
  // After every step (reference solutions, per-step output of its own); output: a field step.
  virtual void after_step(int s, double t, bool output) {}
  // The field's metrics once the run is over (errors, statistics), beside the monitors'.
  virtual void finish(std::map<std::string, double>& metrics, const SteppingStats& stats, int n_steps) {}
};

// Runs the case's time grid (time.start 0 ... end) over `fields`, writing the monitors to
// <prefix>monitors.csv and deriving the case's metrics from them.
RunResult run_fields(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix,
                     StandaloneFields& fields, const Logger& log);

}  // namespace asperity::app

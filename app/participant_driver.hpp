#pragma once
// The one participant driver: every field solver plays its coupling participant through it
// (`<solver> CASE --participant NAME --report FILE`, started by the orchestrator). It loads the
// case and the coupling section, builds the field's adapter (coupled_field.hpp), meets the peers,
// runs the coupling loop with checkpoints, and gives every participant the same restart files,
// monitor series, XDMF output, report and exit codes.
#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/coupled_field.hpp"
#include "config/run_dir.hpp"
#include "coupling_lib/binding/progress_observer.hpp"
#include "coupling_lib/binding/restart_files.hpp"
#include "fem/errors.hpp"

namespace asperity::app {

struct ParticipantArgs {
  std::string case_path, name, report;
  std::vector<std::string> overrides;
};

// Runs `body(context, participant slot)` with the case and coupling section loaded; any error is
// told to the peers (through the participant, once it exists), printed as
// "<program> (<name>): error: ..." and turned into the exit code (2 bad input, 1 otherwise).
int guarded_participant(const ParticipantArgs& args, std::string_view program,
                        const std::function<void(const ParticipantContext&, std::unique_ptr<Participant>&)>& body);

// Monitored values of a participant under the orchestrator: per window into
// $ASPERITY_RUN_DIR/<name>_monitors.csv (plotted; the orchestrator derives the case's metrics from
// it) and per coupling iteration into <name>_iterations.csv (how the fixed point was reached).
// Without a run directory or without monitors nothing is written.
class MonitorLog {
 public:
  MonitorLog(const std::string& name, const std::vector<std::string>& monitors);
  void iteration(int window, int iteration, double t, const std::vector<double>& values);
  void window(double t, const std::vector<double>& values);

 private:
  std::unique_ptr<TimeSeriesWriter> windows_, iterations_;
};

// Field output under the orchestrator ($ASPERITY_RUN_DIR/results/<name>.*), else null.
std::unique_ptr<XdmfWriter> run_dir_writer(const std::string& name, const Mesh<2>* mesh);

// The participant's report for the orchestrator: iterations, times, and the field's `extra`.
void write_report(const std::string& path, const Participant& p, double wall_s, const nlohmann::json& extra);

// The coupling loop: per iteration read the bound input data, solve the step, write the bound
// output data, advance; checkpoints as the scheme asks. Returns the Newton iterations.
template <CoupledField A, class OnIteration, class OnWindow>
int couple_field(Participant& p, A& a, OnIteration on_iteration, OnWindow on_window) {
  typename A::Checkpoint saved = a.checkpoint();
  int newton = 0;
  while (p.is_coupling_ongoing()) {
    if (p.requires_writing_checkpoint()) saved = a.checkpoint();
    const double dt = std::min(a.max_step(), p.max_time_step_size());
    for (const BodyBinding& b : a.bindings())
      if (b.read) a.read(b, coupling::read_binding(p, b));
    NewtonReport rep;
    try {
      rep = a.solve_step(p.time() + dt);
    } catch (const StepTooLargeError& e) {
      rep.converged = false;
      rep.failure = e.what();
    }
    newton += rep.iterations;
    const StepVerdict verdict = a.verdict();
    if (rep.converged && !verdict.unacceptable.empty()) p.reject_if_converged(verdict.unacceptable);
    if (verdict.topology_changed) p.mark_topology_changed();
    // A coupling iterate can be far from the solution (an overshooting quasi-Newton step): the
    // window is redone at half size rather than the run lost; the controller stops the run once
    // the window's cut-backs (coupling.max_cutbacks) are used up, with this reason.
    if (!rep.converged) {
      p.request_window_cutback(0.5, std::string(A::kind) + " '" + p.name() + "' could not solve the step to t = " +
                                        std::to_string(p.time() + dt) + ": " + rep.failure);
      // The failed state may have no meaning (an inverted element of an overshooting iterate);
      // the outputs the controller discards come from the window's start instead.
      a.restore(saved);
    }
    for (const BodyBinding& b : a.bindings())
      if (!b.read) coupling::write_binding(p, b, a.write(b));
    if (dt >= p.max_time_step_size() * (1 - 1e-10)) on_iteration(p.window(), p.iteration());
    p.advance(dt);
    if (p.requires_reading_checkpoint()) {
      a.restore(saved);
    } else {
      a.accept_step();
      if (p.is_time_window_complete()) on_window();
    }
  }
  return newton;
}

template <CoupledField A>
int run_participant(const ParticipantArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  return guarded_participant(args, A::program, [&](const ParticipantContext& ctx, std::unique_ptr<Participant>& slot) {
    A a(ctx);
    slot = std::make_unique<Participant>(ctx.name, ctx.config);
    Participant& p = *slot;
    a.define_meshes(p);
    coupling::RestartFiles restart(ctx.c, ctx.name);
    const std::optional<StateFile> state = restart.restart_state();
    const int windows_before = coupling::RestartFiles::windows_before(state);
    restart.continue_count(windows_before);
    coupling::report_progress(p, windows_before);
    a.start(ctx.config.start_time, state);
    if (state) {  // the peers start from this participant's restored interface: its initial data
      p.set_restart_values(coupling::coupling_values(*state));
      for (const BodyBinding& b : a.bindings())
        if (!b.read && ctx.config.mesh_config(b.mesh).owner == ctx.name) coupling::write_binding(p, b, a.write(b));
    }
    p.initialize();
    a.connect(p);
    MonitorLog monitors(ctx.name, a.monitor_names());
    std::unique_ptr<XdmfWriter> out = run_dir_writer(ctx.name, a.output_mesh());
    if (out) out->write_step(a.time(), a.output_fields());
    auto on_iteration = [&](int w, int i) {
      monitors.iteration(w, i, p.time() + p.max_time_step_size(), a.monitor_values());
      a.on_iteration(w, i);
    };
    auto on_window = [&] {
      monitors.window(a.time(), a.monitor_values());
      if (out) out->write_step(a.time(), a.output_fields());
      restart.window_done(a, p, !p.is_coupling_ongoing());
      a.on_window();
    };
    const int newton = restart.keep_state_on_failure(a, p, [&] { return couple_field(p, a, on_iteration, on_window); });
    p.finalize();
    nlohmann::json extra = {{"dofs", a.n_free_dofs()}, {"newton_iterations", newton}};
    a.report(extra);
    write_report(args.report, p, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), extra);
  });
}

}  // namespace asperity::app

#pragma once
// The coupling loop of a field-solver body: per iteration read the bound input data, solve the
// step, write the bound output data, advance; checkpoints as the scheme asks. Field offers
// checkpoint() / restore(), solve_step(t) -> NewtonReport, accept_step(), time().
#include <algorithm>
#include <string>
#include <vector>

#include "coupling_lib/binding/body_binding.hpp"
#include "fem/errors.hpp"
#include "fem/newton.hpp"

namespace asperity::coupling {

// read(binding, values) applies input; write(binding) returns output in boundary-node order;
// on_iteration(window, iteration) runs after the window's last step of every coupling iteration
// (before the exchange), on_window() after every completed window. Returns the Newton iterations.
template <class Field, class Read, class Write, class OnWindow, class OnIteration>
int couple_body(Participant& p, Field& field, const std::vector<BodyBinding>& bindings, double step,
                const std::string& label, Read read, Write write, OnWindow on_window, OnIteration on_iteration) {
  typename Field::Checkpoint saved = field.checkpoint();
  int newton = 0;
  while (p.is_coupling_ongoing()) {
    if (p.requires_writing_checkpoint()) saved = field.checkpoint();
    const double dt = std::min(step, p.max_time_step_size());
    for (const auto& b : bindings)
      if (b.read) read(b, read_binding(p, b));
    NewtonReport rep;
    try {
      rep = field.solve_step(p.time() + dt);
    } catch (const StepTooLargeError& e) {
      rep.converged = false;
      rep.failure = e.what();
    }
    newton += rep.iterations;
    if constexpr (requires { field.oversized_motion(); })  // the fluid: solved, but not to end a window on
      if (rep.converged && !field.oversized_motion().empty()) p.reject_if_converged(field.oversized_motion());
    // A coupling iterate can be far from the solution (an overshooting quasi-Newton step): the
    // window is redone at half size rather than the run lost; the controller stops the run once
    // the window's cut-backs (coupling.max_cutbacks) are used up, with this reason.
    if (!rep.converged)
      p.request_window_cutback(0.5, label + " could not solve the step to t = " + std::to_string(p.time() + dt) +
                                        ": " + rep.failure);
    for (const auto& b : bindings)
      if (!b.read) write_binding(p, b, write(b));
    if (dt >= p.max_time_step_size() * (1 - 1e-10)) on_iteration(p.window(), p.iteration());
    p.advance(dt);
    if (p.requires_reading_checkpoint()) {
      field.restore(saved);
    } else {
      field.accept_step();
      if (p.is_time_window_complete()) on_window();
    }
  }
  return newton;
}

template <class Field, class Read, class Write, class OnWindow>
int couple_body(Participant& p, Field& field, const std::vector<BodyBinding>& bindings, double step,
                const std::string& label, Read read, Write write, OnWindow on_window) {
  return couple_body(p, field, bindings, step, label, read, write, on_window, [](int, int) {});
}

}  // namespace asperity::coupling

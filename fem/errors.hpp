#pragma once
// Errors of the FE core: solves that cannot continue and trial states without physical meaning.
// They are user errors (base/errors.hpp): the message says what to change in the input.
#include <string>

#include "base/errors.hpp"

namespace asperity {

// A solve that cannot continue (divergence, singular system, ...).
class SolverError : public UserError {
 public:
  using UserError::UserError;
};

// The step asked for is too large for the solver to take at all (a body moving more than a cell
// of the fluid grid); a smaller one would work. Coupled solvers ask for a window cut-back.
class StepTooLargeError : public SolverError {
 public:
  using SolverError::SolverError;
};

// A trial state with no physical meaning at a point of an element (inverted element, no admissible
// porosity, ...): Newton's line search rejects the step instead of failing the solve.
class LocalStateError : public SolverError {
 public:
  using SolverError::SolverError;
};

// J <= 0 at a quadrature point: the element is inverted.
class InvertedElementError : public LocalStateError {
 public:
  InvertedElementError(int element, int qp, double J)
      : LocalStateError("element " + std::to_string(element) + " is inverted (J = " + std::to_string(J) +
                        " at quadrature point " + std::to_string(qp) + ")"),
        element_(element),
        J_(J) {}
  int element() const { return element_; }
  double J() const { return J_; }

 private:
  int element_;
  double J_;
};

}  // namespace asperity

#pragma once
// Errors of the coupling library. All are user-facing: they name the participant, data set,
// window and iteration involved.
#include "base/errors.hpp"

namespace asperity::coupling {

// Bad configuration or API use (unknown data name, wrong size, ...).
class CouplingError : public UserError {
 public:
  using UserError::UserError;
};

// A malformed, truncated, oversized or wrong-version message.
class ProtocolError : public CouplingError {
 public:
  using CouplingError::CouplingError;
};

// A peer died, stopped answering, or stopped with an error.
class PeerLostError : public CouplingError {
 public:
  PeerLostError(std::string peer, const std::string& what) : CouplingError(what), peer_(std::move(peer)) {}
  const std::string& peer() const { return peer_; }

 private:
  std::string peer_;
};

// The coupled iteration failed (no convergence within max_iterations, divergence).
class ConvergenceError : public CouplingError {
 public:
  using CouplingError::CouplingError;
};

}  // namespace asperity::coupling

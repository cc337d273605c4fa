#pragma once
// Which participants a scene needs, derived from the case: only the solvers its fields and
// interfaces require (no contact interface, no contact broker; no roughness layer, no poro
// solver); a single-field scene runs its solver uncoupled.
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::orchestrator {

struct PlannedParticipant {
  std::string name;        // participant name (coupling) or the solver's name (uncoupled)
  std::string executable;  // a program name (found next to the orchestrator) or a path
  std::string role;        // solid, poro, fluid, contact, or custom
  std::vector<std::string> args;
};

struct Plan {
  bool coupled = false;
  std::vector<PlannedParticipant> participants;
};

// Throws InputError (at the case line) when the scene cannot be planned.
Plan make_plan(const cfg::CaseFile& c);

}  // namespace asperity::orchestrator

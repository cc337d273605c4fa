#pragma once
// The orchestrator's live display and coupling report read one JSON line per coupling iteration
// from $ASPERITY_PROGRESS_FILE (base/progress.hpp). A driver installs this observer on its
// participant; on every participant but the controller it never fires, and without a progress
// file it writes nothing.
#include <string>

#include "coupling_lib/core/participant.hpp"

namespace asperity::coupling {

// `windows_before`: windows of the runs a restart continues, added to the window numbers.
void report_progress(Participant& p, int windows_before = 0);
// The JSON object of one iteration, as the orchestrator parses it (orchestrator/run.cpp).
std::string progress_line(const IterationEvent& e, int windows_before = 0);

}  // namespace asperity::coupling

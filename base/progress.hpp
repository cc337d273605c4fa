#pragma once
// Progress lines for the orchestrator's live display: when $ASPERITY_PROGRESS_FILE names a file,
// each call appends one JSON object per line and flushes. Without it, nothing happens.
#include <string>

namespace asperity {

class Progress {
 public:
  static void write(const std::string& json_object);
};

}  // namespace asperity

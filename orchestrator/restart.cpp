#include "orchestrator/restart.hpp"

#include <filesystem>
#include <set>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "coupling_lib/binding/restart_files.hpp"
#include "fem/state_file.hpp"

namespace asperity::orchestrator {
namespace fs = std::filesystem;

RestartPoint find_restart(const std::string& run_dir, const std::vector<std::string>& participants) {
  RestartPoint r;
  r.checkpoint_dir = fs::absolute(run_dir + "/checkpoint").lexically_normal().string();
  if (!fs::is_directory(r.checkpoint_dir))
    throw UserError("--restart-from " + run_dir +
                    ": no checkpoint/ directory there (a coupled run writes one "
                    "every output.checkpoint_every windows and after its last)");
  std::set<double> common;
  for (size_t k = 0; k < participants.size(); ++k) {
    std::set<double> times;
    for (bool previous : {false, true}) {
      const std::string path = coupling::state_path(r.checkpoint_dir, participants[k], previous);
      if (fs::exists(path)) times.insert(StateFile::read(path).scalar("t"));
    }
    if (times.empty())
      throw UserError("--restart-from " + run_dir + ": no state of participant '" + participants[k] + "' in " +
                      r.checkpoint_dir +
                      " (the solvers and the contact broker write restart states; a program swapped in "
                      "for one may not)");
    if (k == 0) {
      common = times;
    } else {
      std::set<double> both;
      for (double t : common)
        for (double u : times)
          if (coupling::same_time(t, u)) both.insert(t);
      common = both;
    }
  }
  if (common.empty())
    throw UserError("--restart-from " + run_dir + ": the participants' states are of different times (" +
                    join(participants) + "); the run stopped while they wrote them twice in a row");
  r.t = *common.rbegin();
  return r;
}

}  // namespace asperity::orchestrator

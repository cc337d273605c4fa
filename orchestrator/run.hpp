#pragma once
// `orchestrator run`: validate, plan, launch, follow, summarise, plot.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace asperity::orchestrator {

struct RunOptions {
  std::string case_path, out;
  std::vector<std::string> overrides;
  bool post_process = true;  // plots and the combined XDMF
  std::string restart_from;  // a run directory whose checkpoint/ the run starts from
  bool force = false;        // --out may be an existing run directory: its contents are replaced
  std::string hosts_file;    // --hosts: where participants run (else the case's hosts:, else here)
};

struct RunOutcome {
  int exit_code = 0;
  std::string run_dir;
  nlohmann::json summary;
};

RunOutcome run_case(const RunOptions& options);
// Validation as `run` does it before launching: schema, cross-references, coupling, plan.
// Prints the problem and returns false if there is one.
// With `hosts_file` (or a hosts: section) the placement is checked too, and each host the run
// would use is reached to confirm its address is its own.
bool validate_case(const std::string& path, const std::vector<std::string>& overrides,
                   const std::string& hosts_file = "");
// Plots and results.xdmf of a run directory (tools/run_post.py).
int post_process(const std::string& run_dir);
// `orchestrator plot RUN_DIR`: post-processes a run directory again and lists what it wrote;
// UserError for a folder that is not a run.
int plot_run(const std::string& run_dir);

}  // namespace asperity::orchestrator

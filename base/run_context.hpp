#pragma once
// What the orchestrator tells a process through its environment, read once. A participant
// started by `orchestrator run` finds its run directory, restart directory, run id and progress
// file here; a program run by hand sees them empty and writes nothing it was not asked to.
// The orchestrator sets the variables under the names below (orchestrator/run.cpp).
#include <optional>
#include <string>

namespace asperity {

namespace env {
inline constexpr const char* run_id = "ASPERITY_RUN_ID";                // shared by a run's participants
inline constexpr const char* run_dir = "ASPERITY_RUN_DIR";              // the run directory
inline constexpr const char* restart_dir = "ASPERITY_RESTART_DIR";      // checkpoint/ of the run continued
inline constexpr const char* progress_file = "ASPERITY_PROGRESS_FILE";  // progress.jsonl
inline constexpr const char* orchestrated = "ASPERITY_ORCHESTRATED";    // stderr goes to logs/ already
inline constexpr const char* debug = "ASPERITY_DEBUG";                  // debug lines into the logs
inline constexpr const char* dds_domain = "ASPERITY_DDS_DOMAIN";        // DDS domain id (tests)
inline constexpr const char* contact_trace = "ASPERITY_CONTACT_TRACE";  // active-set trace on stderr
inline constexpr const char* host = "ASPERITY_HOST";                    // the host's name in the hosts file
inline constexpr const char* bind_address = "ASPERITY_BIND_ADDRESS";    // listen there too (other hosts)
inline constexpr const char* curve_keys = "ASPERITY_CURVE_KEYS";        // the run's keys of this participant
}  // namespace env

struct RunContext {
  std::string run_id, run_dir, restart_dir, progress_file;
  std::string host_name, bind_address, curve_keys;  // placed on a host of a hosts file
  bool orchestrated = false, debug = false, contact_trace = false;
  std::optional<int> dds_domain;

  // The process's context, read from the environment at the first call.
  static const RunContext& get();
  // The context of an environment given as a lookup (tests).
  template <class Lookup>
  static RunContext from(Lookup lookup);

  bool in_run_dir() const { return !run_dir.empty(); }
  // run_dir/relative, or "" outside a run directory.
  std::string path(const std::string& relative) const {
    return run_dir.empty() ? std::string() : run_dir + "/" + relative;
  }
};

template <class Lookup>
RunContext RunContext::from(Lookup lookup) {
  auto text = [&](const char* name) {
    const char* v = lookup(name);
    return v ? std::string(v) : std::string();
  };
  RunContext c;
  c.run_id = text(env::run_id);
  c.run_dir = text(env::run_dir);
  c.restart_dir = text(env::restart_dir);
  c.progress_file = text(env::progress_file);
  c.host_name = text(env::host);
  c.bind_address = text(env::bind_address);
  c.curve_keys = text(env::curve_keys);
  c.orchestrated = lookup(env::orchestrated) != nullptr;
  c.debug = lookup(env::debug) != nullptr;
  c.contact_trace = lookup(env::contact_trace) != nullptr;
  if (const std::string d = text(env::dds_domain); !d.empty()) c.dds_domain = std::stoi(d);
  return c;
}

}  // namespace asperity

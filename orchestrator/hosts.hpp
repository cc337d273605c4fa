#pragma once
// The hosts of a run and where each participant goes: read from a hosts file (`--hosts`) or the
// case's `hosts:` section, checked (unknown hosts, shared or foreign addresses), and turned into
// a placement. Without either, every participant runs here on loopback, as always.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "orchestrator/plan.hpp"

namespace asperity::orchestrator {

struct SshLogin {
  std::string host;  // login destination ("" = the host's address)
  std::string user, key, known_hosts;
  int port = 22;
  std::vector<std::string> options;
};

struct Host {
  std::string name, address, workdir, bin_dir, mpi_host;
  bool shared_fs = true;
  std::optional<SshLogin> ssh;
  std::string origin;  // "file:line" of its address, for messages
};

struct Hosts {
  std::string launcher = "local";  // local, ssh or mpirun
  std::vector<Host> hosts;
  const Host* find(const std::string& name) const;
};

struct Placement {
  bool distributed = false;             // the participants span several hosts
  std::string local_host;               // the orchestrator's host ("" without hosts)
  std::map<std::string, std::string> host_of;  // participant -> host name
  Hosts hosts;
  const Host& host(const std::string& participant) const { return *hosts.find(host_of.at(participant)); }
  bool is_local(const std::string& participant) const { return host_of.at(participant) == local_host; }
};

// The placement of the plan's participants. `hosts_file` ("" = the case's section, if any).
// Throws InputError at the line of a bad entry.
Placement place(const cfg::CaseFile& c, const Plan& plan, const std::string& hosts_file);

// Reaches every host the placement uses but this one (ssh) and checks that its address is one
// of its own; throws UserError naming the host file's line otherwise.
void check_hosts_reachable(const Placement& p);

// The addresses this machine has (every interface).
std::vector<std::string> local_addresses();

}  // namespace asperity::orchestrator

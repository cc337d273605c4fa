#pragma once
// What the orchestrator does on other hosts over OpenSSH: the participant's command line there
// (its work directory, environment, and a watcher that stops it when the session ends, which is
// how TERM reaches it), the host's own addresses, the run's keys shipped with mode 0600, and the
// results gathered back. Every command is an argv for the `ssh` client, key-only (BatchMode).
#include <map>
#include <string>
#include <vector>

#include "orchestrator/hosts.hpp"

namespace asperity::orchestrator {

std::string shell_quote(const std::string& s);

// argv of `ssh ... HOST -- COMMAND`; a lost link ends it within about 3 s (ServerAlive).
std::vector<std::string> ssh_argv(const Host& h, const std::string& command);

// The shell command that runs a participant on the host: in `dir`, with `env`, its stdin the
// session: when the session ends (the orchestrator closed it or the link broke), the participant
// gets TERM, and KILL `grace_s` later.
std::string participant_command(const std::string& dir, const std::map<std::string, std::string>& env,
                                const std::string& executable, const std::vector<std::string>& args, double grace_s);

// Runs a command on the host and returns its output; throws UserError naming the host when ssh
// fails (unreachable, refused key, unknown host key). `input` goes to its stdin.
std::string run_on(const Host& h, const std::string& command, const std::string& input = "");

// The host's addresses, as it reports them (ip -o addr / hostname -I).
std::vector<std::string> remote_addresses(const Host& h);

// Copies the host's `remote_dir` into `local_dir` (tar over ssh); files that both have are
// appended to (progress.jsonl), others added. Returns "" or what went wrong.
std::string gather_results(const Host& h, const std::string& remote_dir, const std::string& local_dir);

// One participant of an mpirun launch: its own app context on its host.
struct MpiApp {
  const Host* host = nullptr;
  std::string name, dir, executable, log, exit_file;
  std::vector<std::string> args;
  std::map<std::string, std::string> env;
};

// `mpirun` with one app context per participant (OpenMPI's MPMD syntax, `-np 1 --host H cmd :
// ...`), its daemons started over ssh with the first host's login that has one. Each app runs its
// participant through a shell that drops mpirun's own variables (the participant initialises MPI
// as a program of its own: participants share no MPI communicator), writes the log and, at the
// end, the exit code to `exit_file`, and passes TERM on.
std::vector<std::string> mpirun_argv(const Hosts& hosts, const std::vector<MpiApp>& apps, bool as_root);
std::string mpi_app_command(const MpiApp& app);

// Whether the host answers a TCP connection to its ssh port within `timeout_s` (a refused
// connection counts as an answer: the host is there). Used to tell a lost host from a failed
// participant when the launcher cannot say (mpirun waits on a vanished daemon).
bool host_answers(const Host& h, double timeout_s);

// Cyclone DDS configuration, inline (CYCLONEDDS_URI takes XML), for a participant on `self`:
// its address only, multicast off, unicast discovery of every host of the run.
std::string dds_config(const Host& self, const Hosts& all);

}  // namespace asperity::orchestrator

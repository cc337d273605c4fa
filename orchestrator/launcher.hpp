#pragma once
// Starting participant processes and watching them. Only processes started here are ever
// signalled, by their PID.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace asperity::orchestrator {

struct ChildProcess {
  std::string name, executable, log;
  pid_t pid = -1;
  bool running = false;
  int exit_code = 0;    // valid when !running
  int signal = 0;       // > 0 if it ended by a signal
  double ended_at = 0;  // seconds since launch
  double peak_memory_mb = 0;  // its largest resident set (valid when !running)
  std::string host;           // "" here; else the host it runs on, through `executable` (ssh)
  int session_fd = -1;        // its stdin, kept open by us: closing it ends a remote session
};

class Launcher {
 public:
  Launcher();
  ~Launcher();  // stops whatever still runs
  Launcher(const Launcher&) = delete;
  Launcher& operator=(const Launcher&) = delete;

  // Starts `executable` (a path, or a name looked up next to the orchestrator and on PATH) with
  // stdout and stderr into `log`. Throws UserError if it cannot be found.
  void start(const std::string& name, const std::string& executable, const std::vector<std::string>& args,
             const std::map<std::string, std::string>& env, const std::string& log);
  // Starts a session to another host (an ssh client running the participant there): its stdin
  // is a pipe held here, and stopping it closes the pipe, upon which the far side sends TERM.
  void start_remote(const std::string& name, const std::string& host, const std::vector<std::string>& argv,
                    const std::string& log);
  // Reaps children that ended; returns true if any did.
  bool poll();
  // SIGTERM to every running child (a remote session: its stdin closed), SIGKILL to those still
  // running after `grace_s`.
  void stop_all(double grace_s);
  std::vector<ChildProcess>& children() { return children_; }
  const std::vector<ChildProcess>& children() const { return children_; }
  bool any_running() const;
  static std::string find_executable(const std::string& name);

 private:
  void spawn(ChildProcess c, const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
             bool session);
  std::vector<ChildProcess> children_;
  double t0_;
};

}  // namespace asperity::orchestrator

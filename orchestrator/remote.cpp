#include "orchestrator/remote.hpp"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/errors.hpp"

namespace asperity::orchestrator {
namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::vector<std::string> ssh_argv(const Host& h, const std::string& command) {
  const SshLogin l = h.ssh.value_or(SshLogin{});
  std::vector<std::string> a{"ssh", "-T", "-o", "BatchMode=yes", "-o", "ConnectTimeout=5", "-o",
                             "ServerAliveInterval=1", "-o", "ServerAliveCountMax=2", "-o", "LogLevel=ERROR"};
  if (!l.key.empty()) a.insert(a.end(), {"-i", l.key, "-o", "IdentitiesOnly=yes"});
  if (!l.known_hosts.empty()) a.insert(a.end(), {"-o", "UserKnownHostsFile=" + l.known_hosts});
  for (const std::string& o : l.options) a.insert(a.end(), {"-o", o});
  a.insert(a.end(), {"-p", std::to_string(l.port), (l.user.empty() ? "" : l.user + "@") + (l.host.empty() ? h.address : l.host), "--", command});
  return a;
}

namespace {
// `env K=V ... PROGRAM ARGS`, every word quoted for sh.
std::string env_command(const std::map<std::string, std::string>& env, const std::string& executable,
                        const std::vector<std::string>& args) {
  std::string run = "env";
  for (const auto& [k, v] : env) run += " " + shell_quote(k + "=" + v);
  run += " " + shell_quote(executable);
  for (const std::string& a : args) run += " " + shell_quote(a);
  return run;
}
}  // namespace

std::string participant_command(const std::string& dir, const std::map<std::string, std::string>& env,
                                const std::string& executable, const std::vector<std::string>& args, double grace_s) {
  const std::string run = env_command(env, executable, args);
  char grace[32];
  std::snprintf(grace, sizeof grace, "%g", grace_s);
  // fd 3 keeps the session; the participant's stdin is /dev/null. An asynchronous list's stdin
  // would be /dev/null too (POSIX), hence the explicit <&3 of the watcher.
  return "exec 3<&0 </dev/null; cd " + shell_quote(dir) + " || { echo \"asperity: no directory " + dir +
         " on host $(hostname)\" >&2; exit 96; }; " + run + " 3<&- & c=$!; " +
         "( while read -r l <&3; do :; done; kill -TERM $c 2>/dev/null; sleep " + grace +
         "; kill -KILL $c 2>/dev/null ) & w=$!; wait $c; rc=$?; kill $w 2>/dev/null; exit $rc";
}

namespace {
// Runs argv with `input` on its stdin; returns exit status and output (stdout and stderr).
int run_argv(const std::vector<std::string>& argv, const std::string& input, std::string& output) {
  std::string cmd;
  for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + shell_quote(a);
  const fs::path in = fs::temp_directory_path() / ("asperity-in-" + std::to_string(getpid()));
  {
    std::ofstream f(in);
    f << input;
  }
  cmd += " < " + shell_quote(in.string()) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = pclose(p);
  fs::remove(in);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

std::string run_on(const Host& h, const std::string& command, const std::string& input) {
  std::string out;
  const int rc = run_argv(ssh_argv(h, command), input, out);
  if (rc == 255)
    throw UserError("cannot reach host '" + h.name + "' (" + h.address + ") over ssh: " +
                    (out.empty() ? std::string("no answer") : out.substr(0, out.find_last_not_of('\n') + 1)) +
                    "\n  hint: check its ssh section (user, key, known_hosts, port); the launcher logs in "
                    "without a password (BatchMode)");
  if (rc != 0)
    throw UserError("on host '" + h.name + "': `" + command.substr(0, 60) + "` failed (exit " + std::to_string(rc) +
                    "): " + out.substr(0, 400));
  return out;
}

std::vector<std::string> remote_addresses(const Host& h) {
  const std::string out = run_on(h, "ip -o addr show 2>/dev/null || hostname -I");
  std::vector<std::string> found;
  std::istringstream words(out);
  for (std::string w; words >> w;) {
    if (auto slash = w.find('/'); slash != std::string::npos) w = w.substr(0, slash);
    found.push_back(w);
  }
  return found;
}

std::string gather_results(const Host& h, const std::string& remote_dir, const std::string& local_dir) {
  const fs::path staging = fs::path(local_dir) / (".gather-" + h.name);
  fs::remove_all(staging);
  fs::create_directories(staging);
  std::string cmd;
  for (const std::string& a : ssh_argv(h, "tar -C " + shell_quote(remote_dir) + " --exclude=./.keys -cf - ."))
    cmd += (cmd.empty() ? "" : " ") + shell_quote(a);
  cmd += " | tar -C " + shell_quote(staging.string()) + " -xf - 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0) return "copying " + remote_dir + " from host '" + h.name + "' failed (status " + std::to_string(status) + ")";
  for (const auto& e : fs::recursive_directory_iterator(staging)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), staging);
    const fs::path to = fs::path(local_dir) / rel;
    fs::create_directories(to.parent_path());
    if (fs::exists(to)) {  // lines of several participants (progress.jsonl)
      std::ofstream(to, std::ios::app) << std::ifstream(e.path()).rdbuf();
    } else {
      fs::rename(e.path(), to);
    }
  }
  fs::remove_all(staging);
  return "";
}

std::string mpi_app_command(const MpiApp& app) {
  const std::string run = env_command(app.env, app.executable, app.args);
  return "for v in $(env | sed -n 's/^\\(OMPI_[A-Za-z0-9_]*\\|PMIX_[A-Za-z0-9_]*\\|OPAL_[A-Za-z0-9_]*\\)=.*/\\1/p'); "
         "do unset $v; done; cd " +
         shell_quote(app.dir) + " || exit 96; mkdir -p logs; exec >> " + shell_quote(app.log) + " 2>&1; " + run +
         " & c=$!; trap 'kill -TERM $c 2>/dev/null' TERM INT; wait $c; rc=$?; "
         "if kill -0 $c 2>/dev/null; then wait $c; rc=$?; fi; echo $rc > " +
         shell_quote(app.exit_file) + "; exit $rc";
}

std::vector<std::string> mpirun_argv(const Hosts& hosts, const std::vector<MpiApp>& apps, bool as_root) {
  std::vector<std::string> a{"mpirun"};
  if (as_root) a.push_back("--allow-run-as-root");
  std::string networks;
  for (const Host& h : hosts.hosts)
    networks += (networks.empty() ? "" : ",") + h.address + (h.address.find(':') == std::string::npos ? "/32" : "/128");
  // Its daemons talk over the hosts' addresses only; the participants use no MPI transport.
  a.insert(a.end(), {"--mca", "oob_tcp_if_include", networks, "--mca", "btl", "self"});
  for (const Host& h : hosts.hosts)
    if (h.ssh) {
      const SshLogin& l = *h.ssh;
      std::string rsh = "-T -o BatchMode=yes -o ConnectTimeout=5 -o ServerAliveInterval=1 -o ServerAliveCountMax=2";
      if (!l.key.empty()) rsh += " -i " + l.key + " -o IdentitiesOnly=yes";
      if (!l.known_hosts.empty()) rsh += " -o UserKnownHostsFile=" + l.known_hosts;
      if (!l.user.empty()) rsh += " -l " + l.user;
      if (l.port != 22) rsh += " -p " + std::to_string(l.port);
      for (const std::string& o : l.options) rsh += " -o " + o;
      a.insert(a.end(), {"--mca", "plm_rsh_args", rsh});
      break;
    }
  for (size_t i = 0; i < apps.size(); ++i) {
    if (i) a.push_back(":");
    const Host& h = *apps[i].host;
    a.insert(a.end(), {"-np", "1", "--host", h.mpi_host.empty() ? h.address : h.mpi_host, "sh", "-c",
                       mpi_app_command(apps[i])});
  }
  return a;
}

bool host_answers(const Host& h, double timeout_s) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_flags = AI_NUMERICHOST;
  hints.ai_socktype = SOCK_STREAM;
  const int port = h.ssh ? h.ssh->port : 22;
  if (getaddrinfo(h.address.c_str(), std::to_string(port).c_str(), &hints, &found) != 0) return false;
  const int fd = socket(found->ai_family, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  bool answered = false;
  if (fd >= 0) {
    if (connect(fd, found->ai_addr, found->ai_addrlen) == 0) {
      answered = true;
    } else if (errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      if (poll(&p, 1, int(timeout_s * 1000)) == 1) {
        int err = 0;
        socklen_t len = sizeof err;
        getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
        answered = err == 0 || err == ECONNREFUSED;
      }
    } else {
      answered = errno == ECONNREFUSED;
    }
    close(fd);
  }
  freeaddrinfo(found);
  return answered;
}

std::string dds_config(const Host& self, const Hosts& all) {
  std::string peers;
  for (const Host& h : all.hosts) peers += "<Peer address=\"" + h.address + "\"/>";
  return "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"" + self.address +
         "\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><Peers>" + peers +
         "</Peers><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>"
         "</Discovery></Domain></CycloneDDS>";
}

}  // namespace asperity::orchestrator

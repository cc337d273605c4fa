#include "orchestrator/launcher.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "base/errors.hpp"

namespace asperity::orchestrator {
namespace {
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

Launcher::Launcher() : t0_(now_s()) {}

Launcher::~Launcher() { stop_all(2.0); }

std::string Launcher::find_executable(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.find('/') != std::string::npos) {
    if (fs::exists(name)) return fs::absolute(name).string();
    throw UserError("program '" + name + "' does not exist");
  }
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(self.parent_path() / name)) return (self.parent_path() / name).string();
  if (const char* path = std::getenv("PATH")) {
    std::string p = path;
    size_t a = 0;
    while (a <= p.size()) {
      size_t b = p.find(':', a);
      if (b == std::string::npos) b = p.size();
      fs::path cand = fs::path(p.substr(a, b - a)) / name;
      if (!p.substr(a, b - a).empty() && access(cand.c_str(), X_OK) == 0) return cand.string();
      a = b + 1;
    }
  }
  throw UserError("program '" + name + "' was not found next to the orchestrator (" +
                  (ec ? std::string("?") : self.parent_path().string()) +
                  ") or on PATH; it may "
                  "not be built yet, or name its path in participants.<name>.executable");
}

void Launcher::start(const std::string& name, const std::string& executable, const std::vector<std::string>& args,
                     const std::map<std::string, std::string>& env, const std::string& log) {
  ChildProcess c;
  c.name = name;
  c.executable = find_executable(executable);
  c.log = log;
  spawn(c, args, env, false);
}

void Launcher::start_remote(const std::string& name, const std::string& host, const std::vector<std::string>& argv,
                            const std::string& log) {
  ChildProcess c;
  c.name = name;
  c.host = host;
  c.executable = find_executable(argv.at(0));
  c.log = log;
  spawn(c, std::vector<std::string>(argv.begin() + 1, argv.end()), {}, true);
}

void Launcher::spawn(ChildProcess c, const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                     bool session) {
  const std::string& exe = c.executable;
  const std::string& log = c.log;
  int pipe_fds[2] = {-1, -1};
  if (session && pipe2(pipe_fds, O_CLOEXEC) != 0)
    throw UserError("cannot start '" + c.name + "': " + std::strerror(errno));
  const pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) throw UserError("cannot start '" + c.name + "': " + std::strerror(errno));
  if (pid == 0) {
    if (session) dup2(pipe_fds[0], 0);  // dup2 clears close-on-exec on the copy
    int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    // Ctrl-C and a hang-up reach the orchestrator, which stops everyone in order; if it dies
    // without doing so (killed), its participants get SIGTERM from the kernel.
    signal(SIGINT, SIG_IGN);
    signal(SIGHUP, SIG_IGN);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(1);  // it died before the line above
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "orchestrator: cannot execute %s: %s\n", exe.c_str(), std::strerror(errno));
    _exit(127);
  }
  c.pid = pid;
  c.running = true;
  if (session) {
    close(pipe_fds[0]);
    c.session_fd = pipe_fds[1];
  }
  children_.push_back(c);
}

bool Launcher::poll() {
  bool changed = false;
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    struct rusage usage {};
    pid_t r = wait4(c.pid, &status, WNOHANG, &usage);
    if (r != c.pid) continue;
    c.running = false;
    if (c.session_fd >= 0) close(c.session_fd), c.session_fd = -1;
    c.peak_memory_mb = double(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
    c.ended_at = now_s() - t0_;
    if (WIFEXITED(status)) c.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) c.signal = WTERMSIG(status), c.exit_code = 128 + c.signal;
    changed = true;
  }
  return changed;
}

bool Launcher::any_running() const {
  for (const auto& c : children_)
    if (c.running) return true;
  return false;
}

void Launcher::stop_all(double grace_s) {
  for (auto& c : children_) {
    if (!c.running) continue;
    if (c.session_fd >= 0) close(c.session_fd), c.session_fd = -1;  // the far side sends TERM
    else if (c.host.empty()) kill(c.pid, SIGTERM);
  }
  const double until = now_s() + grace_s;
  while (any_running() && now_s() < until) {
    poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (auto& c : children_)
    if (c.running) kill(c.pid, SIGKILL);
  while (any_running()) {
    poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace asperity::orchestrator

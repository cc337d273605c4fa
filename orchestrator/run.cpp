#include "orchestrator/run.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "base/run_context.hpp"
#include "config/case_checks.hpp"
#include "config/case_schema.hpp"
#include "config/run_dir.hpp"
#include "coupling_lib/binding/case_config.hpp"
#include "coupling_lib/core/curve_keys.hpp"
#include "orchestrator/coupled_report.hpp"
#include "orchestrator/hosts.hpp"
#include "orchestrator/launcher.hpp"
#include "orchestrator/plan.hpp"
#include "orchestrator/progress_view.hpp"
#include "orchestrator/remote.hpp"
#include "orchestrator/restart.hpp"

#ifndef ASPERITY_SOURCE_DIR
#define ASPERITY_SOURCE_DIR "."
#endif

namespace asperity::orchestrator {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::atomic<int> g_signal{0};
void on_signal(int s) { g_signal = s; }

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string random_id() {
  std::random_device rd;
  char buf[32];
  std::snprintf(buf, sizeof buf, "run-%08x%04x", rd(), rd() & 0xffff);
  return buf;
}

std::string default_out_base(const cfg::CaseFile& c) {
  std::string name = c.root()["name"] ? c.root()["name"].as<std::string>() : fs::path(c.path()).stem().string();
  return "runs/" + name;
}

std::vector<std::string> last_lines(const std::string& path, size_t n) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (lines.size() > n) lines.erase(lines.begin(), lines.end() - long(n));
  return lines;
}

cfg::CaseFile load_checked(const std::string& path, const std::vector<std::string>& overrides,
                           const std::string& hosts_file = "", Placement* placement = nullptr) {
  cfg::CaseFile c = cfg::CaseFile::load(path, overrides, cfg::case_schema());
  cfg::check_scene(c, overrides);
  if (c.root()["coupling"]) coupling::coupling_config_from_case(c);
  const Plan plan = make_plan(c);
  const Placement where = place(c, plan, hosts_file);
  if (where.distributed && !plan.coupled)
    throw UserError(path + ": a single-field run has one participant; it runs where the orchestrator does "
                           "(leave out the hosts, or run the orchestrator on that host)");
  if (placement) *placement = where;
  // Every program the run would start exists (run checks it too; validate must not pass less).
  for (const auto& p : plan.participants) {
    try {
      Launcher::find_executable(p.executable);
    } catch (const UserError& e) {
      const YAML::Node given = c.root()["participants"] && c.root()["participants"][p.name]
                                   ? c.root()["participants"][p.name]["executable"]
                                   : YAML::Node();
      if (given) c.fail(given, "participant '" + p.name + "': " + e.what());
      throw;
    }
  }
  return c;
}

// "0.25 s", "12.3 s", "4 min 05 s", "2 h 03 min".
std::string duration_text(double s) {
  char buf[32];
  if (s < 10) std::snprintf(buf, sizeof buf, "%.2g s", s);
  else if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}

void print_summary(const json& s, const std::string& dir, const cfg::CaseFile& c) {
  std::cout << "\n"
            << (s.value("status", "") == "ok" ? "done" : s.value("status", "") == "interrupted" ? "INTERRUPTED" : "FAILED")
            << ": " << s.value("case", "") << "  (" << duration_text(s.value("wall_s", 0.0)) << ")\n";
  if (s.contains("reason")) std::cout << "  reason: " << s["reason"].get<std::string>() << "\n";
  if (s.contains("last_log_lines")) {
    std::cout << "  last lines of logs/" << s.value("failed_participant", "") << ".log:\n";
    for (const auto& l : s["last_log_lines"]) std::cout << "    " << l.get<std::string>() << "\n";
  }
  if (s.contains("coupling") && s["coupling"].value("scheme", "none") != "none")
    std::cout << "  coupling: " << s["coupling"].value("scheme", "") << ", "
              << s["coupling"].value("converged_windows", 0) << " windows, iterations mean "
              << std::round(10 * s["coupling"].value("iterations_mean", 0.0)) / 10 << " max "
              << s["coupling"].value("iterations_max", 0) << "\n";
  if (s.contains("coupling") && s["coupling"].contains("solve_s") && s["coupling"].value("wall_s", 0.0) > 0) {
    // Shares of the solvers' summed time (they add up to 100 %; parallel participants overlap in
    // the wall time), and the coupling's overhead as a share of the wall time.
    double solving = 0;
    for (auto it = s["coupling"]["solve_s"].begin(); it != s["coupling"]["solve_s"].end(); ++it)
      solving += it.value().get<double>();
    char buf[96];
    std::cout << "  solver time " << duration_text(solving) << ":";
    for (auto it = s["coupling"]["solve_s"].begin(); it != s["coupling"]["solve_s"].end(); ++it) {
      std::snprintf(buf, sizeof buf, " %s %.0f %%%s", it.key().c_str(),
                    solving > 0 ? 100 * it.value().get<double>() / solving : 0.0,
                    std::next(it) == s["coupling"]["solve_s"].end() ? "" : ",");
      std::cout << buf;
    }
    std::snprintf(buf, sizeof buf, "; coupling overhead %.0f %% of the wall time (coupling_windows.csv)\n",
                  100 * s["coupling"].value("overhead_share", 0.0));
    std::cout << buf;
  }
  if (s.contains("metrics")) {
    // The main run's metrics first: not those of study variants or refinement levels.
    std::vector<std::string> prefixes;
    for (const YAML::Node& v : c.root()["study"]["variants"]) prefixes.push_back(v["name"].as<std::string>() + "_");
    auto headline = [&](const std::string& k) {
      for (const auto& p : prefixes)
        if (k.rfind(p, 0) == 0) return false;
      auto u = k.find_last_of('_');
      return u == std::string::npos || k.find_first_not_of("0123456789", u + 1) != std::string::npos;
    };
    // The case's own metrics and monitors first, then the solvers' numbers.
    std::vector<std::string> order;
    for (const char* sec : {"metrics", "monitors"})
      for (const YAML::Node& d : c.root()[sec])
        if (s["metrics"].contains(d["name"].as<std::string>())) order.push_back(d["name"].as<std::string>());
    for (auto it = s["metrics"].begin(); it != s["metrics"].end(); ++it)
      if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());
    int shown = 0;
    for (const std::string& k : order) {
      const json& v = s["metrics"][k];
      if (shown < 16 && v.is_number() && headline(k)) {
        std::cout << "  " << k << " = " << v.get<double>() << "\n";
        ++shown;
      }
    }
    if (int(s["metrics"].size()) > shown) std::cout << "  (" << s["metrics"].size() << " metrics in summary.json)\n";
  }
  // Only what is there: a failed run may have no results.xdmf or plots.
  std::string what = "summary.json";
  if (fs::exists(dir + "/results.xdmf")) what += ", results.xdmf for ParaView";
  if (fs::is_directory(dir + "/plots") && !fs::is_empty(dir + "/plots")) what += ", plots/";
  what += ", logs/";
  std::cout << "  results: " << dir << "/  (" << what << ")\n";
}

}  // namespace

bool validate_case(const std::string& path, const std::vector<std::string>& overrides,
                   const std::string& hosts_file) {
  try {
    Placement where;
    load_checked(path, overrides, hosts_file, &where);
    check_hosts_reachable(where);
    return true;
  } catch (const UserError& e) {
    std::cerr << e.what() << "\n";
  } catch (const YAML::Exception& e) {
    std::cerr << path << ": error: " << e.what() << "\n";
  }
  return false;
}

int post_process(const std::string& run_dir) {
  fs::create_directories(run_dir + "/logs");
  std::string cmd = "/usr/bin/python3 '" ASPERITY_SOURCE_DIR "/tools/run_post.py' '" + run_dir + "' > '" + run_dir +
                    "/logs/post.log' 2>&1";
  return std::system(cmd.c_str()) == 0 ? 0 : 1;
}

int plot_run(const std::string& given) {
  std::string run_dir = fs::path(given).lexically_normal().string();
  while (run_dir.size() > 1 && run_dir.back() == '/') run_dir.pop_back();
  if (!fs::is_directory(run_dir))
    throw UserError("plot: '" + run_dir + "' is not a directory; give the folder a run wrote (runs/NAME-...)");
  if (fs::exists(run_dir + "/sweep.json"))
    throw UserError("plot: '" + run_dir +
                    "' is a sweep: its plots (sweep_*.png) are drawn by the sweep; give one of its runs "
                    "to plot that run");
  if (!fs::exists(run_dir + "/summary.json") && !fs::exists(run_dir + "/case.yaml"))
    throw UserError("plot: '" + run_dir +
                    "' is not a run directory (it has no summary.json or case.yaml); give the folder "
                    "`orchestrator run` wrote, e.g. the one its last line names");
  if (post_process(run_dir) != 0) {
    std::cerr << "orchestrator: plotting " << run_dir << " failed; its log:\n";
    std::ifstream log(run_dir + "/logs/post.log");
    std::cerr << log.rdbuf();
    return 1;
  }
  std::vector<std::string> files;
  std::ifstream log(run_dir + "/logs/post.log");
  for (std::string l; std::getline(log, l);)
    if (l.rfind(run_dir, 0) == 0) files.push_back(l);
  std::cout << "plot: wrote " << files.size() << " file" << (files.size() == 1 ? "" : "s") << " in " << run_dir
            << (files.empty() ? " (nothing to plot: no time series, study or field output)" : ":") << "\n";
  for (const std::string& f : files) std::cout << "  " << f.substr(run_dir.size() + 1) << "\n";
  return 0;
}

namespace {

// What one run carries from step to step.
struct Run {
  const RunOptions& o;
  std::vector<std::string> overrides;
  cfg::CaseFile c;
  Plan plan;
  Placement where;
  RestartPoint restart;
  std::string dir, progress;
  std::map<std::string, std::string> env;
  std::string failed, reason;  // who stopped the run, and why
  std::string failed_host;     // its host (distributed runs)
  json summary;
};

// The case validated, the plan made and a restart point found; an exit code if any fails.
std::optional<int> load_scene(Run& r) {
  try {
    r.c = load_checked(r.o.case_path, r.overrides, r.o.hosts_file, &r.where);
    r.plan = make_plan(r.c);
    check_hosts_reachable(r.where);
    if (!r.o.restart_from.empty()) {
      if (!r.plan.coupled) throw UserError("--restart-from: only coupled runs restart so far");
      std::vector<std::string> names;
      for (const auto& q : r.plan.participants) names.push_back(q.name);
      r.restart = find_restart(r.o.restart_from, names);
      check_restart_scene(r.o.restart_from, r.c);
      char buf[64];
      std::snprintf(buf, sizeof buf, "coupling.start=%.17g", r.restart.t);
      r.overrides.push_back(buf);
      r.c = load_checked(r.o.case_path, r.overrides, r.o.hosts_file, &r.where);
    }
  } catch (const UserError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const YAML::Exception& e) {
    std::cerr << r.o.case_path << ": error: " << e.what() << "\n";
    return 2;
  }
  if (r.plan.coupled && !r.c.root()["coupling"]) {
    std::string names;
    for (const auto& p : r.plan.participants) names += (names.empty() ? "" : ", ") + p.name + " (" + p.executable + ")";
    std::cerr << r.o.case_path << ": error: this scene couples " << names
              << "; it needs a 'coupling:' section to run\n  hint: the contact broker (issue 8) will "
                 "derive it from the interfaces; until then write it by hand (docs/coupling.md)\n";
    return 2;
  }
  return std::nullopt;
}

// The run directory, the case as run, and what every participant finds in its environment.
std::optional<int> prepare_run_directory(Run& r, RunOutcome& out) {
  r.dir = r.o.out.empty() ? "" : fs::absolute(r.o.out).lexically_normal().string();
  std::string env_restart;
  if (!r.o.restart_from.empty()) {
    if (!r.dir.empty() && fs::path(r.restart.checkpoint_dir).parent_path() == fs::path(r.dir)) {
      std::cerr << "orchestrator: --restart-from " << r.o.restart_from
                << " and --out are the same directory; the "
                   "restarted run writes a new one (give --out another directory)\n";
      return 2;
    }
    env_restart = r.restart.checkpoint_dir;
    std::cout << "asperity: restarting at t = " << r.restart.t << " from " << r.restart.checkpoint_dir << "\n";
  }
  try {
    r.dir = fs::absolute(claim_run_directory(r.dir, default_out_base(r.c), r.o.force)).lexically_normal().string();
  } catch (const UserError& e) {
    std::cerr << "orchestrator: " << e.what() << "\n";
    return 2;
  }
  RunDirectory run(r.dir);
  if (r.plan.coupled) {  // what the restart states of this run belong to
    fs::create_directories(r.dir + "/checkpoint");
    std::ofstream(r.dir + "/checkpoint/scene.json") << scene_fingerprint(r.c).dump(2) << "\n";
  }
  // What the run directory says if the orchestrator dies without a word (killed): replaced by
  // the real summary at the end.
  run.write_summary({{"status", "interrupted"},
                     {"case", r.o.case_path},
                     {"reason", "the orchestrator ended before the run did (killed?); its participants got SIGTERM"}});
  fs::create_directories(r.dir + "/reports");
  run.write_text("case.yaml", r.c.resolved_yaml());
  if (!env_restart.empty())  // the post-processing joins this run's results to those it continues
    run.write_text("restart.json", json{{"from", fs::path(r.restart.checkpoint_dir).parent_path().string()},
                                        {"t", r.restart.t}}
                                           .dump(2) +
                                       "\n");
  r.progress = r.dir + "/progress.jsonl";
  std::ofstream(r.progress, std::ios::trunc).close();
  out.run_dir = r.dir;
  r.env = {{env::run_id, random_id()},
           {env::run_dir, r.dir},
           {env::progress_file, r.progress},
           {env::orchestrated, "1"},
           {"OMPI_MCA_btl", "self"},
           {"OMPI_MCA_btl_tcp_if_include", "lo"},
           {"OMPI_MCA_oob_tcp_if_include", "lo"}};
  if (!env_restart.empty()) r.env[env::restart_dir] = env_restart;
  if (!std::getenv("CYCLONEDDS_URI")) r.env["CYCLONEDDS_URI"] = "file://" ASPERITY_SOURCE_DIR "/config/cyclonedds.xml";
  return std::nullopt;
}

constexpr const char* kMpirun = "mpirun";  // the launcher child of an mpirun launch

// The process playing a participant: its own, or the mpirun that launched it.
const ChildProcess& child_of(const Launcher& launcher, const std::string& name) {
  const ChildProcess* mpirun = nullptr;
  for (const auto& ch : launcher.children()) {
    if (ch.name == name) return ch;
    if (ch.name == kMpirun) mpirun = &ch;
  }
  if (!mpirun) throw std::logic_error("no process for participant " + name);
  return *mpirun;
}

// A participant's exit code from an mpirun launch (-1 if it wrote none).
int mpi_exit_code(const Run& r, const std::string& name) {
  std::ifstream in(r.dir + "/logs/" + name + ".exit");
  int code = -1;
  return in >> code ? code : -1;
}

// Where a participant on `h` writes: the run directory itself, or its copy under the host's
// workdir (gathered at the end).
std::string dir_on_host(const Run& r, const Host& h) {
  return h.shared_fs ? r.dir : h.workdir + "/" + fs::path(r.dir).filename().string();
}

// Each participant its own key pair, the public keys of all others and where they run.
std::map<std::string, coupling::RunKeys> make_run_keys(const Plan& plan, const Placement& where) {
  std::map<std::string, coupling::RunKeys> keys;
  for (const auto& p : plan.participants) keys[p.name].self = p.name, keys[p.name].own = coupling::make_curve_key_pair();
  for (auto& [name, k] : keys)
    for (const auto& [other, o] : keys)
      if (other != name) {
        k.peers[other] = o.own.public_key;
        k.placement[other] = {where.host(other).name, where.host(other).address};
      }
  return keys;
}

// The participant's keys where it runs, readable only by the user; returns the path.
std::string hand_over_keys(const Run& r, const std::string& name, const coupling::RunKeys& k) {
  const Host& h = r.where.host(name);
  const std::string dir = dir_on_host(r, h), path = dir + "/.keys/" + name;
  if (r.where.is_local(name) || h.shared_fs) {  // written here, read there (one ssh login less)
    fs::create_directories(dir + "/.keys");
    fs::permissions(dir + "/.keys", fs::perms::owner_all, fs::perm_options::replace);
    const mode_t old = umask(077);
    std::ofstream(path, std::ios::trunc) << k.text();
    umask(old);
  } else {
    run_on(h, "umask 077 && mkdir -p " + shell_quote(dir + "/.keys") + " " + shell_quote(dir + "/reports") + " " +
                  shell_quote(dir + "/logs") + " && cat > " + shell_quote(path),
           k.text());
  }
  return path;
}

// The variables that choose numerical kernels and threads: a participant on another host gets
// the orchestrator's, so that it computes what it would compute here (OPENBLAS_CORETYPE picks
// the BLAS kernels: without it the Turek-Hron forces differed in the 14th digit). So do the
// debugging switches and the test facilities (ASPERITY_TEST_*).
std::map<std::string, std::string> forwarded_environment() {
  std::map<std::string, std::string> out;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    const std::string k = kv.substr(0, eq);
    for (const char* prefix : {"OPENBLAS_", "OMP_", "MKL_", "GOTO_", "PETSC_", "MUMPS_", "ASPERITY_TEST_",
                               env::debug, env::contact_trace})
      if (k.rfind(prefix, 0) == 0 && eq != std::string::npos) out[k] = kv.substr(eq + 1);
  }
  return out;
}

// Starts every planned participant; participants.json says what was launched.
void launch(Run& r, Launcher& launcher) {
  const std::string case_abs = fs::absolute(r.o.case_path).string();
  std::cout << "asperity: " << (r.plan.coupled ? "coupled run of " : "running ");
  for (size_t i = 0; i < r.plan.participants.size(); ++i)
    std::cout << (i ? ", " : "") << r.plan.participants[i].name << " (" << r.plan.participants[i].executable << ")";
  std::cout << "\n  run directory: " << r.dir << "\n";
  try {
    json started = json::array();
    std::vector<MpiApp> apps;
    const bool spread = r.where.distributed;
    std::map<std::string, coupling::RunKeys> keys;
    if (spread) keys = make_run_keys(r.plan, r.where);
    for (const auto& p : r.plan.participants) {
      const Host* h = spread ? &r.where.host(p.name) : nullptr;
      const std::string dir = h ? dir_on_host(r, *h) : r.dir;
      std::vector<std::string> args{case_abs};
      if (r.plan.coupled)
        args.insert(args.end(), {"--participant", p.name, "--report", dir + "/reports/" + p.name + ".json"});
      else args.insert(args.end(), {"--out", r.dir});
      args.insert(args.end(), p.args.begin(), p.args.end());
      for (const auto& s : r.overrides) args.insert(args.end(), {"--set", s});
      std::map<std::string, std::string> env = r.env;
      if (h) {  // its host's name, address, DDS on that address with every host a peer, its keys
        env.merge(forwarded_environment());
        env[env::host] = h->name;
        env[env::bind_address] = h->address;
        env["CYCLONEDDS_URI"] = dds_config(*h, r.where.hosts);
        env[env::run_dir] = dir;
        env[env::progress_file] = dir + "/progress.jsonl";
        env[env::curve_keys] = hand_over_keys(r, p.name, keys.at(p.name));
      }
      const std::string log = r.dir + "/logs/" + p.name + ".log";
      std::string exe = Launcher::find_executable(p.executable);
      if (h && !h->bin_dir.empty()) exe = h->bin_dir + "/" + fs::path(exe).filename().string();
      if (h && r.where.hosts.launcher == "mpirun") {  // all at once, below
        apps.push_back({h, p.name, dir, exe, dir + "/logs/" + p.name + ".log", dir + "/logs/" + p.name + ".exit", args, env});
        started.push_back({{"name", p.name}, {"executable", exe}, {"args", args}, {"host", h->name}});
        continue;
      }
      if (!h || r.where.is_local(p.name)) launcher.start(p.name, p.executable, args, env, log);
      else launcher.start_remote(p.name, h->name, ssh_argv(*h, participant_command(dir, env, exe, args, 3.0)), log);
      const auto& ch = launcher.children().back();
      started.push_back({{"name", p.name}, {"executable", ch.executable}, {"pid", ch.pid}, {"args", args}});
      if (h) started.back()["host"] = h->name;
    }
    if (!apps.empty()) {
      const std::vector<std::string> argv = mpirun_argv(r.where.hosts, apps, geteuid() == 0);
      launcher.start(kMpirun, argv[0], std::vector<std::string>(argv.begin() + 1, argv.end()), {},
                     r.dir + "/logs/mpirun.log");
      started.push_back({{"name", kMpirun}, {"pid", launcher.children().back().pid}, {"args", argv}});
    }
    RunDirectory(r.dir).write_text("participants.json", started.dump(2) + "\n");
  } catch (const UserError& e) {
    r.failed = "orchestrator";
    r.reason = e.what();
  }
}

// A participant that lost its peer may only report the loss of a host: if a session to another
// host breaks (ssh ends with 255, which it does within about 3 s of a cut link), the host is the
// cause. Waits that long for it.
void blame_lost_host(Run& r, Launcher& launcher) {
  const double until = now_s() + 4.0;
  for (;;) {
    launcher.poll();
    for (const auto& ch : launcher.children())
      if (!ch.host.empty() && !ch.running && ch.exit_code == 255) {
        const Host& h = *r.where.hosts.find(ch.host);
        r.failed = ch.name;
        r.failed_host = h.name;
        r.reason = "lost the connection to host '" + h.name + "' (" + h.address + "), where participant '" + ch.name +
                   "' ran: the host or its link went away";
        return;
      }
    bool sessions = false;
    for (const auto& ch : launcher.children()) sessions = sessions || (!ch.host.empty() && ch.running);
    if (!sessions || now_s() > until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (r.where.host_of.count(r.failed)) r.failed_host = r.where.host_of.at(r.failed);
}

// Who of an mpirun launch failed: a participant on a host that no longer answers, whoever noticed
// first; else the participant whose exit code (logs/NAME.exit) is not 0 and came first.
void blame_in_mpirun(Run& r) {
  std::set<std::string> probed;
  for (const auto& q : r.plan.participants) {
    const Host& h = r.where.host(q.name);
    if (h.name != r.where.local_host && probed.insert(h.name).second && !host_answers(h, 2.0)) {
      r.failed = q.name;
      r.failed_host = h.name;
      r.reason = "lost host '" + h.name + "' (" + h.address + "), where participant '" + q.name +
                 "' ran: it no longer answers";
      return;
    }
  }
  if (r.failed != kMpirun) {  // the participant is known (its exit code was seen)
    r.failed_host = r.where.host_of.at(r.failed);
    return;
  }
  fs::file_time_type first{};
  for (const auto& q : r.plan.participants) {
    const std::string path = r.dir + "/logs/" + q.name + ".exit";
    if (mpi_exit_code(r, q.name) > 0 && (r.failed == kMpirun || fs::last_write_time(path) < first)) {
      first = fs::last_write_time(path);
      r.failed = q.name;
      r.reason = "participant '" + q.name + "' exited with code " + std::to_string(mpi_exit_code(r, q.name));
    }
  }
  if (r.failed != kMpirun) r.failed_host = r.where.host_of.at(r.failed);
  else r.reason += " (logs/mpirun.log says more)";
}

// Shows progress until every participant ended, one failed, or a signal came; then stops the
// others within 5 s (TERM, then KILL after 3 s).
void follow(Run& r, Launcher& launcher, ProgressView& view) {
  const bool by_mpirun = !launcher.children().empty() && launcher.children().back().name == kMpirun;
  while (r.failed.empty() && launcher.any_running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    launcher.poll();
    view.update();
    if (g_signal) {
      r.failed = "orchestrator";
      r.reason = "interrupted (signal " + std::to_string(int(g_signal)) + "); all participants stopped";
      break;
    }
    if (by_mpirun)
      for (const auto& q : r.plan.participants)  // mpirun may wait on a vanished daemon: see for ourselves
        if (r.failed.empty() && mpi_exit_code(r, q.name) > 0) {
          r.failed = q.name;
          r.reason = "participant '" + q.name + "' exited with code " + std::to_string(mpi_exit_code(r, q.name));
          blame_in_mpirun(r);
        }
    if (!r.failed.empty()) break;
    for (const auto& ch : launcher.children())
      if (!ch.running && ch.exit_code != 0) {
        r.failed = ch.name;
        r.reason = "participant '" + ch.name + "' " +
                   (ch.signal ? "was killed by signal " + std::to_string(ch.signal)
                              : "exited with code " + std::to_string(ch.exit_code));
        break;
      }
  }
  if (r.failed == kMpirun) blame_in_mpirun(r);
  else if (!by_mpirun && r.where.distributed && r.failed != "orchestrator" && !r.failed.empty())
    blame_lost_host(r, launcher);
  launcher.stop_all(3.0);
  view.finish();
}

// After a distributed run: the keys removed everywhere, and the results of hosts that do not
// share the file system copied into the run directory (not from a host that was lost). True if
// anything was gathered.
bool collect_from_hosts(Run& r) {
  if (!r.where.distributed) return false;
  bool gathered = false;
  std::set<std::string> done;
  for (const auto& [q, name] : r.where.host_of) {
    if (name == r.where.local_host || !done.insert(name).second || name == r.failed_host) continue;
    const Host& h = *r.where.hosts.find(name);
    if (h.shared_fs) continue;  // its keys were in the run directory
    try {
      run_on(h, "rm -rf " + shell_quote(dir_on_host(r, h) + "/.keys"));
      const std::string error = gather_results(h, dir_on_host(r, h), r.dir);
      if (!error.empty()) throw UserError(error);
      gathered = true;
    } catch (const UserError& e) {
      std::cerr << "asperity: " << e.what() << "\n";
      r.summary["gather_errors"].push_back(e.what());
    }
  }
  fs::remove_all(r.dir + "/.keys");
  return gathered;
}

// The status of the run: ok, interrupted (a signal), or failed with who, why and the end of its log.
void summarize_status(Run& r, const Launcher& launcher) {
  if (!r.plan.coupled && fs::exists(r.dir + "/summary.json")) {
    std::ifstream(r.dir + "/summary.json") >> r.summary;  // the standalone solver wrote it
    r.summary["case"] = r.o.case_path;
    if (r.summary.contains("participants") && r.summary["participants"].is_object())
      for (auto it = r.summary["participants"].begin(); it != r.summary["participants"].end(); ++it)
        for (const auto& ch : launcher.children())
          if (!ch.running && fs::path(ch.executable).filename() == it.key())
            it.value()["peak_memory_mb"] = std::round(ch.peak_memory_mb * 10) / 10;
  }
  if (!r.failed.empty()) {
    r.summary["status"] = r.failed == "orchestrator" ? "interrupted" : "failed";  // a signal stopped it
    std::string why = r.reason;
    if (r.summary.contains("reason") && r.failed != "orchestrator")
      why += ": " + r.summary["reason"].get<std::string>();
    r.summary["reason"] = why;
    r.summary["failed_participant"] = r.failed;
    if (!r.failed_host.empty()) r.summary["failed_host"] = r.failed_host;
    const std::string log = r.dir + "/logs/" + r.failed + ".log";
    if (fs::exists(log)) r.summary["last_log_lines"] = last_lines(log, 12);
  } else if (r.plan.coupled) {
    r.summary["status"] = "ok";
  }
}

// A coupled run's summary: windows and iterations from the progress lines (failed runs have them
// too), per participant its report, the coupling tables, the metrics of the reports and monitors.
void summarize_coupled(Run& r, const Launcher& launcher, const ProgressView& view) {
  json participants = json::object(), metrics = json::object();
  int windows = 0, its_max = 0, its_total = 0;
  for (const auto& w : view.windows())
    if (w.value("kind", "") == "window") {
      ++windows;
      its_total += w.value("iteration", 0);
      its_max = std::max(its_max, w.value("iteration", 0));
    }
  const double its_mean = windows ? double(its_total) / windows : 0;
  const std::string scheme = r.c.root()["coupling"]["scheme"].as<std::string>();
  long dofs = 0;
  for (const auto& q : r.plan.participants) {
    const ChildProcess& ch = child_of(launcher, q.name);
    json p = {{"wall_s", ch.ended_at}, {"exit_code", ch.name == q.name ? ch.exit_code : mpi_exit_code(r, q.name)},
              {"peak_memory_mb", std::round(ch.peak_memory_mb * 10) / 10}};
    // A remote participant's memory is not the ssh client's or mpirun's.
    if (!ch.host.empty() || ch.name != q.name) p["peak_memory_mb"] = nullptr;
    if (r.where.distributed) p["host"] = r.where.host_of.at(q.name);
    std::ifstream rf(r.dir + "/reports/" + q.name + ".json");
    if (rf) {
      json rep;
      rf >> rep;
      p["coupling_s"] = rep.value("coupling_s", 0.0);
      p["solver_s"] = rep.value("solver_s", 0.0);
      p["dofs"] = rep.contains("extra") && rep["extra"].contains("dofs") ? rep["extra"]["dofs"] : json(nullptr);
      if (p["dofs"].is_number()) dofs += p["dofs"].get<long>();
      // The report's numbers become metrics, but for the unknowns: they are the participant's
      // `dofs` above, and one number is not reported under two names.
      if (rep.contains("extra"))
        for (auto it = rep["extra"].begin(); it != rep["extra"].end(); ++it)
          if (it.value().is_number() && it.key() != "dofs") metrics[q.name + "_" + it.key()] = it.value();
    }
    participants[q.name] = p;
  }
  r.summary["participants"] = participants;
  r.summary["dofs"] = dofs;  // of all participants
  r.summary["steps"] = windows;
  r.summary["coupling"] = {{"scheme", scheme},
                           {"iterations_mean", its_mean},
                           {"iterations_max", its_max},
                           {"iterations_total", its_total},
                           {"converged_windows", windows}};
  const bool serial = scheme.rfind("serial", 0) == 0;
  r.summary["coupling"].update(write_coupling_tables(r.dir, serial));
  std::vector<std::string> names;
  for (const auto& q : r.plan.participants) names.push_back(q.name);
  std::string metrics_error;
  if (r.failed.empty()) {
    metrics.update(monitor_metrics(r.c, r.dir, names, metrics_error));
  } else {  // what was computed before the run stopped; the rest listed as skipped
    std::vector<std::string> skipped;
    metrics.update(monitor_metrics(r.c, r.dir, names, metrics_error, &skipped));
    if (!skipped.empty()) r.summary["metrics_skipped"] = skipped;
  }
  if (!metrics_error.empty()) {
    r.summary["metrics_error"] = metrics_error;
    std::cerr << "asperity: case metrics: " << metrics_error << "\n";
  }
  r.summary["metrics"] = metrics;
}

}  // namespace

RunOutcome run_case(const RunOptions& o) {
  RunOutcome out;
  const double t0 = now_s();
  Run r{o, o.overrides};
  if (std::optional<int> code = load_scene(r)) return out.exit_code = *code, out;
  if (std::optional<int> code = prepare_run_directory(r, out)) return out.exit_code = *code, out;
  Launcher launcher;
  r.summary["case"] = o.case_path;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);  // a closed terminal stops the run like Ctrl-C
  launch(r, launcher);
  ProgressView view(r.progress, isatty(STDOUT_FILENO));
  follow(r, launcher, view);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  std::signal(SIGHUP, SIG_DFL);
  if (collect_from_hosts(r)) {  // their progress lines too
    ProgressView all(r.progress, false);
    all.update();
    summarize_status(r, launcher);
    if (r.plan.coupled) summarize_coupled(r, launcher, all);
  } else {
    summarize_status(r, launcher);
    if (r.plan.coupled) summarize_coupled(r, launcher, view);
  }
  r.summary["wall_s"] = now_s() - t0;
  r.summary["orchestrator"] = {{"participants_launched", [&] {
                                  json a = json::array();
                                  for (const auto& p : r.plan.participants) a.push_back(p.name);
                                  return a;
                                }()}};
  RunDirectory(r.dir).write_summary(r.summary);
  if (o.post_process && post_process(r.dir) != 0)
    std::cerr << "asperity: plotting failed (see " << r.dir << "/logs/post.log); the results are intact\n";
  print_summary(r.summary, r.dir, r.c);
  out.summary = r.summary;
  out.exit_code = r.failed.empty() ? 0 : (g_signal ? 130 : 1);
  return out;
}

}  // namespace asperity::orchestrator

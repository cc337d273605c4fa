// orchestrator: the user's entry point. validate / plan / run / plot / sweep a case.
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "base/version.hpp"
#include "config/case_schema.hpp"
#include "config/resources.hpp"
#include "orchestrator/hosts.hpp"
#include "orchestrator/plan.hpp"
#include "orchestrator/run.hpp"
#include "orchestrator/sweep.hpp"

using namespace asperity;
using namespace asperity::orchestrator;

namespace {
const char* kUsage =
    "usage: orchestrator COMMAND ...   (--help, --version)\n"
    "  validate CASE [--set key=value]... [--hosts FILE]\n"
    "                                         check a case (and reach its hosts); nothing is launched\n"
    "  plan CASE [--set key=value]... [--hosts FILE]\n"
    "                                         the participants the scene needs and their hosts (JSON)\n"
    "  run CASE [--out DIR [--force]] [--set key=value]... [--restart-from RUN_DIR] [--hosts FILE]\n"
    "                                         run it; results, logs, plots in DIR; a coupled run\n"
    "                                         continues from the last restart state of RUN_DIR\n"
    "                                         (the fluid's grid may differ: it is interpolated);\n"
    "                                         without --out a new runs/NAME-TIME; an existing run\n"
    "                                         directory as --out only with --force (replaced);\n"
    "                                         --hosts places participants on machines (docs/hosts.md)\n"
    "  plot DIR                               (re)draw the plots and results.xdmf of a run\n"
    "  sweep CASE --set key=v1,v2,... [--set key2=a,b] [--fix key=value]... [--metric NAME] [--out DIR [--force]]\n"
    "                                         run every combination, collect sweep.csv, plot\n";

struct Args {
  std::vector<std::string> positional, sets, fixed;
  std::string out, metric, restart_from, hosts;
  bool force = false;
};

Args parse(int argc, char** argv, int from) {
  Args a;
  for (int i = from; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UserError(s + " needs a value");
      return argv[++i];
    };
    if (s == "--set") a.sets.push_back(value());
    else if (s == "--fix") a.fixed.push_back(value());
    else if (s == "--out") a.out = value();
    else if (s == "--metric") a.metric = value();
    else if (s == "--restart-from") a.restart_from = value();
    else if (s == "--hosts") a.hosts = value();
    else if (s == "--force") a.force = true;
    else if (!s.empty() && s[0] == '-')
      throw UserError("unknown option '" + s + "'" +
                      did_you_mean(s, {"--set", "--out", "--fix", "--metric", "--restart-from", "--force", "--hosts"}));
    else a.positional.push_back(s);
  }
  return a;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "help") {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--version" || std::string(argv[1]) == "version") {
    std::cout << "orchestrator (" << version_string() << ")\n";
    return 0;
  }
  const std::string cmd = argv[1];
  for (int i = 2; i < argc; ++i)  // `orchestrator run --help`: the usage, whatever the command
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::cout << kUsage;
      return 0;
    }
  try {
    Args a = parse(argc, argv, 2);
    if (!a.hosts.empty() && cmd != "run" && cmd != "plan" && cmd != "validate")
      throw UserError("--hosts is for run, plan and validate; " + cmd +
                      (cmd == "sweep" ? " takes its hosts from the case's hosts: section" : " places nothing"));
    auto need_case = [&] {
      if (a.positional.size() != 1) throw UserError(cmd + " needs exactly one case file");
      return a.positional.front();
    };
    if (cmd == "validate") {
      std::string path = need_case();
      if (!validate_case(path, a.sets, a.hosts)) return 2;
      std::cout << path << ": ok\n";
      const cfg::CaseFile c = cfg::CaseFile::load(path, a.sets, cfg::case_schema());
      for (const cfg::ResourceEstimate& e : cfg::estimate_resources(c))
        std::cout << "  " << e.body << ": " << std::llround(e.cells) << " cells, " << std::llround(e.unknowns)
                  << " unknowns, ~" << cfg::human_bytes(e.bytes) << "\n";
      std::cout << "  (a run may use " << cfg::human_bytes(cfg::memory_limit_bytes()) << " here)\n";
      return 0;
    }
    if (cmd == "plan") {
      std::string path = need_case();
      if (!validate_case(path, a.sets, a.hosts)) return 2;
      const cfg::CaseFile c = cfg::CaseFile::load(path, a.sets, cfg::case_schema());
      Plan p = make_plan(c);
      const Placement where = place(c, p, a.hosts);
      nlohmann::json j = {{"coupled", p.coupled}, {"participants", nlohmann::json::array()}};
      for (const auto& q : p.participants) {
        j["participants"].push_back({{"name", q.name}, {"executable", q.executable}, {"role", q.role}});
        if (!where.hosts.hosts.empty()) j["participants"].back()["host"] = where.host_of.at(q.name);
      }
      if (!where.hosts.hosts.empty()) {
        j["launcher"] = where.hosts.launcher;
        j["orchestrator_host"] = where.local_host;
        for (const Host& h : where.hosts.hosts)
          j["hosts"][h.name] = {{"address", h.address}, {"shared_fs", h.shared_fs}};
      }
      for (const cfg::ResourceEstimate& e : cfg::estimate_resources(c))
        j["estimate"][e.body] = {{"cells", std::llround(e.cells)}, {"unknowns", std::llround(e.unknowns)},
                                 {"memory_bytes", e.bytes}};
      j["memory_limit_bytes"] = cfg::memory_limit_bytes();
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    if (cmd == "run") {
      RunOptions o;
      o.case_path = need_case();
      o.out = a.out;
      o.overrides = a.sets;
      o.restart_from = a.restart_from;
      o.force = a.force;
      o.hosts_file = a.hosts;
      return run_case(o).exit_code;
    }
    if (cmd == "plot") {
      if (a.positional.size() != 1) throw UserError("plot needs a run directory");
      return plot_run(a.positional.front());
    }
    if (cmd == "sweep") return sweep(need_case(), a.sets, a.fixed, a.metric, a.out, a.force);
    std::cerr << "orchestrator: unknown command '" << cmd << "'"
              << did_you_mean(cmd, {"validate", "plan", "run", "plot", "sweep"}) << "\n"
              << kUsage;
    return 2;
  } catch (const UserError& e) {
    std::cerr << "orchestrator: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "orchestrator: internal error: " << e.what() << "\n";
    return 3;
  }
}

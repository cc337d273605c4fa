#include "app/standalone_main.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>

#include "base/log.hpp"
#include "base/run_context.hpp"
#include "base/text.hpp"
#include "base/version.hpp"
#include "config/case_schema.hpp"
#include "config/metrics.hpp"

namespace asperity::app {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void usage(std::ostream& o, const SolverProgram& p) {
  if (p.simulate)
    o << "usage: " << p.name << " CASE.yaml --out DIR [--set key.path=value]... [--quiet]\n"
      << "  Runs " << p.what
      << " of CASE and writes the run directory DIR (summary.json, logs/,\n"
         "  results/*.h5 + *.xdmf, monitors.csv, case.yaml).\n";
  o << (p.simulate ? "       " : "usage: ") << p.name << " CASE.yaml --participant NAME [--report FILE] [--set ...]\n"
    << "  Plays the coupling participant NAME (started by the orchestrator).\n";
}

struct CommandLine {
  std::string case_path, out, participant, report;
  std::vector<std::string> overrides;
  bool quiet = false, help = false, version = false;
};

// The command line, or the exit code of a usage error (after the message).
std::optional<int> parse(int argc, char** argv, const SolverProgram& program, CommandLine& cl) {
  const std::string& me = program.name;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      cl.help = true;
      continue;
    }
    if (a == "--version") {
      cl.version = true;
      continue;
    }
    if ((a == "--out" || a == "--set" || a == "--participant" || a == "--report") && i + 1 >= argc) {
      std::cerr << me << ": " << a << " needs a value\n";
      return usage(std::cerr, program), 2;
    }
    if (a == "--out" && program.simulate) cl.out = argv[++i];
    else if (a == "--set") cl.overrides.push_back(argv[++i]);
    else if (a == "--quiet") cl.quiet = true;
    else if (a == "--participant") cl.participant = argv[++i];
    else if (a == "--report") cl.report = argv[++i];
    else if (!a.empty() && a[0] == '-') {
      std::vector<std::string> known = {"--set", "--quiet", "--help", "--version", "--participant", "--report"};
      if (program.simulate) known.push_back("--out");
      std::cerr << me << ": unknown option '" << a << "'" << did_you_mean(a, known) << "\n";
      return usage(std::cerr, program), 2;
    } else if (cl.case_path.empty()) cl.case_path = a;
    else {
      std::cerr << me << ": more than one case file given ('" << cl.case_path << "', '" << a << "')\n";
      return 2;
    }
  }
  return std::nullopt;
}

std::string yaml_inline(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// Metric names ending in "error" get a rate: "p_l2_error" -> "p_l2_rate".
std::string rate_name(const std::string& error_name) { return error_name.substr(0, error_name.size() - 5) + "rate"; }
bool is_error_metric(const std::string& k) { return k.size() > 5 && k.compare(k.size() - 5, 5, "error") == 0; }

// The case's refinement study: one run per level, metrics suffixed by the level's cell count,
// observed rates of every error metric; the finest level's metrics also unsuffixed.
RunResult run_refinement(const cfg::CaseFile& c, const CommandLine& cl, const SolverProgram& program,
                         const RunDirectory& dir, std::map<std::string, double>& metrics) {
  RunResult finest;
  std::map<std::string, std::pair<double, double>> previous;  // error metric -> (h, e)
  for (const YAML::Node& cells : c.root()["study"]["refinement"]["cells"]) {
    const int nx = cells[0].as<int>();
    std::vector<std::string> level = cl.overrides;
    for (const YAML::Node& b : c.root()["bodies"]) {
      const std::string key = "bodies." + b["name"].as<std::string>();
      if (b["type"].as<std::string>() == "fluid") level.push_back(key + ".grid.cells=" + yaml_inline(cells));
      else if (!b["mesh"]["file"]) level.push_back(key + ".mesh.cells=" + yaml_inline(cells));
    }
    const cfg::CaseFile lc = cfg::CaseFile::load(cl.case_path, level, cfg::case_schema());
    const std::string tag = std::to_string(nx);
    finest = program.simulate(lc, dir, "n" + tag + "_");
    for (const auto& [k, v] : finest.metrics) metrics[k + "_" + tag] = v;
    metrics["dofs_" + tag] = double(finest.dofs);
    metrics["wall_s_" + tag] = finest.wall_s;
    const double h = 1.0 / nx;
    for (const auto& [k, v] : finest.metrics) {
      if (!is_error_metric(k)) continue;
      if (auto it = previous.find(k); it != previous.end()) {
        const double r = observed_rate(it->second.first, it->second.second, h, v);
        metrics[rate_name(k) + "_" + tag] = r;
        metrics[rate_name(k)] = r;
      }
      previous[k] = {h, v};
    }
  }
  for (const auto& [k, v] : finest.metrics) metrics[k] = v;
  return finest;
}

// The case's variants: each one run with its overrides, metrics prefixed by its name.
void run_variants(const cfg::CaseFile& c, const CommandLine& cl, const SolverProgram& program, const RunDirectory& dir,
                  const Logger& log, std::map<std::string, double>& metrics) {
  for (const YAML::Node& variant : c.root()["study"]["variants"]) {
    std::vector<std::string> vo = cl.overrides;
    for (auto it : variant["set"]) vo.push_back(it.first.as<std::string>() + "=" + yaml_inline(it.second));
    const std::string name = variant["name"].as<std::string>();
    const cfg::CaseFile vc = cfg::CaseFile::load(cl.case_path, vo, cfg::case_schema());
    log.info("variant " + name);
    const RunResult r = program.simulate(vc, dir, name + "_");
    for (const auto& [k, v] : r.metrics) metrics[name + "_" + k] = v;
    metrics[name + "_dofs"] = double(r.dofs);
    metrics[name + "_wall_s"] = r.wall_s;
  }
}

nlohmann::json summary_of(const std::string& program, const RunResult& base,
                          const std::map<std::string, double>& metrics, double wall_s) {
  nlohmann::json s;
  s["status"] = "ok";
  s["wall_s"] = wall_s;
  s["steps"] = base.steps;
  s["dofs"] = base.dofs;
  s["participants"][program] = {{"dofs", base.dofs},
                                {"wall_s", wall_s},
                                {"assemble_s", base.assemble_s},
                                {"solve_s", base.solve_s},
                                {"newton_iterations", base.newton_iterations}};
  s["coupling"] = {
      {"scheme", "none"}, {"iterations_mean", 1}, {"iterations_max", 1}, {"converged_windows", base.steps}};
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : metrics) m[k] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  for (const auto& [k, v] : base.list_metrics) m[k] = v;
  s["metrics"] = m;
  return s;
}

// A short human summary: the metrics of the main run (variants and levels are in the file).
void log_metrics(const Logger& log, const RunResult& base) {
  std::string shown;
  for (const auto& [k, v] : base.metrics) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s = %.6g", shown.empty() ? "" : ", ", k.c_str(), v);
    shown += buf;
  }
  if (!shown.empty()) log.info("metrics: " + shown);
}

int run_standalone(const CommandLine& cl, const SolverProgram& program) {
  const std::string& me = program.name;
  const auto t0 = Clock::now();
  std::unique_ptr<RunDirectory> dir;
  nlohmann::json summary;
  summary["case"] = cl.case_path;
  summary["solver"] = me;
  try {
    dir = std::make_unique<RunDirectory>(cl.out);
  } catch (const UserError& e) {
    std::cerr << me << ": " << e.what() << "\n";
    return 2;
  }
  // Under the orchestrator stderr already goes to logs/<solver>.log.
  if (!RunContext::get().orchestrated) LogSinks::set_file(dir->path("logs/" + me + ".log"));
  Logger log(program.tag);
  auto fail = [&](const std::string& why, int code) {
    log.error(why);
    summary["status"] = "failed";
    summary["reason"] = why;
    summary["wall_s"] = since(t0);
    dir->write_summary(summary);
    return code;
  };
  cfg::CaseFile c;
  try {
    c = cfg::CaseFile::load(cl.case_path, cl.overrides, cfg::case_schema());
    dir->write_text("case.yaml", c.resolved_yaml());
  } catch (const UserError& e) {
    return fail(e.what(), 2);
  } catch (const YAML::Exception& e) {
    return fail(cl.case_path + ": " + e.what(), 2);
  }
  try {
    std::map<std::string, double> metrics;
    RunResult base;
    if (c.root()["study"]["refinement"]) {
      base = run_refinement(c, cl, program, *dir, metrics);
    } else {
      base = program.simulate(c, *dir, "");
      metrics = base.metrics;
    }
    run_variants(c, cl, program, *dir, log, metrics);
    derive_study_metrics(c, metrics);
    nlohmann::json s = summary_of(me, base, metrics, since(t0));
    s["case"] = cl.case_path;
    s["solver"] = me;
    dir->write_summary(s);
    log_metrics(log, base);
    log.info("results in " + cl.out + " (summary.json, results/*.xdmf)");
    return 0;
  } catch (const InputError& e) {
    return fail(e.what(), 2);
  } catch (const UserError& e) {
    return fail(e.what(), 1);
  } catch (const std::bad_alloc&) {
    return fail("out of memory (the machine, or a limit set on this process, has no more to give): use a coarser "
                "mesh or grid; `orchestrator validate CASE` shows what each body needs",
                4);
  }
}

}  // namespace

int program_main(int argc, char** argv, const SolverProgram& program) {
  try {
    CommandLine cl;
    if (std::optional<int> code = parse(argc, argv, program, cl)) return *code;
    if (cl.help) return usage(std::cout, program), 0;
    if (cl.version) return std::cout << program.name << " (" << version_string() << ")\n", 0;
    if (cl.quiet) LogSinks::set_stderr_level(LogLevel::warn);
    if (!cl.participant.empty() && !cl.case_path.empty())
      return program.participant({cl.case_path, cl.participant, cl.report, cl.overrides});
    if (!program.simulate && !cl.case_path.empty()) {
      std::cerr << program.name
                << ": runs only as a coupling participant (--participant NAME); the orchestrator "
                   "starts it: orchestrator run CASE\n";
      return 2;
    }
    if (cl.case_path.empty() || cl.out.empty()) return usage(std::cerr, program), 2;
    return run_standalone(cl, program);
  } catch (const std::bad_alloc&) {
    std::cerr << program.name
              << ": error: out of memory (the machine, or a limit set on this process, has no more to give): "
                 "use a coarser mesh or grid; `orchestrator validate CASE` shows what each body needs\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << program.name << ": internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace asperity::app

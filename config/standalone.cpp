#include "config/standalone.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "config/case_schema.hpp"
#include "config/metrics.hpp"
#include "base/log.hpp"
#include "base/text.hpp"
#include "base/run_context.hpp"

namespace asperity::cfg {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void usage(std::ostream& o, const SolverProgram& p) {
  o << "usage: " << p.name << " CASE.yaml --out DIR [--set key.path=value]... [--quiet]\n"
    << "  Runs " << p.what << " of CASE and writes the run directory DIR (summary.json, logs/,\n"
       "  results/*.h5 + *.xdmf, monitors.csv, case.yaml).\n";
  if (p.participant)
    o << "       " << p.name << " CASE.yaml --participant NAME [--report FILE] [--set ...]\n"
      << "  Plays the coupling participant NAME (started by the orchestrator).\n";
}

std::string yaml_inline(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// Metric names ending in "error" get a rate: "p_l2_error" -> "p_l2_rate".
std::string rate_name(const std::string& error_name) {
  return error_name.substr(0, error_name.size() - 5) + "rate";
}
bool is_error_metric(const std::string& k) {
  return k.size() > 5 && k.compare(k.size() - 5, 5, "error") == 0;
}

}  // namespace

int standalone_main(int argc, char** argv, const SolverProgram& program) {
  std::string case_path, out, participant, report;
  std::vector<std::string> overrides;
  bool quiet = false;
  const std::string& me = program.name;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(std::cout, program), 0;
    if ((a == "--out" || a == "--set" || a == "--participant" || a == "--report") && i + 1 >= argc) {
      std::cerr << me << ": " << a << " needs a value\n";
      return usage(std::cerr, program), 2;
    }
    if (a == "--out") out = argv[++i];
    else if (a == "--set") overrides.push_back(argv[++i]);
    else if (a == "--quiet") quiet = true;
    else if (a == "--participant" && program.participant) participant = argv[++i];
    else if (a == "--report" && program.participant) report = argv[++i];
    else if (!a.empty() && a[0] == '-') {
      std::vector<std::string> known = {"--out", "--set", "--quiet", "--help"};
      if (program.participant) known.insert(known.end(), {"--participant", "--report"});
      std::cerr << me << ": unknown option '" << a << "'" << did_you_mean(a, known) << "\n";
      return usage(std::cerr, program), 2;
    } else if (case_path.empty()) case_path = a;
    else {
      std::cerr << me << ": more than one case file given ('" << case_path << "', '" << a << "')\n";
      return 2;
    }
  }
  if (quiet) LogSinks::set_stderr_level(LogLevel::warn);
  if (!participant.empty() && !case_path.empty()) return program.participant(case_path, overrides, participant, report);
  if (case_path.empty() || out.empty()) return usage(std::cerr, program), 2;
  auto t0 = Clock::now();
  std::unique_ptr<RunDirectory> dir;
  nlohmann::json summary;
  summary["case"] = case_path;
  summary["solver"] = me;
  try {
    dir = std::make_unique<RunDirectory>(out);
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
  CaseFile c;
  try {
    c = CaseFile::load(case_path, overrides, case_schema());
    dir->write_text("case.yaml", c.resolved_yaml());
  } catch (const UserError& e) {
    return fail(e.what(), 2);
  } catch (const YAML::Exception& e) {
    return fail(case_path + ": " + e.what(), 2);
  }
  try {
    std::map<std::string, double> metrics;
    RunResult base;
    const YAML::Node study = c.root()["study"];
    if (const YAML::Node refinement = study["refinement"]) {
      std::map<std::string, std::pair<double, double>> previous;  // error metric -> (h, e)
      for (const YAML::Node& cells : refinement["cells"]) {
        int nx = cells[0].as<int>();
        std::vector<std::string> level = overrides;
        for (const YAML::Node& b : c.root()["bodies"]) {
          const std::string key = "bodies." + b["name"].as<std::string>();
          if (b["type"].as<std::string>() == "fluid") level.push_back(key + ".grid.cells=" + yaml_inline(cells));
          else if (!b["mesh"]["file"]) level.push_back(key + ".mesh.cells=" + yaml_inline(cells));
        }
        CaseFile lc = CaseFile::load(case_path, level, case_schema());
        std::string tag = std::to_string(nx);
        base = program.simulate(lc, *dir, "n" + tag + "_");
        for (const auto& [k, v] : base.metrics) metrics[k + "_" + tag] = v;
        metrics["dofs_" + tag] = double(base.dofs);
        metrics["wall_s_" + tag] = base.wall_s;
        const double h = 1.0 / nx;
        for (const auto& [k, v] : base.metrics) {
          if (!is_error_metric(k)) continue;
          if (auto it = previous.find(k); it != previous.end()) {
            double r = observed_rate(it->second.first, it->second.second, h, v);
            metrics[rate_name(k) + "_" + tag] = r;
            metrics[rate_name(k)] = r;
          }
          previous[k] = {h, v};
        }
      }
      for (const auto& [k, v] : base.metrics) metrics[k] = v;  // finest level unprefixed
    } else {
      base = program.simulate(c, *dir, "");
      metrics = base.metrics;
    }
    for (const YAML::Node& variant : study["variants"]) {
      std::vector<std::string> vo = overrides;
      for (auto it : variant["set"]) vo.push_back(it.first.as<std::string>() + "=" + yaml_inline(it.second));
      std::string name = variant["name"].as<std::string>();
      CaseFile vc = CaseFile::load(case_path, vo, case_schema());
      log.info("variant " + name);
      RunResult r = program.simulate(vc, *dir, name + "_");
      for (const auto& [k, v] : r.metrics) metrics[name + "_" + k] = v;
      metrics[name + "_dofs"] = double(r.dofs);
      metrics[name + "_wall_s"] = r.wall_s;
    }
    derive_study_metrics(c, metrics);
    summary["status"] = "ok";
    summary["wall_s"] = since(t0);
    summary["steps"] = base.steps;
    summary["dofs"] = base.dofs;
    summary["participants"][me] = {{"dofs", base.dofs},
                                   {"wall_s", since(t0)},
                                   {"assemble_s", base.assemble_s},
                                   {"solve_s", base.solve_s},
                                   {"newton_iterations", base.newton_iterations}};
    summary["coupling"] = {{"scheme", "none"}, {"iterations_mean", 1}, {"iterations_max", 1},
                           {"converged_windows", base.steps}};
    nlohmann::json m = nlohmann::json::object();
    for (const auto& [k, v] : metrics) m[k] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    summary["metrics"] = m;
    dir->write_summary(summary);
    // A short human summary: the metrics of the main run (variants and levels are in the file).
    std::string shown;
    for (const auto& [k, v] : base.metrics) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%s = %.6g", shown.empty() ? "" : ", ", k.c_str(), v);
      shown += buf;
    }
    if (!shown.empty()) log.info("metrics: " + shown);
    log.info("results in " + out + " (summary.json, results/*.xdmf)");
    return 0;
  } catch (const InputError& e) {
    return fail(e.what(), 2);
  } catch (const UserError& e) {
    return fail(e.what(), 1);
  }
}

}  // namespace asperity::cfg

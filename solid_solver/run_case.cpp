#include "solid_solver/run_case.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>

#include "config/case_schema.hpp"
#include "config/metrics.hpp"
#include "fem/log.hpp"
#include "fem/progress.hpp"
#include "fem/text.hpp"
#include "solid_solver/coupled_body.hpp"
#include "solid_solver/monitors.hpp"
#include "solid_solver/solid_case.hpp"

namespace asperity::solid {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string newton_failure(const SolidField& f, int step, double t, const NewtonReport& rep) {
  char head[256];
  std::snprintf(head, sizeof head, "body '%s': Newton did not converge in step %d (t = %.6g): ",
                f.setup().name.c_str(), step, t);
  bool inverted = rep.failure.find("inverted") != std::string::npos;
  return std::string(head) + rep.failure + "\n" + rep.history() + "  hint: " +
         (inverted ? "the load step deforms elements past inversion: reduce time.step (smaller "
                     "increments), refine the mesh, or check the loads and their units"
                   : "reduce time.step, raise time.newton.max_iterations, or check the loads");
}

}  // namespace

RunResult simulate_case(const cfg::CaseFile& c, const RunDirectory& dir, const std::string& prefix) {
  Logger log("solid");
  auto t_start = Clock::now();
  std::vector<std::unique_ptr<SolidField>> fields;
  if (c.root()["bodies"].size() == 0)
    c.fail(c.root(), "the case has no bodies for solid_solver", "add a body of type solid under 'bodies:'");
  for (const YAML::Node& body : c.root()["bodies"]) {
    if (body["type"].as<std::string>() != "solid") continue;  // other fields are not ours
    fields.push_back(std::make_unique<SolidField>(solid_setup_from_case(c, body)));
  }
  if (fields.empty()) c.fail(c.root()["bodies"], "the case has no solid body for solid_solver");
  std::vector<const SolidField*> views;
  for (const auto& f : fields) views.push_back(f.get());
  std::vector<Monitor> monitors = read_monitors(c, views);
  const YAML::Node time = c.root()["time"];
  const double t_end = time["end"].as<double>(), dt = time["step"].as<double>();
  const int n_steps = std::max(1, int(std::ceil(t_end / dt - 1e-9)));
  const int every = c.root()["output"]["every"].as<int>();

  RunResult res;
  std::vector<std::unique_ptr<XdmfWriter>> writers;
  for (const auto& f : fields) {
    const std::string base = dir.path("results/" + prefix + f->setup().name);
    writers.push_back(std::make_unique<XdmfWriter>(base + ".h5", base + ".xdmf", f->mesh(), f->setup().name));
    f->initialize(0.0);
    res.dofs += f->n_free_dofs();
    writers.back()->write_step(0.0, f->output_fields());
  }
  std::vector<std::string> columns{"t"};
  for (const Monitor& m : monitors) columns.push_back(m.name);
  TimeSeriesWriter csv(dir.path(prefix + "monitors.csv"), columns);
  auto record = [&](double t) {
    std::vector<double> row{t};
    for (Monitor& m : monitors) {
      double v = monitor_value(m, *fields[size_t(m.body)]);
      m.series.t.push_back(t);
      m.series.v.push_back(v);
      row.push_back(v);
    }
    csv.row(row);
  };
  record(0.0);
  log.info(prefix + "start: " + std::to_string(fields.size()) + " bod" + (fields.size() > 1 ? "ies" : "y") +
           ", " + std::to_string(res.dofs) + " unknowns, " + std::to_string(n_steps) + " step" +
           (n_steps > 1 ? "s" : ""));
  auto last_report = Clock::now();
  const int max_cutbacks = time["max_cutbacks"].as<int>();
  int cutbacks_total = 0;
  // Advances every body from the accepted time to t_target, halving the step on failure.
  std::function<int(double, double, int, int)> advance = [&](double t_from, double t_to, int step,
                                                             int depth) -> int {
    std::vector<SolidField::Checkpoint> saved;
    for (auto& f : fields) saved.push_back(f->checkpoint());
    int its = 0;
    for (size_t b = 0; b < fields.size(); ++b) {
      NewtonReport rep = fields[b]->solve_step(t_to);
      res.assemble_s += rep.assemble_s;
      res.solve_s += rep.solve_s;
      res.newton_iterations += rep.iterations;
      if (!rep.converged) {
        if (depth >= max_cutbacks) {
          std::string msg = newton_failure(*fields[b], step, t_to, rep);
          if (max_cutbacks > 0)
            msg += "\n  (after " + std::to_string(depth) + " step halvings; time.max_cutbacks = " +
                   std::to_string(max_cutbacks) + ")";
          throw SolverError(msg);
        }
        for (size_t k = 0; k < fields.size(); ++k) fields[k]->restore(saved[k]);
        ++cutbacks_total;
        char buf[160];
        std::snprintf(buf, sizeof buf, "step %d: Newton failed at t = %.6g (%s); halving the step",
                      step, t_to, rep.failure.substr(0, 60).c_str());
        log.warn(buf);
        double t_mid = 0.5 * (t_from + t_to);
        int first = advance(t_from, t_mid, step, depth + 1);  // sequenced: first half first
        int second = advance(t_mid, t_to, step, depth + 1);
        return std::max(first, second);
      }
      its = std::max(its, rep.iterations);
    }
    for (auto& f : fields) f->accept_step();
    return its;
  };
  double t_now = 0;
  for (int s = 1; s <= n_steps; ++s) {
    const double t_new = s == n_steps ? t_end : s * dt;
    int its = advance(t_now, t_new, s, 0);
    t_now = t_new;
    record(t_new);
    if (prefix.empty()) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "{\"kind\": \"step\", \"step\": %d, \"steps\": %d, \"t\": %.9g, \"end\": %.9g, "
                    "\"newton\": %d}", s, n_steps, t_new, t_end, its);
      Progress::write(line);
    }
    bool final_step = s == n_steps;
    if ((every > 0 && s % every == 0) || final_step)
      for (size_t b = 0; b < fields.size(); ++b) writers[b]->write_step(t_new, fields[b]->output_fields());
    if (final_step || since(last_report) > 2.0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%sstep %d/%d  t = %.4g  newton %d  (%.0f%%, %.1f s)", prefix.c_str(), s,
                    n_steps, t_new, its, 100.0 * s / n_steps, since(t_start));
      log.info(buf);
      last_report = Clock::now();
    }
  }
  res.metrics["step_cutbacks"] = cutbacks_total;
  res.steps = n_steps;
  derive_metrics(c, monitors, res.metrics);
  for (const auto& f : fields) {
    if (!f->setup().manufactured) continue;
    ErrorNorms e = f->manufactured_errors();
    std::string p = fields.size() > 1 ? f->setup().name + "_" : "";
    res.metrics[p + "l2_error"] = e.l2;
    res.metrics[p + "h1_error"] = e.h1;
  }
  res.wall_s = since(t_start);
  return res;
}

namespace {

void usage(std::ostream& o) {
  o << "usage: solid_solver CASE.yaml --out DIR [--set key.path=value]... [--quiet]\n"
       "  Runs the solid bodies of CASE and writes the run directory DIR (summary.json, logs/,\n"
       "  results/*.h5 + *.xdmf, monitors.csv, case.yaml).\n"
       "       solid_solver CASE.yaml --participant BODY [--report FILE] [--set ...]\n"
       "  Plays the coupling participant BODY (started by the orchestrator).\n";
}

std::string yaml_inline(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

int solid_main(int argc, char** argv) {
  std::string case_path, out, participant, report;
  std::vector<std::string> overrides;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(std::cout), 0;
    if ((a == "--out" || a == "--set" || a == "--participant" || a == "--report") && i + 1 >= argc) {
      std::cerr << "solid_solver: " << a << " needs a value\n";
      return usage(std::cerr), 2;
    }
    if (a == "--out") out = argv[++i];
    else if (a == "--set") overrides.push_back(argv[++i]);
    else if (a == "--quiet") quiet = true;
    else if (a == "--participant") participant = argv[++i];
    else if (a == "--report") report = argv[++i];
    else if (!a.empty() && a[0] == '-') {
      std::cerr << "solid_solver: unknown option '" << a << "'"
              << did_you_mean(a, {"--out", "--set", "--quiet", "--help", "--participant", "--report"}) << "\n";
      return usage(std::cerr), 2;
    } else if (case_path.empty()) case_path = a;
    else {
      std::cerr << "solid_solver: more than one case file given ('" << case_path << "', '" << a << "')\n";
      return 2;
    }
  }
  if (!participant.empty() && !case_path.empty()) {
    if (quiet) LogSinks::set_stderr_level(LogLevel::warn);
    return run_coupled_body(case_path, overrides, participant, report);
  }
  if (case_path.empty() || out.empty()) return usage(std::cerr), 2;
  if (quiet) LogSinks::set_stderr_level(LogLevel::warn);
  auto t0 = Clock::now();
  std::unique_ptr<RunDirectory> dir;
  nlohmann::json summary;
  summary["case"] = case_path;
  summary["solver"] = "solid_solver";
  try {
    dir = std::make_unique<RunDirectory>(out);
  } catch (const UserError& e) {
    std::cerr << "solid_solver: " << e.what() << "\n";
    return 2;
  }
  // Under the orchestrator stderr already goes to logs/solid_solver.log.
  if (!std::getenv("ASPERITY_ORCHESTRATED")) LogSinks::set_file(dir->path("logs/solid_solver.log"));
  Logger log("solid");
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
    c = cfg::CaseFile::load(case_path, overrides, cfg::case_schema());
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
      std::vector<double> h, l2, h1;
      for (const YAML::Node& cells : refinement["cells"]) {
        int nx = cells[0].as<int>();
        std::vector<std::string> level = overrides;
        for (const YAML::Node& b : c.root()["bodies"])
          if (!b["mesh"]["file"])
            level.push_back("bodies." + b["name"].as<std::string>() + ".mesh.cells=" + yaml_inline(cells));
        cfg::CaseFile lc = cfg::CaseFile::load(case_path, level, cfg::case_schema());
        std::string tag = std::to_string(nx);
        base = simulate_case(lc, *dir, "n" + tag + "_");
        for (const auto& [k, v] : base.metrics) metrics[k + "_" + tag] = v;
        metrics["dofs_" + tag] = double(base.dofs);
        metrics["wall_s_" + tag] = base.wall_s;
        if (base.metrics.count("l2_error")) {
          h.push_back(1.0 / nx);
          l2.push_back(base.metrics["l2_error"]);
          h1.push_back(base.metrics["h1_error"]);
          if (h.size() > 1) {
            size_t k = h.size() - 1;
            metrics["l2_rate_" + tag] = observed_rate(h[k - 1], l2[k - 1], h[k], l2[k]);
            metrics["h1_rate_" + tag] = observed_rate(h[k - 1], h1[k - 1], h[k], h1[k]);
            metrics["l2_rate"] = metrics["l2_rate_" + tag];
            metrics["h1_rate"] = metrics["h1_rate_" + tag];
          }
        }
      }
      for (const auto& [k, v] : base.metrics) metrics[k] = v;  // finest level unprefixed
    } else {
      base = simulate_case(c, *dir, "");
      metrics = base.metrics;
    }
    for (const YAML::Node& variant : study["variants"]) {
      std::vector<std::string> vo = overrides;
      for (auto it : variant["set"]) vo.push_back(it.first.as<std::string>() + "=" + yaml_inline(it.second));
      std::string name = variant["name"].as<std::string>();
      cfg::CaseFile vc = cfg::CaseFile::load(case_path, vo, cfg::case_schema());
      log.info("variant " + name);
      RunResult r = simulate_case(vc, *dir, name + "_");
      for (const auto& [k, v] : r.metrics) metrics[name + "_" + k] = v;
      metrics[name + "_dofs"] = double(r.dofs);
      metrics[name + "_wall_s"] = r.wall_s;
    }
    summary["status"] = "ok";
    summary["wall_s"] = since(t0);
    summary["steps"] = base.steps;
    summary["dofs"] = base.dofs;
    summary["participants"]["solid_solver"] = {{"dofs", base.dofs},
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

}  // namespace asperity::solid

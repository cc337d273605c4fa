#include "orchestrator/sweep.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "config/run_dir.hpp"
#include "orchestrator/run.hpp"

#ifndef ASPERITY_SOURCE_DIR
#define ASPERITY_SOURCE_DIR "."
#endif

namespace asperity::orchestrator {
namespace fs = std::filesystem;

namespace {
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

std::vector<std::string> split_values(const std::string& s) {
  // Commas separate values except inside brackets: cells=[8,8],[16,16]
  std::vector<std::string> out;
  int depth = 0;
  std::string cur;
  for (char ch : s) {
    if (ch == '[' || ch == '{') ++depth;
    if (ch == ']' || ch == '}') --depth;
    if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string e = "\"";
  for (char ch : s) e += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return e + "\"";
}

std::string safe(const std::string& s) {
  std::string r;
  for (char ch : s) r += std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' ? ch : '_';
  return r;
}
}  // namespace

int sweep(const std::string& case_path, const std::vector<std::string>& sets, const std::vector<std::string>& fixed,
          const std::string& metric, const std::string& out_dir, bool force) {
  std::vector<Axis> axes;
  for (const auto& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos) throw UserError("--set '" + s + "': expected key=v1,v2,...");
    axes.push_back({s.substr(0, eq), split_values(s.substr(eq + 1))});
  }
  if (axes.empty()) throw UserError("sweep needs at least one --set key=v1,v2,...");
  // Validate every combination before running any.
  std::vector<std::vector<std::string>> combos{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& c : combos)
      for (const auto& v : a.values) {
        auto n = c;
        n.push_back(a.key + "=" + v);
        next.push_back(n);
      }
    combos = next;
  }
  for (const auto& c : combos) {
    std::vector<std::string> o = fixed;
    o.insert(o.end(), c.begin(), c.end());
    if (!validate_case(case_path, o)) return 2;
  }
  const std::string dir = claim_run_directory(out_dir, "runs/sweep-" + fs::path(case_path).stem().string(), force);
  {  // what the sweep is, from its start (it also marks the directory as a sweep's)
    nlohmann::json what = {{"case", case_path}, {"fixed", fixed}, {"metric", metric}};
    for (const auto& a : axes) what["axes"][a.key] = a.values;
    std::ofstream(dir + "/sweep.json") << what.dump(2) << "\n";
  }
  std::vector<nlohmann::json> summaries;
  std::set<std::string> metric_names;
  for (size_t k = 0; k < combos.size(); ++k) {
    std::string name;
    for (const auto& s : combos[k]) name += (name.empty() ? "" : "__") + safe(s);
    std::cout << "\n=== variant " << k + 1 << "/" << combos.size() << ": ";
    for (const auto& s : combos[k]) std::cout << s << " ";
    std::cout << "\n";
    RunOptions ro;
    ro.case_path = case_path;
    ro.out = dir + "/" + name;
    ro.overrides = fixed;
    ro.overrides.insert(ro.overrides.end(), combos[k].begin(), combos[k].end());
    RunOutcome r = run_case(ro);
    summaries.push_back(r.summary);
    if (r.summary.contains("metrics"))
      for (auto it = r.summary["metrics"].begin(); it != r.summary["metrics"].end(); ++it)
        metric_names.insert(it.key());
    // --metric must name one of the run's metrics: said after the first variant that has any,
    // before the others run.
    if (!metric.empty() && !metric_names.empty() && !metric_names.count(metric)) {
      std::vector<std::string> names(metric_names.begin(), metric_names.end());
      throw UserError("sweep --metric '" + metric + "': the runs have no such metric" + did_you_mean(metric, names) +
                      " (metrics: " + join(names) + ")");
    }
  }
  std::ofstream csv(dir + "/sweep.csv");
  for (const auto& a : axes) csv << csv_escape(a.key) << ",";
  csv << "status,wall_s,coupling_iterations_mean";
  for (const auto& m : metric_names) csv << "," << csv_escape(m);
  csv << "\n";
  for (size_t k = 0; k < combos.size(); ++k) {
    for (const auto& s : combos[k]) csv << csv_escape(s.substr(s.find('=') + 1)) << ",";
    const auto& su = summaries[k];
    csv << su.value("status", "failed") << "," << su.value("wall_s", 0.0) << ",";
    if (su.contains("coupling")) csv << su["coupling"].value("iterations_mean", 0.0);
    for (const auto& m : metric_names) {
      csv << ",";
      if (su.contains("metrics") && su["metrics"].contains(m) && su["metrics"][m].is_number())
        csv << su["metrics"][m].get<double>();
    }
    csv << "\n";
  }
  csv.close();
  std::string cmd = "/usr/bin/python3 '" ASPERITY_SOURCE_DIR "/tools/plot_sweep.py' '" + dir + "/sweep.csv' '" +
                    metric + "' '" + axes.front().key + "'";
  int rc = std::system(cmd.c_str());
  std::cout << "\nsweep: " << combos.size() << " runs; table " << dir << "/sweep.csv"
            << (rc == 0 ? ", plots in " + dir + "/" : "") << "\n";
  int failed = 0;
  for (const auto& s : summaries) failed += s.value("status", "") != "ok";
  return failed ? 1 : 0;
}

}  // namespace asperity::orchestrator

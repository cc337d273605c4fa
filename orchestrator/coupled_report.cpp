#include "orchestrator/coupled_report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "config/metrics.hpp"

namespace asperity::orchestrator {
using nlohmann::json;

namespace {

std::vector<json> progress_lines(const std::string& dir) {
  std::vector<json> out;
  std::ifstream in(dir + "/progress.jsonl");
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) continue;
    json j = json::parse(l, nullptr, false);
    if (!j.is_discarded() && j.contains("residuals")) out.push_back(j);
  }
  return out;
}

std::vector<std::string> keys(const std::vector<json>& lines, const char* field) {
  std::vector<std::string> k;
  for (const json& j : lines)
    if (j.contains(field))
      for (auto it = j[field].begin(); it != j[field].end(); ++it)
        if (std::find(k.begin(), k.end(), it.key()) == k.end()) k.push_back(it.key());
  return k;
}

double overhead(const json& j, bool serial) {
  double solves = 0;
  if (j.contains("solve_s"))
    for (auto it = j["solve_s"].begin(); it != j["solve_s"].end(); ++it)
      solves = serial ? solves + it.value().get<double>() : std::max(solves, it.value().get<double>());
  return std::max(0.0, j.value("wall_s", 0.0) - solves);
}

}  // namespace

json write_coupling_tables(const std::string& dir, bool serial) {
  const std::vector<json> lines = progress_lines(dir);
  const std::vector<std::string> data = keys(lines, "residuals"), who = keys(lines, "solve_s");
  std::ofstream it(dir + "/coupling_iterations.csv"), win(dir + "/coupling_windows.csv");
  auto head = [&](std::ofstream& f, bool per_window) {
    f << (per_window ? "window,t_end,iterations,converged" : "window,iteration,t,converged");
    for (const auto& d : data) f << ",residual_" << d;
    for (const auto& p : who) f << ",solve_s_" << p;
    f << ",acceleration_s,wall_s,overhead_s\n";
  };
  head(it, false);
  head(win, true);
  std::map<std::string, double> solve_total, solve_window;
  double accel_total = 0, wall_total = 0, over_total = 0, accel_w = 0, wall_w = 0, over_w = 0;
  for (const json& j : lines) {
    const bool done = j.value("kind", "") == "window";
    it << j.value("window", 0) << "," << j.value("iteration", 0) << "," << j.value("t", 0.0) << ","
       << (j.value("converged", false) ? 1 : 0);
    for (const auto& d : data) it << "," << (j["residuals"].contains(d) ? j["residuals"][d].get<double>() : 0.0);
    for (const auto& p : who) {
      const double s = j.contains("solve_s") && j["solve_s"].contains(p) ? j["solve_s"][p].get<double>() : 0.0;
      it << "," << s;
      solve_window[p] += s;
      solve_total[p] += s;
    }
    const double a = j.value("acceleration_s", 0.0), w = j.value("wall_s", 0.0), o = overhead(j, serial);
    it << "," << a << "," << w << "," << o << "\n";
    accel_w += a, wall_w += w, over_w += o;
    accel_total += a, wall_total += w, over_total += o;
    if (done) {
      win << j.value("window", 0) << "," << j.value("t", 0.0) << "," << j.value("iteration", 0) << ","
          << (j.value("converged", false) ? 1 : 0);
      for (const auto& d : data) win << "," << (j["residuals"].contains(d) ? j["residuals"][d].get<double>() : 0.0);
      for (const auto& p : who) win << "," << solve_window[p];
      win << "," << accel_w << "," << wall_w << "," << over_w << "\n";
      solve_window.clear();
      accel_w = wall_w = over_w = 0;
    }
  }
  json t = {{"acceleration_s", accel_total},
            {"overhead_s", over_total},
            {"wall_s", wall_total},
            {"overhead_share", wall_total > 0 ? over_total / wall_total : 0.0}};
  t["solve_s"] = json::object();
  for (const auto& [p, s] : solve_total) t["solve_s"][p] = s;
  return t;
}

json monitor_metrics(const cfg::CaseFile& c, const std::string& dir, const std::vector<std::string>& participants,
                     std::string& error, std::vector<std::string>* skipped) {
  std::vector<std::pair<std::string, TimeSeries>> owned;
  for (const auto& p : participants) {
    std::ifstream in(dir + "/" + p + "_monitors.csv");
    std::string line;
    if (!in || !std::getline(in, line)) continue;
    std::vector<std::string> cols;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) cols.push_back(f);
    std::vector<TimeSeries> s(cols.size());
    while (std::getline(in, line)) {
      std::stringstream ls(line);
      std::vector<double> v;
      for (std::string f; std::getline(ls, f, ',');) v.push_back(std::stod(f));
      if (v.size() != cols.size()) continue;  // a row cut short by a failed run
      for (size_t k = 1; k < cols.size(); ++k) s[k].t.push_back(v[0]), s[k].v.push_back(v[k]);
    }
    for (size_t k = 1; k < cols.size(); ++k) owned.emplace_back(cols[k], std::move(s[k]));
  }
  std::vector<std::pair<std::string, const TimeSeries*>> series;
  for (const auto& [n, s] : owned)
    if (!s.t.empty()) series.emplace_back(n, &s);
  std::map<std::string, double> m;
  ListMetrics lists;
  try {
    derive_case_metrics(c, series, m, &lists, skipped);
  } catch (const std::exception& e) {
    error = e.what();
  }
  json out = json::object();
  for (const auto& [k, v] : m) out[k] = v;
  for (const auto& [k, v] : lists) out[k] = v;
  return out;
}

}  // namespace asperity::orchestrator

#include "orchestrator/progress_view.hpp"

#include <chrono>
#include <cmath>
#include <fstream>

namespace asperity::orchestrator {
namespace {
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
std::string clock_text(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return buf;
}
}  // namespace

double remaining_seconds(const nlohmann::json& line, double elapsed) {
  const double t = line.value("t", 0.0), end = line.value("end", 1.0);
  const int step = line.value("step", 0), steps = line.value("steps", 0);
  double done = end > 0 ? std::min(1.0, t / end) : 0;
  if (line.value("kind", "") == "step" && steps > 0 && step > 0) done = std::min(1.0, double(step) / steps);
  return done > 0 ? elapsed * (1 - done) / done : 0;
}

ProgressView::ProgressView(std::string path, bool terminal)
    : path_(std::move(path)), terminal_(terminal), start_(now_s()) {}

void ProgressView::update() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) return;
  in.seekg(offset_);
  std::string chunk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  offset_ += long(chunk.size());
  partial_ += chunk;
  size_t nl;
  while ((nl = partial_.find('\n')) != std::string::npos) {
    std::string line = partial_.substr(0, nl);
    partial_.erase(0, nl + 1);
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    const std::string kind = j.value("kind", "");
    if (kind == "newton") {
      show_newton(j);
      continue;
    }
    // the main run's windows and steps (not those of a refinement level or a study variant)
    if (kind != "iteration" && j.value("run", "").empty()) windows_.push_back(j);
    newton_.clear();
    last_ = j;
    show(j);
  }
}

void ProgressView::show_newton(const nlohmann::json& j) {
  char text[160];
  std::snprintf(text, sizeof text, "%s Newton %d: |R| %.1e (from %.1e, %s)", j.value("who", "").c_str(),
                j.value("iteration", 0), j.value("residual", 0.0), j.value("initial", 0.0),
                clock_text(j.value("elapsed", 0.0)).c_str());
  newton_ = text;
  if (terminal_) {
    if (!last_.is_null()) show(last_);
  } else if (now_s() - last_newton_plain_ > 5.0) {
    std::fprintf(stdout, "    %s\n", text);
    std::fflush(stdout);
    last_newton_plain_ = now_s();
  }
}

void ProgressView::show(const nlohmann::json& j) {
  const std::string kind = j.value("kind", "");
  const double t = j.value("t", 0.0), end = j.value("end", 1.0);
  const double frac = end > 0 ? std::min(1.0, t / end) : 0;
  const double elapsed = now_s() - start_;
  const double eta = remaining_seconds(j, elapsed);
  std::string res;
  if (j.contains("residuals"))
    for (auto it = j["residuals"].begin(); it != j["residuals"].end(); ++it) {
      char b[64];
      std::snprintf(b, sizeof b, " %s %.1e", it.key().c_str(), it.value().get<double>());
      res += b;
    }
  char what[160];
  const std::string run = j.value("run", "");
  if (kind == "step")
    std::snprintf(what, sizeof what, "%s%sstep %d/%d, newton %d", run.c_str(), run.empty() ? "" : ": ",
                  j.value("step", 0), j.value("steps", 0), j.value("newton", 0));
  else std::snprintf(what, sizeof what, "window %d, iteration %d", j.value("window", 0), j.value("iteration", 0));
  if (terminal_) {
    const int width = 24, full = int(std::round(frac * width));
    std::string bar = std::string(size_t(full), '#') + std::string(size_t(width - full), '-');
    // a variant's steps say nothing of the whole study's remaining time
    const std::string eta_text = run.empty() ? ", ETA " + clock_text(eta) : "";
    std::fprintf(stdout, "\r  t = %-10.4g [%s] %3.0f%%  %s %s  %s%s%s%s   ", t, bar.c_str(), 100 * frac, what,
                 res.c_str(), clock_text(elapsed).c_str(), eta_text.c_str(), newton_.empty() ? "" : "  | ",
                 newton_.c_str());
    std::fflush(stdout);
    drawn_ = true;
  } else if (kind != "iteration") {
    std::fprintf(stdout, "  t = %-10.4g %3.0f%%  %s%s%s  (%s)\n", t, 100 * frac, what, res.empty() ? "" : "  residuals",
                 res.c_str(), clock_text(elapsed).c_str());
    std::fflush(stdout);
  }
}

void ProgressView::finish() {
  update();
  if (terminal_ && drawn_) std::fprintf(stdout, "\n");
  drawn_ = false;
}

}  // namespace asperity::orchestrator

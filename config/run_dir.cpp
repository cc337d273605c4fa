#include "config/run_dir.hpp"

#include <ctime>
#include <filesystem>
#include <fstream>

#include "base/errors.hpp"

namespace asperity {

RunDirectory::RunDirectory(std::string root) : root_(std::move(root)) {
  std::error_code ec;
  for (const char* sub : {"", "/logs", "/results", "/plots"}) {
    std::filesystem::create_directories(root_ + sub, ec);
    if (ec) throw UserError("cannot create run directory '" + root_ + sub + "': " + ec.message());
  }
}

void RunDirectory::write_text(const std::string& relative, const std::string& text) const {
  std::ofstream out(path(relative));
  out << text;
  if (!out) throw UserError("cannot write '" + path(relative) + "'");
}

void RunDirectory::write_summary(const nlohmann::json& summary) const {
  std::string tmp = path("summary.json.tmp");
  {
    std::ofstream out(tmp);
    out << summary.dump(2) << "\n";
    if (!out) throw UserError("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path("summary.json"));
}

std::string claim_run_directory(const std::string& requested, const std::string& base, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (requested.empty()) {
    char stamp[32];
    const std::time_t t = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
    const std::string stem = base + "-" + stamp;
    fs::create_directories(fs::path(stem).parent_path(), ec);
    for (int k = 1; k < 10000; ++k) {
      const std::string candidate = k == 1 ? stem : stem + "-" + std::to_string(k);
      if (fs::create_directory(candidate, ec)) return candidate;  // atomic: the first to create it owns it
      if (ec) throw UserError("cannot create run directory '" + candidate + "': " + ec.message());
    }
    throw UserError("cannot find a free run directory name after '" + stem + "'");
  }
  if (fs::exists(requested) && !fs::is_directory(requested))
    throw UserError("--out '" + requested + "' is a file, not a directory");
  if (fs::is_directory(requested) && !fs::is_empty(requested)) {
    const bool a_run = fs::exists(requested + "/summary.json") || fs::exists(requested + "/case.yaml") ||
                       fs::exists(requested + "/progress.jsonl") || fs::exists(requested + "/sweep.csv") ||
                       fs::exists(requested + "/sweep.json");
    if (!force)
      throw UserError("run directory '" + requested + "' exists and is not empty" +
                      (a_run ? std::string(" (it holds another run's results)") : std::string()) +
                      ": give another --out, or add --force to replace " + (a_run ? "that run" : "its contents"));
    if (!a_run)
      throw UserError("--force: '" + requested +
                      "' does not look like a run directory (no summary.json, case.yaml, progress.jsonl, "
                      "sweep.csv or sweep.json); not deleting its contents: give another --out");
    for (const auto& entry : fs::directory_iterator(requested)) fs::remove_all(entry.path());
  }
  fs::create_directories(requested, ec);
  if (ec) throw UserError("cannot create run directory '" + requested + "': " + ec.message());
  return requested;
}

TimeSeriesWriter::TimeSeriesWriter(const std::string& path, const std::vector<std::string>& columns)
    : n_(columns.size()) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw UserError("cannot write '" + path + "'");
  for (size_t i = 0; i < columns.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', f_);
  std::fflush(f_);
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (f_) std::fclose(f_);
}

void TimeSeriesWriter::row(const std::vector<double>& values) {
  for (size_t i = 0; i < values.size(); ++i) std::fprintf(f_, "%s%.12g", i ? "," : "", values[i]);
  std::fputc('\n', f_);
  std::fflush(f_);
}

}  // namespace asperity

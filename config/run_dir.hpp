#pragma once
// The run directory contract (DESIGN.md section 3): summary.json, logs/, results/, plots/,
// case.yaml, plus monitors.csv with every monitored time series.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace asperity {

class RunDirectory {
 public:
  explicit RunDirectory(std::string root);  // creates root, logs/, results/, plots/
  const std::string& root() const { return root_; }
  std::string path(const std::string& relative) const { return root_ + "/" + relative; }
  void write_text(const std::string& relative, const std::string& text) const;
  // Written to a temporary file and renamed, so readers never see half a summary.
  void write_summary(const nlohmann::json& summary) const;

 private:
  std::string root_;
};

// The directory a new run (or sweep) writes to, created here. Without `requested` it is
// `base`-STAMP (to the second), with -2, -3, ... appended when that exists already (two runs
// started in the same second get two directories). An existing `requested` directory that is not
// empty is refused (it holds another run's results) unless `force`; then its contents are removed,
// but only if it looks like a run directory (summary.json, case.yaml, progress.jsonl, sweep.csv
// or sweep.json).
std::string claim_run_directory(const std::string& requested, const std::string& base, bool force);

// CSV time series flushed after every row, so a failed run keeps what it computed.
class TimeSeriesWriter {
 public:
  TimeSeriesWriter(const std::string& path, const std::vector<std::string>& columns);
  ~TimeSeriesWriter();
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;
  void row(const std::vector<double>& values);

 private:
  std::FILE* f_ = nullptr;
  size_t n_;
};

}  // namespace asperity

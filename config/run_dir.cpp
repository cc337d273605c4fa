#include "config/run_dir.hpp"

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

#include "base/log.hpp"
#include "base/run_context.hpp"

#include <chrono>
#include <cstdlib>
#include <mutex>

namespace asperity {
namespace {
struct Sinks {
  std::mutex mutex;
  std::FILE* file = nullptr;
  LogLevel stderr_level = LogLevel::info;
  // ASPERITY_DEBUG=1 puts debug lines (Newton iterations, ...) into the run's log file, or, in a
  // process without one (a coupled participant, whose stderr the orchestrator keeps in logs/), on
  // stderr
  bool debug = RunContext::get().debug;
  LogLevel file_level = debug ? LogLevel::debug : LogLevel::info;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};
Sinks& sinks() {
  static Sinks s;
  return s;
}
const char* tag(LogLevel l) {
  switch (l) {
    case LogLevel::debug:
      return "debug";
    case LogLevel::info:
      return "info";
    case LogLevel::warn:
      return "warning";
    case LogLevel::error:
      return "error";
  }
  return "";
}
}  // namespace

bool Logger::enabled(LogLevel l) const {
  const Sinks& s = sinks();
  return l >= s.stderr_level || (s.file && l >= s.file_level) || (!s.file && s.debug);
}

void Logger::write(LogLevel level, const std::string& m) const {
  if (!enabled(level)) return;
  Sinks& s = sinks();
  std::lock_guard<std::mutex> lock(s.mutex);
  double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.start).count();
  if (level >= s.stderr_level || (!s.file && s.debug))
    std::fprintf(stderr, "[%s] %s%s%s\n", name_.c_str(), level >= LogLevel::warn ? tag(level) : "",
                 level >= LogLevel::warn ? ": " : "", m.c_str());
  if (s.file && level >= s.file_level) {
    std::fprintf(s.file, "%9.3f %-7s [%s] %s\n", t, tag(level), name_.c_str(), m.c_str());
    std::fflush(s.file);
  }
}

void LogSinks::set_file(const std::string& path) {
  Sinks& s = sinks();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.file) std::fclose(s.file);
  s.file = std::fopen(path.c_str(), "a");
}
void LogSinks::close_file() {
  Sinks& s = sinks();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.file) std::fclose(s.file);
  s.file = nullptr;
}
void LogSinks::set_stderr_level(LogLevel l) { sinks().stderr_level = l; }
void LogSinks::set_file_level(LogLevel l) { sinks().file_level = l; }

}  // namespace asperity

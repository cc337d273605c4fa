#pragma once
// A named logger per component. Messages go to stderr and, once a run directory exists, to its log
// file. Nothing is formatted unless the level is enabled, so hot paths stay quiet.
#include <cstdio>
#include <memory>
#include <string>

namespace asperity {

enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3 };

class Logger {
 public:
  explicit Logger(std::string name) : name_(std::move(name)) {}
  void debug(const std::string& m) const { write(LogLevel::debug, m); }
  void info(const std::string& m) const { write(LogLevel::info, m); }
  void warn(const std::string& m) const { write(LogLevel::warn, m); }
  void error(const std::string& m) const { write(LogLevel::error, m); }
  bool enabled(LogLevel l) const;
  const std::string& name() const { return name_; }

 private:
  void write(LogLevel level, const std::string& m) const;
  std::string name_;
};

// Global sinks shared by all loggers of a process.
struct LogSinks {
  static void set_file(const std::string& path);  // append every message here too
  static void close_file();
  // What reaches stderr (--quiet raises it to warnings); the log file always gets info and up.
  static void set_stderr_level(LogLevel l);
  static void set_file_level(LogLevel l);
};

}  // namespace asperity

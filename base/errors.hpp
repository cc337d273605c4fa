#pragma once
// Typed errors of input. User errors (bad case, bad input, a solve that cannot proceed) are always
// checked and carry a message that says what is wrong and how to fix it; every main catches them
// once. Numerical errors of the FE core derive from these in fem/errors.hpp.
#include <stdexcept>
#include <string>

namespace asperity {

// Base of every error caused by input rather than by a bug.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input at a known place in a file: "file:line:col: what. hint".
class InputError : public UserError {
 public:
  InputError(std::string file, int line, int column, const std::string& what, const std::string& hint = "")
      : UserError(format(file, line, column, what, hint)), file_(std::move(file)), line_(line), column_(column) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& what,
                            const std::string& hint) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
    s += ": error: " + what;
    if (!hint.empty()) s += "\n  hint: " + hint;
    return s;
  }
  std::string file_;
  int line_, column_;
};

}  // namespace asperity

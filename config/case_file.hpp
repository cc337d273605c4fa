#pragma once
// A case file loaded, overridden (--set key=value), validated against the scene schema and with
// its parameters evaluated. Readers take values from `root` (defaults are filled in) and report
// semantic errors (a boundary the mesh lacks, ...) at the offending node with fail().
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

#include "fem/expression.hpp"

namespace asperity::cfg {

struct Schema;

class CaseFile {
 public:
  // Throws InputError/UserError (with file and line) on any problem.
  static CaseFile load(const std::string& path, const std::vector<std::string>& overrides, const Schema& schema);

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }
  const std::map<std::string, double>& parameters() const { return parameters_; }
  // A path given in the case, relative to the case file's folder unless absolute.
  std::string resolve_path(const std::string& p) const;
  // A number or expression string in `variables` (plus the parameters).
  Expression expression(const YAML::Node& node, const std::vector<std::string>& variables) const;
  double number(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& what, const std::string& hint = "") const;
  std::string resolved_yaml() const;  // the case as run (defaults and overrides applied)

 private:
  std::string path_, dir_;
  std::vector<std::string> overrides_;  // the --set arguments, for errors at their nodes
  YAML::Node root_;
  std::map<std::string, double> parameters_;
};

// Applies "a.b.c=value" to a YAML tree. List items are addressed by their `name` or index; the
// value's nodes carry lines from kSetLine * (index + 1) on (schema.hpp).
void apply_override(YAML::Node root, const std::string& assignment, int index = 0);

}  // namespace asperity::cfg

#include "config/case_file.hpp"

#include <filesystem>
#include <fstream>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "config/schema.hpp"

namespace asperity::cfg {

namespace {
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t a = 0;
  for (size_t b; (b = s.find(sep, a)) != std::string::npos; a = b + 1) out.push_back(s.substr(a, b - a));
  out.push_back(s.substr(a));
  return out;
}
}  // namespace

void apply_override(YAML::Node root, const std::string& assignment, int index) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UserError("--set '" + assignment + "': expected key.path=value (e.g. time.step=0.01)");
  std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(std::string(size_t(kSetLine) * size_t(index + 1), '\n') + text);
  } catch (const YAML::Exception& e) {
    throw UserError("--set '" + assignment + "': the value is not valid YAML (" + e.msg + ")");
  }
  auto parts = split(key, '.');
  YAML::Node node = root;
  std::string where = "case";
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      YAML::Node found;
      bool have = false;
      std::vector<std::string> names;
      for (size_t k = 0; k < node.size(); ++k) {
        YAML::Node item = node[k];
        if (item.IsMap() && item["name"]) {
          names.push_back(item["name"].as<std::string>());
          if (!have && names.back() == p) found.reset(item), have = true;
        }
        if (!have && p == std::to_string(k)) found.reset(item), have = true;
      }
      if (!have)
        throw UserError("--set " + key + ": " + where + " has no item named '" + p + "'" + did_you_mean(p, names) +
                        (names.empty() ? "" : " (items: " + join(names) + ")"));
      if (last) found = value;
      node.reset(found);
    } else {
      if (node.IsDefined() && !node.IsMap() && !node.IsNull())
        throw UserError("--set " + key + ": " + where + " is not a mapping");
      if (last) {
        node[p] = value;
      } else {
        YAML::Node child = node[p];
        if (!child) node[p] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = node[p];
        node.reset(next);
      }
    }
    where += "." + p;
  }
}

CaseFile CaseFile::load(const std::string& path, const std::vector<std::string>& overrides, const Schema& schema) {
  CaseFile c;
  c.path_ = path;
  c.dir_ = std::filesystem::path(path).parent_path().string();
  if (!std::filesystem::exists(path)) throw InputError(path, 0, 0, "case file not found", "check the path");
  try {
    c.root_ = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    // A tab in the indentation is the usual cause, and YAML's own message does not say so.
    std::ifstream in(path);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      const size_t tab = line.find('\t');
      if (tab != std::string::npos && line.find_first_not_of(" \t") >= tab)
        throw InputError(path, n, int(tab) + 1, "a tab character in the indentation",
                         "YAML indents with spaces only: replace the tab by spaces");
    }
    throw InputError(path, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg,
                     "check indentation and that lists use '- ' and mappings 'key: value'");
  }
  if (c.root_.IsNull()) throw InputError(path, 0, 0, "the case file is empty", "a case needs at least 'bodies:'");
  if (!c.root_.IsMap()) throw InputError(path, 1, 1, "a case file must be a mapping of top-level keys");
  c.overrides_ = overrides;
  for (size_t k = 0; k < overrides.size(); ++k) apply_override(c.root_, overrides[k], int(k));
  // Parameters first: numbers, or expressions of the parameters above them.
  if (YAML::Node params = c.root_["parameters"]) {
    if (!params.IsMap()) c.fail(params, "parameters must be a mapping of name: value");
    for (auto it : params) {
      std::string name = it.first.as<std::string>();
      double v;
      if (!it.second.IsScalar()) c.fail(it.second, "parameter '" + name + "' must be a number");
      if (!YAML::convert<double>::decode(it.second, v)) {
        try {
          v = Expression::parse(it.second.as<std::string>(), {}, c.parameters_)({});
        } catch (const ExpressionError& e) {
          c.fail(it.second, "parameter '" + name + "': " + e.what(),
                 "a parameter may use the parameters defined above it");
        }
      }
      c.parameters_[name] = v;
    }
  }
  validate(c.root_, schema, path, c.parameters_, c.overrides_);
  return c;
}

std::string CaseFile::resolve_path(const std::string& p) const {
  std::filesystem::path fp(p);
  if (fp.is_absolute() || dir_.empty()) return fp.string();
  return (std::filesystem::path(dir_) / fp).string();
}

Expression CaseFile::expression(const YAML::Node& node, const std::vector<std::string>& variables) const {
  double v;
  if (YAML::convert<double>::decode(node, v)) return Expression::constant(v);
  try {
    return Expression::parse(node.as<std::string>(), variables, parameters_);
  } catch (const ExpressionError& e) {
    fail(node, e.what());
  }
}

double CaseFile::number(const YAML::Node& node) const { return expression(node, {})({}); }

void CaseFile::fail(const YAML::Node& at, const std::string& what, const std::string& hint) const {
  int line = at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  int col = at.Mark().column >= 0 ? at.Mark().column + 1 : 0;
  if (line > kSetLine) throw UserError(located_error(path_, line, col, what, hint, overrides_));
  throw InputError(path_, line, col, what, hint);
}

std::string CaseFile::resolved_yaml() const {
  YAML::Emitter out;
  out << root_;
  return std::string(out.c_str()) + "\n";
}

}  // namespace asperity::cfg

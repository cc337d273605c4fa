#include "config/schema.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "fem/expression.hpp"

namespace asperity::cfg {

SchemaPtr number(const std::string& unit) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::number;
  s->unit = unit;
  return s;
}
SchemaPtr integer() {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::integer;
  return s;
}
SchemaPtr boolean() {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::boolean;
  return s;
}
SchemaPtr string() {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::string;
  return s;
}
SchemaPtr choice(std::vector<std::string> choices) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::choice;
  s->choices = std::move(choices);
  return s;
}
SchemaPtr expression(std::vector<std::string> variables, const std::string& unit) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::expression;
  s->variables = std::move(variables);
  s->unit = unit;
  return s;
}
SchemaPtr list(SchemaPtr element, int min_items, int max_items) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::list;
  s->element = std::move(element);
  s->min_items = min_items;
  s->max_items = max_items;
  return s;
}
SchemaPtr object(std::vector<Field> fields, std::string doc) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::object;
  s->fields = std::move(fields);
  s->doc = std::move(doc);
  return s;
}
SchemaPtr map_of(SchemaPtr value) {
  auto s = std::make_shared<Schema>();
  s->kind = Kind::map;
  s->element = std::move(value);
  return s;
}
SchemaPtr any() { return std::make_shared<Schema>(); }
SchemaPtr range(SchemaPtr s, std::optional<double> min, std::optional<double> max, bool min_exclusive,
                bool max_exclusive) {
  s->min = min;
  s->max = max;
  s->min_exclusive = min_exclusive;
  s->max_exclusive = max_exclusive;
  return s;
}
Field required(std::string key, SchemaPtr s, std::string doc) {
  return {std::move(key), std::move(s), true, std::nullopt, std::move(doc)};
}
Field optional(std::string key, SchemaPtr s, std::string doc) {
  return {std::move(key), std::move(s), false, std::nullopt, std::move(doc)};
}
Field with_default(std::string key, SchemaPtr s, std::string default_yaml, std::string doc) {
  return {std::move(key), std::move(s), false, std::move(default_yaml), std::move(doc)};
}

namespace {

std::string kind_name(const Schema& s) {
  switch (s.kind) {
    case Kind::number:
      return "number";
    case Kind::integer:
      return "integer";
    case Kind::boolean:
      return "boolean";
    case Kind::string:
      return "string";
    case Kind::choice:
      return "one of `" + join(s.choices, "`, `") + "`";
    case Kind::expression:
      return s.variables.empty() ? "number or expression" : "expression of (" + join(s.variables) + ")";
    case Kind::list:
      return "list of " + kind_name(*s.element);
    case Kind::object:
      return "mapping";
    case Kind::map:
      return "mapping name -> " + kind_name(*s.element);
    case Kind::any:
      return "any";
  }
  return "?";
}

std::string range_text(const Schema& s) {
  std::string r;
  if (s.min)
    r += (s.min_exclusive ? "> " : ">= ") + ([&] {
           std::ostringstream o;
           o << *s.min;
           return o.str();
         })();
  if (s.max)
    r += std::string(r.empty() ? "" : ", ") + (s.max_exclusive ? "< " : "<= ") + ([&] {
           std::ostringstream o;
           o << *s.max;
           return o.str();
         })();
  return r;
}

class Validator {
 public:
  Validator(const std::string& file, const std::map<std::string, double>& constants,
            const std::vector<std::string>& overrides)
      : file_(file), constants_(constants), overrides_(overrides) {}

  void check(YAML::Node node, const Schema& s, const std::string& path) {
    switch (s.kind) {
      case Kind::any:
        return;
      case Kind::number:
      case Kind::integer:
        return check_number(node, s, path);
      case Kind::boolean: {
        bool b;
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, b)) error(node, path + " must be true or false");
        return;
      }
      case Kind::string:
        if (!node.IsScalar()) error(node, path + " must be a string");
        return;
      case Kind::choice: {
        if (!node.IsScalar()) return error(node, path + " must be one of: " + join(s.choices));
        std::string v = node.as<std::string>();
        for (const auto& c : s.choices)
          if (c == v) return;
        return error(node, "'" + v + "' is not a valid value for " + path + did_you_mean(v, s.choices),
                     "choose one of: " + join(s.choices));
      }
      case Kind::expression:
        return check_expression(node, s, path);
      case Kind::list:
        return check_list(node, s, path);
      case Kind::map: {
        if (!node.IsMap()) return error(node, path + " must be a mapping (name: value)");
        check_duplicates(node, path);
        for (auto it : node) check(it.second, *s.element, path + "." + it.first.as<std::string>());
        return;
      }
      case Kind::object:
        return check_object(node, s, path);
    }
  }

  void finish() const {
    if (errors_.empty()) return;
    std::string all;
    for (size_t i = 0; i < errors_.size(); ++i) all += (i ? "\n" : "") + errors_[i];
    if (errors_.size() == 1) throw UserError(all);
    throw UserError(all + "\n" + std::to_string(errors_.size()) + " problems in " + file_);
  }

 private:
  void error(const YAML::Node& node, const std::string& what, const std::string& hint = "") {
    error_at(node.Mark(), what, hint);
  }
  void error_at(const YAML::Mark& mark, const std::string& what, const std::string& hint = "") {
    int line = mark.line >= 0 ? mark.line + 1 : 0;
    int col = mark.column >= 0 ? mark.column + 1 : 0;
    errors_.push_back(located_error(file_, line, col, what, hint, overrides_));
  }

  void check_number(YAML::Node node, const Schema& s, const std::string& path) {
    if (!node.IsScalar()) return error(node, path + " must be a number");
    std::string text = node.as<std::string>();
    const YAML::Mark mark = node.Mark();  // the resolved node below has none
    double v;
    if (!YAML::convert<double>::decode(node, v)) {
      // A number may be written as an expression of the case's parameters, e.g. "E/(2*(1+nu))".
      try {
        v = Expression::parse(text, {}, constants_)({});
      } catch (const ExpressionError& e) {
        return error(node, path + " must be a number (or an expression of parameters): " + e.what());
      }
      node = v;  // the resolved case shows the value that was used
      std::ostringstream shown;
      shown << v;
      text += " = " + shown.str();
    }
    if (!std::isfinite(v)) return error_at(mark, path + " must be finite");
    if (s.kind == Kind::integer && v != std::floor(v))
      return error_at(mark, path + " must be an integer, got " + text);
    bool low = s.min && (s.min_exclusive ? !(v > *s.min) : !(v >= *s.min));
    bool high = s.max && (s.max_exclusive ? !(v < *s.max) : !(v <= *s.max));
    if (low || high) error_at(mark, path + " = " + text + " is out of range (must be " + range_text(s) + ")");
  }

  void check_expression(YAML::Node node, const Schema& s, const std::string& path) {
    if (!node.IsScalar()) return error(node, path + " must be a number or an expression string");
    double v;
    if (YAML::convert<double>::decode(node, v)) return;
    try {
      Expression::parse(node.as<std::string>(), s.variables, constants_);
    } catch (const ExpressionError& e) {
      error(node, path + ": " + e.what());
    }
  }

  void check_list(YAML::Node node, const Schema& s, const std::string& path) {
    if (!node.IsSequence()) return error(node, path + " must be a list");
    int n = int(node.size());
    if (n < s.min_items || (s.max_items >= 0 && n > s.max_items)) {
      std::string want = s.min_items == s.max_items ? "exactly " + std::to_string(s.min_items)
                         : s.max_items < 0          ? "at least " + std::to_string(s.min_items)
                                           : std::to_string(s.min_items) + " to " + std::to_string(s.max_items);
      return error(node, path + " has " + std::to_string(n) + " items, needs " + want);
    }
    for (int i = 0; i < n; ++i) {
      YAML::Node item = node[size_t(i)];
      std::string label = path + "[" + std::to_string(i) + "]";
      if (item.IsMap() && item["name"] && item["name"].IsScalar())
        label = path + "[" + item["name"].as<std::string>() + "]";
      check(item, *s.element, label);
    }
  }

  void check_duplicates(const YAML::Node& node, const std::string& path) {
    std::map<std::string, int> seen;
    for (auto it : node) {
      std::string k = it.first.as<std::string>();
      if (seen[k]++ == 1) error(it.first, "key '" + k + "' appears twice in " + path);
    }
  }

  void check_object(YAML::Node node, const Schema& s, const std::string& path) {
    if (!node.IsMap()) return error(node, path + " must be a mapping of keys");
    check_duplicates(node, path);
    std::vector<const Field*> fields;
    for (const Field& f : s.fields) fields.push_back(&f);
    if (!s.discriminator.empty()) {
      YAML::Node d = node[s.discriminator];
      std::vector<std::string> names;
      for (const auto& [k, v] : s.variants) names.push_back(k);
      if (!d) return error(node, path + " needs '" + s.discriminator + "'", "one of: " + join(names));
      std::string v = d.as<std::string>();
      auto it = s.variants.find(v);
      if (it == s.variants.end())
        return error(d, "'" + v + "' is not a valid " + s.discriminator + " for " + path + did_you_mean(v, names),
                     "choose one of: " + join(names));
      for (const Field& f : it->second) fields.push_back(&f);
    }
    std::vector<std::string> known;
    for (const Field* f : fields) known.push_back(f->key);
    if (!s.discriminator.empty()) known.push_back(s.discriminator);
    for (auto it : node) {
      std::string k = it.first.as<std::string>();
      bool ok = false;
      for (const auto& name : known) ok = ok || name == k;
      if (!ok)
        error(it.first, "unknown key '" + k + "' in " + path + did_you_mean(k, known),
              "keys allowed here: " + join(known));
    }
    int given_one_of = 0;
    for (const auto& k : s.one_of) given_one_of += node[k] ? 1 : 0;
    if (given_one_of > 1 || (s.one_of_required && given_one_of == 0))
      error(node, path + " needs exactly one of: " + join(s.one_of));
    for (const Field* f : fields) {
      YAML::Node child = node[f->key];
      if (!child) {
        if (f->required) {
          error(node, path + " is missing the required key '" + f->key + "'",
                f->doc.empty() ? "" : f->key + ": " + f->doc);
          continue;
        }
        if (!f->default_yaml) continue;
        node[f->key] = YAML::Load(*f->default_yaml);
        child = node[f->key];
      }
      check(child, *f->schema, path + "." + f->key);
    }
  }

  std::string file_;
  const std::map<std::string, double>& constants_;
  const std::vector<std::string>& overrides_;
  std::vector<std::string> errors_;
};

void markdown_object(std::ostringstream& out, const Schema& s, const std::string& path,
                     std::vector<std::pair<std::string, const Schema*>>& pending) {
  auto rows = [&](const std::vector<Field>& fields) {
    for (const Field& f : fields) {
      const Schema& fs = *f.schema;
      std::string type = kind_name(fs);
      const Schema* nested = fs.kind == Kind::object ? &fs
                             : (fs.kind == Kind::list || fs.kind == Kind::map) && fs.element->kind == Kind::object
                                 ? fs.element.get()
                                 : nullptr;
      if (nested) {
        std::string sub = path.empty() ? f.key : path + "." + f.key;
        std::string anchor = sub;
        for (char& c : anchor) c = c == '.' ? '-' : c;
        type = (fs.kind == Kind::list  ? "list of "
                : fs.kind == Kind::map ? "mapping name -> "
                                       : "") +
               std::string("[mapping](#") + anchor + ")";
        pending.emplace_back(sub, nested);
      }
      std::string def = f.required ? "required" : f.default_yaml ? "`" + *f.default_yaml + "`" : "optional";
      std::string unit = fs.unit.empty() && fs.element ? fs.element->unit : fs.unit;
      std::string rng = range_text(fs.element && fs.kind == Kind::list ? *fs.element : fs);
      out << "| `" << f.key << "` | " << type << " | " << (unit.empty() ? "-" : unit) << " | " << def << " | "
          << (rng.empty() ? "-" : rng) << " | " << f.doc << " |\n";
    }
  };
  out << "\n### `" << (path.empty() ? "(top level)" : path) << "`\n\n";
  if (!s.doc.empty()) out << s.doc << "\n\n";
  if (!s.one_of.empty())
    out << "Give " << (s.one_of_required ? "exactly" : "at most") << " one of: `" << join(s.one_of, "`, `") << "`.\n\n";
  out << "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  rows(s.fields);
  for (const auto& [name, fields] : s.variants) {
    out << "| **" << s.discriminator << ": " << name << "** | | | | | |\n";
    rows(fields);
  }
}

}  // namespace

std::string located_error(const std::string& file, int line, int column, const std::string& what,
                          const std::string& hint, const std::vector<std::string>& overrides) {
  const size_t k = line > kSetLine ? size_t((line - 1) / kSetLine - 1) : overrides.size();
  if (k >= overrides.size()) return InputError(file, line, column, what, hint).what();
  return "--set '" + overrides[k] + "': error: " + what + (hint.empty() ? "" : "\n  hint: " + hint);
}

void validate(YAML::Node node, const Schema& schema, const std::string& file,
              const std::map<std::string, double>& constants, const std::vector<std::string>& overrides) {
  Validator v(file, constants, overrides);
  v.check(node, schema, "case");
  v.finish();
}

std::string markdown(const Schema& schema, const std::string& title) {
  std::ostringstream out;
  out << "# " << title << "\n";
  std::vector<std::pair<std::string, const Schema*>> pending{{"", &schema}};
  std::set<std::string> written;  // variants sharing a sub-schema (a mesh) print it once
  for (size_t i = 0; i < pending.size(); ++i) {
    auto [path, s] = pending[i];
    std::ostringstream section;
    markdown_object(section, *s, path, pending);
    if (written.insert(section.str()).second) out << section.str();
  }
  return out.str();
}

}  // namespace asperity::cfg

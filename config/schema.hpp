#pragma once
// Declarative schema for case files: one description validates a YAML tree (with file, line and a
// hint for every problem), fills in defaults, and generates docs/case-format.md.
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace asperity::cfg {

struct Schema;
using SchemaPtr = std::shared_ptr<Schema>;

struct Field {
  std::string key;
  SchemaPtr schema;
  bool required = false;
  std::optional<std::string> default_yaml;  // YAML text inserted when the key is absent
  std::string doc;
};

enum class Kind { number, integer, boolean, string, choice, expression, list, object, map, any };

struct Schema {
  Kind kind = Kind::any;
  std::string doc, unit;
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;    // choice
  std::vector<std::string> variables;  // expression: its free variables
  SchemaPtr element;                   // list element, map value
  int min_items = 0, max_items = -1;   // list
  std::vector<Field> fields;           // object
  // Object variants selected by the value of `discriminator` (e.g. a body's `type`).
  std::string discriminator;
  std::map<std::string, std::vector<Field>> variants;
  // At most/exactly one of these keys (e.g. a mesh `file` or a generator).
  std::vector<std::string> one_of;
  bool one_of_required = false;

  // Builder helpers, chained: num().unit("Pa").gt(0)
  Schema& with_unit(std::string u) {
    unit = std::move(u);
    return *this;
  }
};

// Constructors of schema nodes.
SchemaPtr number(const std::string& unit = "");
SchemaPtr integer();
SchemaPtr boolean();
SchemaPtr string();
SchemaPtr choice(std::vector<std::string> choices);
// A number or an expression string in the given variables (and the case's parameters).
SchemaPtr expression(std::vector<std::string> variables, const std::string& unit = "");
SchemaPtr list(SchemaPtr element, int min_items = 0, int max_items = -1);
SchemaPtr object(std::vector<Field> fields, std::string doc = "");
SchemaPtr map_of(SchemaPtr value);
SchemaPtr any();
// Range setters on number/integer schemas; return the same pointer.
SchemaPtr range(SchemaPtr s, std::optional<double> min, std::optional<double> max, bool min_exclusive = false,
                bool max_exclusive = false);

Field required(std::string key, SchemaPtr s, std::string doc);
Field optional(std::string key, SchemaPtr s, std::string doc);  // absent = not given
Field with_default(std::string key, SchemaPtr s, std::string default_yaml, std::string doc);

// Validates `node` (and fills defaults into it). `constants` are the case's parameters, which
// numbers and expressions may use. Throws InputError listing every problem found.
void validate(YAML::Node node, const Schema& schema, const std::string& file,
              const std::map<std::string, double>& constants, const std::vector<std::string>& overrides = {});

// Nodes given by `--set` are parsed with kSetLine * (k + 1) blank lines before them (k the
// override's index), so that an error at one of them names the --set argument instead of a line
// of the file: the message for an error at (line, column).
inline constexpr int kSetLine = 100000;
std::string located_error(const std::string& file, int line, int column, const std::string& what,
                          const std::string& hint, const std::vector<std::string>& overrides);

// Markdown reference of a schema: one table per object, keys with type, unit, default, range.
std::string markdown(const Schema& schema, const std::string& title);

}  // namespace asperity::cfg

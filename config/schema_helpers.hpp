#pragma once
// Small building blocks shared by the parts of the case schema (case_schema.cpp, fluid_schema.cpp).
#include <optional>

#include "config/schema.hpp"

namespace asperity::cfg {

inline const std::vector<std::string> kXY = {"x", "y"};
inline const std::vector<std::string> kXYT = {"x", "y", "t"};

inline SchemaPtr vec2(SchemaPtr component) { return list(std::move(component), 2, 2); }
inline SchemaPtr positive(const std::string& unit) { return range(number(unit), 0.0, std::nullopt, true); }
inline SchemaPtr nonnegative(const std::string& unit) { return range(number(unit), 0.0, std::nullopt); }

// The fields of a body of type fluid (config/fluid_schema.cpp).
std::vector<Field> fluid_body_fields();

}  // namespace asperity::cfg

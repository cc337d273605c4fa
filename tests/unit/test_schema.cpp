#include <gtest/gtest.h>

#include <fstream>

#include "temp_path.hpp"
#include "config/case_file.hpp"
#include "config/case_schema.hpp"
#include "config/schema.hpp"
#include "fem/errors.hpp"

using namespace asperity;

namespace {
std::string write_case(const std::string& name, const std::string& text) {
  std::string path = test_temp_path(name);
  std::ofstream(path) << text;
  return path;
}
const char* kGood = R"(parameters:
  E0: 200
  E1: 2*E0
bodies:
  - name: block
    type: solid
    mesh: {rectangle: {origin: [0, 0], size: [1, 1]}, cells: [2, 2]}
    material: {E: E1, nu: 0.3}
    boundary_conditions:
      - {boundary: left, type: displacement, value: [0, "0.1*t"]}
)";
std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
  try {
    cfg::CaseFile::load(write_case("c.yaml", text), overrides, cfg::case_schema());
  } catch (const UserError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(CaseFile, ValidCaseGetsDefaultsAndParameters) {
  auto c = cfg::CaseFile::load(write_case("good.yaml", kGood), {}, cfg::case_schema());
  const YAML::Node b = c.root()["bodies"][0];
  EXPECT_DOUBLE_EQ(b["material"]["E"].as<double>(), 400.0);      // expression of parameters
  EXPECT_EQ(b["kinematics"].as<std::string>(), "plane_strain");  // default filled in
  EXPECT_EQ(c.root()["time"]["newton"]["max_iterations"].as<int>(), 25);
  EXPECT_NE(c.resolved_yaml().find("plane_strain"), std::string::npos);
}

TEST(CaseFile, OverridesAddressListItemsByName) {
  auto c = cfg::CaseFile::load(write_case("good.yaml", kGood), {"bodies.block.material.nu=0.25", "time.step=0.5"},
                               cfg::case_schema());
  EXPECT_DOUBLE_EQ(c.root()["bodies"][0]["material"]["nu"].as<double>(), 0.25);
  EXPECT_DOUBLE_EQ(c.root()["time"]["step"].as<double>(), 0.5);
  EXPECT_NE(error_of(kGood, {"bodies.blok.material.nu=0.2"}).find("did you mean 'block'"), std::string::npos);
  EXPECT_NE(error_of(kGood, {"nonsense"}).find("expected key.path=value"), std::string::npos);
}

// Each bad input yields a message with the line and a hint.
TEST(CaseFile, BadInputMessages) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"material: {E: E1", "material: {Ee: E1", "unknown key 'Ee'"},
      {"material: {E: E1", "material: {E: -5", "out of range (must be > 0)"},
      {"nu: 0.3}", "nu: 0.5}", "nu = 0.5 is out of range (must be > -1, < 0.5)"},
      {"type: solid", "type: solidd", "did you mean 'solid'"},
      {"cells: [2, 2]", "cells: [2]", "has 1 items, needs exactly 2"},
      {"cells: [2, 2]", "cells: [2, 2.5]", "must be an integer"},
      {"\"0.1*t\"", "\"0.1*tt\"", "unknown name 'tt'; did you mean 't'"},
      {"type: displacement", "type: displacment", "did you mean 'displacement'"},
      {"E1: 2*E0", "E1: 2*E00", "parameter 'E1'"},
      {"rectangle: {origin: [0, 0], size: [1, 1]}, ", "", "needs exactly one of: file, rectangle"},
      {"  - name: block\n", "  - nam: block\n", "missing the required key 'name'"},
  };
  for (const auto& c : cases) {
    std::string text = kGood;
    auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    std::string msg = error_of(text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "for '" << c.to << "' got: " << msg;
    EXPECT_NE(msg.find("c.yaml:"), std::string::npos) << msg;
  }
  EXPECT_NE(error_of("bodies: [\n  - {name: a").find("YAML syntax error"), std::string::npos);
}

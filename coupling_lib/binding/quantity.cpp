#include "coupling_lib/binding/quantity.hpp"

#include <array>
#include <utility>

#include "base/errors.hpp"
#include "base/text.hpp"

namespace asperity::coupling {
namespace {
constexpr std::array<std::pair<Quantity, const char*>, 12> kNames = {{
    {Quantity::displacement, "displacement"},
    {Quantity::position, "position"},
    {Quantity::velocity, "velocity"},
    {Quantity::force, "force"},
    {Quantity::fluid_force, "fluid_force"},
    {Quantity::seepage, "seepage"},
    {Quantity::porosity, "porosity"},
    {Quantity::permeability, "permeability"},
    {Quantity::pressure, "pressure"},
    {Quantity::active, "active"},
    {Quantity::multiplier, "multiplier"},
    {Quantity::compliance, "compliance"},
}};
}  // namespace

const char* to_string(Quantity q) {
  for (const auto& [k, n] : kNames)
    if (k == q) return n;
  return "?";
}

Quantity quantity_from_string(const std::string& meaning, const std::string& data) {
  std::vector<std::string> known;
  for (const auto& [k, n] : kNames) {
    if (meaning == n) return k;
    known.push_back(n);
  }
  throw UserError("coupling data '" + data + "' carries '" + meaning + "', which no field solver knows" +
                  did_you_mean(meaning, known) + " (set coupling.data[].quantity to one of " + join(known) + ")");
}

std::string names(const std::vector<Quantity>& qs) {
  std::vector<std::string> s;
  for (Quantity q : qs) s.push_back(to_string(q));
  return join(s);
}

}  // namespace asperity::coupling

#include "orchestrator/plan.hpp"

#include <map>
#include <set>

#include "base/text.hpp"

namespace asperity::orchestrator {
namespace {

const std::map<std::string, std::string> kSolverOfRole = {
    {"solid", "solid_solver"}, {"poro", "poro_solver"}, {"fluid", "fluid_solver"}, {"contact", "contact_broker"}};

// Participants the physics of the scene calls for: one per coupled body, plus a contact broker
// when there are contact interfaces.
std::vector<PlannedParticipant> scene_participants(const cfg::CaseFile& c) {
  std::vector<PlannedParticipant> out;
  for (const YAML::Node& b : c.root()["bodies"]) {
    std::string type = b["type"].as<std::string>();
    out.push_back({b["name"].as<std::string>(), kSolverOfRole.at(type), type, {}});
  }
  for (const YAML::Node& i : c.root()["interfaces"])
    if (i["type"].as<std::string>() == "contact") {
      out.push_back({"contact", "contact_broker", "contact", {}});
      break;
    }
  return out;
}

}  // namespace

Plan make_plan(const cfg::CaseFile& c) {
  Plan plan;
  const YAML::Node root = c.root();
  const YAML::Node programs = root["participants"];
  if (!root["coupling"]) {
    std::set<std::string> types;
    for (const YAML::Node& b : root["bodies"]) types.insert(b["type"].as<std::string>());
    if (types.empty()) c.fail(root, "the scene has no bodies and no coupling: nothing to run");
    if (types.size() > 1 || root["interfaces"].size() > 0) {
      // A coupled scene: the participants are known even before the coupling is written down.
      plan.coupled = true;
      plan.participants = scene_participants(c);
      return plan;
    }
    const std::string type = *types.begin();
    plan.participants.push_back({kSolverOfRole.at(type), kSolverOfRole.at(type), type, {}});
    return plan;
  }
  plan.coupled = true;
  const auto derived = scene_participants(c);
  for (const YAML::Node& p : root["coupling"]["participants"]) {
    const std::string name = p.as<std::string>();
    PlannedParticipant pp{name, "", "custom", {}};
    for (const auto& d : derived)
      if (d.name == name) pp = d;
    if (name == "fluid") pp = {name, "fluid_solver", "fluid", {}};
    if (programs[name]) {
      if (programs[name]["executable"]) pp.executable = programs[name]["executable"].as<std::string>();
      for (const auto& a : programs[name]["args"]) pp.args.push_back(a.as<std::string>());
    }
    if (pp.executable.empty())
      c.fail(p,
             "participant '" + name +
                 "' is neither a body nor a known role, so its program "
                 "is unknown",
             "add participants: {" + name + ": {executable: PROGRAM}}");
    plan.participants.push_back(pp);
  }
  // The scene's needs must be covered: a contact interface needs a contact participant.
  for (const auto& d : derived) {
    bool covered = false;
    for (const auto& p : plan.participants) covered = covered || p.name == d.name;
    if (!covered)
      c.fail(root["coupling"]["participants"],
             "the scene needs participant '" + d.name + "' (" + d.role + ") but the coupling does not list it",
             "add '" + d.name + "' to coupling.participants");
  }
  return plan;
}

}  // namespace asperity::orchestrator

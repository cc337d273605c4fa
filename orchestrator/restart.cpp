#include "orchestrator/restart.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "coupling_lib/binding/restart_files.hpp"
#include "fem/state_file.hpp"

namespace asperity::orchestrator {
namespace fs = std::filesystem;

RestartPoint find_restart(const std::string& run_dir, const std::vector<std::string>& participants) {
  RestartPoint r;
  r.checkpoint_dir = fs::absolute(run_dir + "/checkpoint").lexically_normal().string();
  if (!fs::is_directory(r.checkpoint_dir))
    throw UserError("--restart-from " + run_dir +
                    ": no checkpoint/ directory there (a coupled run writes one "
                    "every output.checkpoint_every windows and after its last)");
  std::set<double> common;
  for (size_t k = 0; k < participants.size(); ++k) {
    std::set<double> times;
    for (bool previous : {false, true}) {
      const std::string path = coupling::state_path(r.checkpoint_dir, participants[k], previous);
      if (fs::exists(path)) times.insert(StateFile::read(path).scalar("t"));
    }
    if (times.empty())
      throw UserError("--restart-from " + run_dir + ": no state of participant '" + participants[k] + "' in " +
                      r.checkpoint_dir +
                      " (the solvers and the contact broker write restart states; a program swapped in "
                      "for one may not)");
    if (k == 0) {
      common = times;
    } else {
      std::set<double> both;
      for (double t : common)
        for (double u : times)
          if (coupling::same_time(t, u)) both.insert(t);
      common = both;
    }
  }
  if (common.empty())
    throw UserError("--restart-from " + run_dir + ": the participants' states are of different times (" +
                    join(participants) + "); the run stopped while they wrote them twice in a row");
  r.t = *common.rbegin();
  return r;
}

namespace {
// Scalars that are numbers or expressions of the parameters are stored evaluated (a parameter
// changed is a material changed); others as text.
nlohmann::json yaml_to_json(const cfg::CaseFile& c, const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (auto it : n) j[it.first.as<std::string>()] = yaml_to_json(c, it.second);
    return j;
  }
  if (n.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const YAML::Node& x : n) j.push_back(yaml_to_json(c, x));
    return j;
  }
  if (!n.IsScalar()) return nlohmann::json();
  try {
    return nlohmann::json(c.number(n));
  } catch (const UserError&) {
    return nlohmann::json(n.as<std::string>());
  }
}

void differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                 std::vector<std::string>& out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items())
      differences(v, b.contains(k) ? b[k] : nlohmann::json(), path.empty() ? k : path + "." + k, out);
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) differences(nlohmann::json(), v, path.empty() ? k : path + "." + k, out);
    return;
  }
  if (a != b) out.push_back(path + ": " + (a.is_null() ? "(none)" : a.dump()) + " -> " + (b.is_null() ? "(none)" : b.dump()));
}
}  // namespace

nlohmann::json scene_fingerprint(const cfg::CaseFile& c) {
  const YAML::Node& root = c.root();
  nlohmann::json f;
  f["case"] = root["name"] ? root["name"].as<std::string>() : std::string();
  f["time_mode"] = root["time"]["mode"].as<std::string>();
  for (const YAML::Node& b : root["bodies"]) {
    nlohmann::json body = {{"type", b["type"].as<std::string>()}};
    for (const char* k : {"material", "fluid"})
      if (b[k]) body[k] = yaml_to_json(c, b[k]);
    f["bodies"][b["name"].as<std::string>()] = body;
  }
  for (const YAML::Node& in : root["interfaces"])
    f["interfaces"][in["name"].as<std::string>()] = {{"type", in["type"].as<std::string>()},
                                                     {"between", yaml_to_json(c, in["between"])}};
  if (root["coupling"])
    for (const YAML::Node& d : root["coupling"]["data"]) {
      nlohmann::json data = yaml_to_json(c, d);
      data.erase("name");
      f["data"][d["name"].as<std::string>()] = data;
    }
  return f;
}

std::vector<std::string> fingerprint_differences(const nlohmann::json& before, const nlohmann::json& now) {
  std::vector<std::string> out;
  differences(before, now, "", out);
  return out;
}

void check_restart_scene(const std::string& run_dir, const cfg::CaseFile& c) {
  const std::string path = run_dir + "/checkpoint/scene.json";
  if (!fs::exists(path)) return;  // a run from before fingerprints: nothing to compare
  nlohmann::json before;
  try {
    std::ifstream(path) >> before;
  } catch (const nlohmann::json::exception& e) {
    throw UserError("--restart-from " + run_dir + ": " + path + " is damaged (" + e.what() + ")");
  }
  const std::vector<std::string> diff = fingerprint_differences(before, scene_fingerprint(c));
  if (diff.empty()) return;
  std::string list;
  for (size_t k = 0; k < diff.size() && k < 8; ++k) list += "\n  " + diff[k];
  if (diff.size() > 8) list += "\n  ... and " + std::to_string(diff.size() - 8) + " more";
  throw UserError("--restart-from " + run_dir + ": its state belongs to another scene; what differs (before -> now):" +
                  list + "\n  hint: restart a run of this case (grids, meshes, loads, tolerances and the step may "
                  "change; bodies, materials, interfaces and coupling data may not)");
}

}  // namespace asperity::orchestrator

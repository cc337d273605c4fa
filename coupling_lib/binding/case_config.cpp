#include "coupling_lib/binding/case_config.hpp"

#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

CouplingConfig coupling_config_from_case(const cfg::CaseFile& c) {
  const YAML::Node n = c.root()["coupling"];
  if (!n) c.fail(c.root(), "the case has no 'coupling:' section", "coupled participants need one");
  CouplingConfig k;
  for (const auto& p : n["participants"]) k.participants.push_back(p.as<std::string>());
  k.scheme = scheme_from_string(n["scheme"].as<std::string>());
  if (n["first"]) k.first = n["first"].as<std::string>();
  if (n["controller"]) k.controller = n["controller"].as<std::string>();
  k.window_size = n["window"].as<double>();
  if (n["start"]) k.start_time = n["start"].as<double>();
  k.end_time = n["end"] ? n["end"].as<double>() : c.root()["time"]["end"].as<double>();
  if (n["start"] && !(k.start_time < k.end_time))  // at the key that says it (a restart sets it)
    c.fail(n["start"],
           "coupling.start = " + std::to_string(k.start_time) + " is not before the end time " +
               std::to_string(k.end_time),
           "a run continued from t = start needs a later end (time.end or coupling.end)");
  k.min_iterations = n["min_iterations"].as<int>();
  k.max_iterations = n["max_iterations"].as<int>();
  k.allow_unconverged = n["allow_unconverged"].as<bool>();
  k.divergence_factor = n["divergence_factor"].as<double>();
  k.cutback_on_divergence = n["cutback_on_divergence"].as<bool>();
  k.cutback_on_max_iterations = n["cutback_on_max_iterations"].as<bool>();
  k.max_cutbacks = n["max_cutbacks"].as<int>();
  k.iterate_backtracks = n["iterate_backtracks"].as<int>();
  k.extrapolation = n["extrapolation"].as<int>();
  k.peer_timeout_s = n["peer_timeout"].as<double>();
  for (const auto& m : n["meshes"])
    k.meshes.push_back({m["name"].as<std::string>(), m["owner"].as<std::string>(), m["dim"].as<int>(),
                        m["interface"] ? m["interface"].as<std::string>() : ""});
  for (const auto& d : n["data"]) {
    DataConfig dc{d["name"].as<std::string>(),
                  d["mesh"].as<std::string>(),
                  d["components"].as<int>(),
                  d["from"].as<std::string>(),
                  {}};
    for (const auto& r : d["to"]) dc.readers.push_back(r.as<std::string>());
    if (d["quantity"]) dc.quantity = d["quantity"].as<std::string>();
    k.data.push_back(dc);
  }
  for (const auto& m : n["convergence"]) {
    MeasureConfig mc{m["data"].as<std::string>(), std::nullopt, std::nullopt};
    if (m["relative"]) mc.relative = m["relative"].as<double>();
    if (m["absolute"]) mc.absolute = m["absolute"].as<double>();
    k.convergence.push_back(mc);
  }
  const YAML::Node a = n["acceleration"];
  std::string type = a["type"].as<std::string>();
  using K = AccelerationConfig::Kind;
  k.acceleration.kind = type == "none"       ? K::none
                        : type == "constant" ? K::constant
                        : type == "aitken"   ? K::aitken
                        : type == "iqn-imvj" ? K::iqn_imvj
                                             : K::iqn_ils;
  k.acceleration.initial_relaxation = a["initial_relaxation"].as<double>();
  k.acceleration.reuse = a["reuse"].as<int>();
  k.acceleration.filter = a["filter"].as<double>();
  k.acceleration.max_columns = a["max_columns"].as<int>();
  k.acceleration.drop_reused_above = a["drop_reused_above"].as<double>();
  for (const auto& d : a["data"]) k.acceleration.data.push_back(d.as<std::string>());
  k.acceleration.scaling =
      a["scaling"].as<std::string>() == "none" ? AccelerationConfig::Scaling::none : AccelerationConfig::Scaling::value;
  k.acceleration.on_topology_change = a["on_topology_change"].as<std::string>() == "drop_all"
                                          ? AccelerationConfig::TopologyChange::drop_all
                                          : AccelerationConfig::TopologyChange::drop_spanning;
  try {
    k.validate();
  } catch (const CouplingError& e) {
    c.fail(n, e.what());
  }
  for (size_t i = 0; i < k.meshes.size(); ++i) {
    if (k.meshes[i].interface.empty()) continue;
    bool found = false;
    for (const auto& in : c.root()["interfaces"])
      found = found || in["name"].as<std::string>() == k.meshes[i].interface;
    if (!found)
      c.fail(n["meshes"][i]["interface"],
             "coupling mesh '" + k.meshes[i].name + "' names interface '" + k.meshes[i].interface +
                 "', which the case does not define",
             "define it under 'interfaces:'");
  }
  return k;
}

}  // namespace asperity::coupling

#include "coupling_lib/core/config.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "base/text.hpp"
#include "coupling_lib/core/errors.hpp"

namespace asperity::coupling {

const char* to_string(SchemeKind k) {
  switch (k) {
    case SchemeKind::serial_explicit:
      return "serial-explicit";
    case SchemeKind::parallel_explicit:
      return "parallel-explicit";
    case SchemeKind::serial_implicit:
      return "serial-implicit";
    case SchemeKind::parallel_implicit:
      return "parallel-implicit";
  }
  return "?";
}

SchemeKind scheme_from_string(const std::string& s) {
  for (SchemeKind k : {SchemeKind::serial_explicit, SchemeKind::parallel_explicit, SchemeKind::serial_implicit,
                       SchemeKind::parallel_implicit})
    if (s == to_string(k)) return k;
  if (s == "multi") return SchemeKind::parallel_implicit;
  throw CouplingError(
      "unknown coupling scheme '" + s + "'" +
      did_you_mean(s, {"serial-explicit", "parallel-explicit", "serial-implicit", "parallel-implicit", "multi"}));
}

const std::string& CouplingConfig::controller_name() const {
  if (serial()) {
    for (const auto& p : participants)
      if (p != first) return p;
  }
  return controller.empty() ? participants.back() : controller;
}

const DataConfig& CouplingConfig::data_config(const std::string& name) const {
  for (const auto& d : data)
    if (d.name == name) return d;
  std::vector<std::string> names;
  for (const auto& d : data) names.push_back(d.name);
  throw CouplingError("no coupling data named '" + name + "'" + did_you_mean(name, names) + " (data: " + join(names) +
                      ")");
}

const MeshConfig& CouplingConfig::mesh_config(const std::string& name) const {
  for (const auto& m : meshes)
    if (m.name == name) return m;
  std::vector<std::string> names;
  for (const auto& m : meshes) names.push_back(m.name);
  throw CouplingError("no coupling mesh named '" + name + "'" + did_you_mean(name, names) + " (meshes: " + join(names) +
                      ")");
}

void CouplingConfig::validate() const {
  auto fail = [](const std::string& m) { throw CouplingError("coupling configuration: " + m); };
  std::set<std::string> names(participants.begin(), participants.end());
  if (participants.size() < 2) fail("needs at least two participants");
  if (names.size() != participants.size()) fail("participant names must be unique");
  auto known = [&](const std::string& p, const std::string& what) {
    if (!names.count(p))
      fail(what + " '" + p + "' is not a participant" + did_you_mean(p, participants) +
           " (participants: " + join(participants) + ")");
  };
  if (serial()) {
    if (participants.size() != 2)
      fail(std::string(to_string(scheme)) +
           " couples exactly two participants; use "
           "parallel-implicit (multi) for more");
    if (first.empty()) fail("a serial scheme needs 'first' (the participant that solves first)");
    known(first, "first");
  } else if (!controller.empty()) {
    known(controller, "controller");
  }
  if (!(window_size > 0)) fail("window size must be > 0");
  if (!(end_time > 0)) fail("end time must be > 0");
  if (!(start_time >= 0 && start_time < end_time))
    fail("the start time (" + std::to_string(start_time) + ") must lie in [0, end time = " + std::to_string(end_time) +
         ")");
  if (min_iterations < 1 || max_iterations < min_iterations) fail("need 1 <= min_iterations <= max_iterations");
  std::set<std::string> mesh_names, data_names;
  for (const auto& m : meshes) {
    if (!mesh_names.insert(m.name).second) fail("mesh '" + m.name + "' is defined twice");
    known(m.owner, "owner of mesh '" + m.name + "'");
  }
  if (data.empty()) fail("no coupling data: each participant must exchange something");
  for (const auto& d : data) {
    if (!data_names.insert(d.name).second) fail("data '" + d.name + "' is defined twice");
    mesh_config(d.mesh);
    known(d.writer, "writer of data '" + d.name + "'");
    if (d.readers.empty()) fail("data '" + d.name + "' has no reader");
    for (const auto& r : d.readers) known(r, "reader of data '" + d.name + "'");
    if (d.readers.size() == 1 && d.readers[0] == d.writer && !implicit())
      fail("data '" + d.name +
           "' is read only by its writer, which means something only in implicit "
           "schemes (the writer gets the accelerated value back)");
    if (d.components < 1) fail("data '" + d.name + "' needs at least one component");
  }
  for (const auto& m : convergence) {
    data_config(m.data);
    if (!m.relative && !m.absolute)
      fail("convergence measure of '" + m.data + "' needs a relative or absolute tolerance");
  }
  if (implicit() && convergence.empty()) fail("an implicit scheme needs convergence measures");
  for (const auto& d : acceleration.data) data_config(d);
  if (serial())
    for (const auto& d : acceleration.data)
      if (data_config(d).writer == first)
        fail("serial schemes accelerate data the first participant reads; '" + d + "' is written by it");
}

std::uint64_t CouplingConfig::digest() const {
  // FNV-1a over a canonical text of everything that must agree between participants.
  std::ostringstream s;
  s << to_string(scheme) << '|' << first << '|' << controller_name() << '|' << window_size << '|' << start_time << '|'
    << end_time << '|' << min_iterations << '|' << max_iterations << '|' << extrapolation << '|';
  for (const auto& p : participants) s << p << ',';
  for (const auto& m : meshes) s << m.name << ':' << m.owner << ':' << m.dim << ':' << m.interface << ',';
  for (const auto& d : data) {
    s << d.name << ':' << d.mesh << ':' << d.components << ':' << d.writer << ':' << d.quantity;
    for (const auto& r : d.readers) s << ':' << r;
    s << ',';
  }
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s.str()) h = (h ^ c) * 1099511628211ull;
  return h;
}

void check_square_size(const DataConfig& d, int n_nodes) {
  const long rows = long(n_nodes) * d.components;
  if (!d.square() || rows <= kMaxSquareRows) return;
  throw CouplingError("data '" + d.name + "' is a compliance over mesh '" + d.mesh + "' of " + std::to_string(n_nodes) +
                      " nodes: " + std::to_string(rows * rows * 8 / 1000000) + " MB, and square data takes at most " +
                      std::to_string(kMaxSquareRows / d.components) +
                      " nodes; remove the compliance data and use acceleration: {type: iqn-ils} (docs/contact.md)");
}

}  // namespace asperity::coupling

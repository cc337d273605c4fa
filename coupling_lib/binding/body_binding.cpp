#include "coupling_lib/binding/body_binding.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "base/errors.hpp"
#include "base/text.hpp"
#include "fem/interface_mesh.hpp"

namespace asperity::coupling {

std::string interface_side(const cfg::CaseFile& c, const std::string& interface, const std::string& body) {
  for (const YAML::Node& in : c.root()["interfaces"]) {
    if (in["name"].as<std::string>() != interface) continue;
    for (const auto& side : in["between"]) {
      std::string s = side.as<std::string>();
      if (s.substr(0, s.find('.')) == body) return s.substr(s.find('.') + 1);
    }
    throw UserError("body '" + body + "' is not a side of interface '" + interface + "'");
  }
  throw UserError("no interface named '" + interface + "'");
}

std::vector<BodyBinding> body_bindings(const cfg::CaseFile& c, const CouplingConfig& config, const std::string& body) {
  std::vector<BodyBinding> out;
  for (const auto& d : config.data) {
    const bool reads = std::count(d.readers.begin(), d.readers.end(), body) > 0;
    if (!reads && d.writer != body) continue;
    const auto& mc = config.mesh_config(d.mesh);
    if (mc.interface.empty())
      throw UserError("coupling mesh '" + d.mesh +
                      "' names no interface: a body participant needs "
                      "'interface:' to know which of its boundaries it is");
    out.push_back({d.name,
                   d.mesh,
                   interface_side(c, mc.interface, body),
                   quantity_from_string(d.meaning(), d.name),
                   d.components,
                   reads,
                   {}});
    if (reads && out.back().quantity == Quantity::force)
      for (const YAML::Node& in : c.root()["interfaces"])
        if (in["name"].as<std::string>() == mc.interface && in["robin_stiffness"])
          out.back().robin_stiffness = in["robin_stiffness"].as<double>();
    if (reads && d.writer == body) {  // it writes the data and reads the accelerated value back
      out.back().read = false;
      out.push_back(out.back());
      out.back().read = true;
      out.back().read_back = true;
    }
  }
  return out;
}

void set_owned_meshes(Participant& p, const cfg::CaseFile& c, const CouplingConfig& config, const std::string& body,
                      const Mesh<2>& mesh) {
  for (const auto& mc : config.meshes) {
    if (mc.owner != body) continue;
    InterfaceMesh im = interface_mesh(mesh, interface_side(c, mc.interface, body));
    std::vector<double> xy;
    for (int n : im.nodes) xy.insert(xy.end(), {mesh.nodes[size_t(n)].x(), mesh.nodes[size_t(n)].y()});
    p.set_mesh(mc.name, xy, im.segments);
  }
}

void match_nodes(std::vector<BodyBinding>& bindings, const Participant& p, const Mesh<2>& mesh,
                 const std::string& body) {
  for (auto& b : bindings) {
    if (!p.knows_mesh(b.mesh)) continue;
    const auto& im = p.mesh(b.mesh);
    auto nodes = mesh.boundary_nodes(b.boundary);
    if (im.n_nodes() != int(nodes.size()))
      throw UserError("interface mesh '" + b.mesh + "' has " + std::to_string(im.n_nodes()) + " nodes, boundary '" +
                      b.boundary + "' of '" + body + "' has " + std::to_string(nodes.size()) +
                      ": non-matching interfaces need a mapping, "
                      "which does not exist yet");
    b.to_mesh.clear();
    for (int n : nodes) {
      const auto& X = mesh.nodes[size_t(n)];
      int match = -1;
      for (int k = 0; k < im.n_nodes(); ++k)
        if (std::hypot(im.coords[size_t(2 * k)] - X.x(), im.coords[size_t(2 * k + 1)] - X.y()) < 1e-9 * (1 + X.norm()))
          match = k;
      if (match < 0)
        throw UserError("node (" + std::to_string(X.x()) + ", " + std::to_string(X.y()) + ") of '" + body +
                        "' has no counterpart on interface mesh '" + b.mesh + "' (non-matching meshes)");
      b.to_mesh.push_back(match);
    }
  }
}

namespace {
// A compliance's row-major matrix between mesh order and boundary-node order (both indices).
std::vector<double> permute_square(const BodyBinding& b, const std::vector<double>& in, bool to_mesh) {
  const size_t nc = size_t(b.components), n = nc * b.to_mesh.size();
  if (in.size() != n * n)
    throw UserError("compliance '" + b.data + "' has " + std::to_string(in.size()) + " values, the mesh needs " +
                    std::to_string(n * n) + " (" + std::to_string(n) + " squared)");
  auto at = [&](size_t k) { return nc * size_t(b.to_mesh[k / nc]) + k % nc; };
  std::vector<double> out(n * n);
  for (size_t r = 0; r < n; ++r)
    for (size_t c = 0; c < n; ++c) {
      if (to_mesh) out[at(r) * n + at(c)] = in[r * n + c];
      else out[r * n + c] = in[at(r) * n + at(c)];
    }
  return out;
}
}  // namespace

std::vector<double> read_binding(const Participant& p, const BodyBinding& b) {
  if (b.quantity == Quantity::compliance) {
    const size_t n = size_t(b.components) * b.to_mesh.size();
    std::vector<double> mesh_values(n * n);
    p.read_data(b.mesh, b.data, mesh_values);
    return permute_square(b, mesh_values, false);
  }
  const size_t nc = size_t(b.components);
  std::vector<double> mesh_values(nc * b.to_mesh.size()), mine(mesh_values.size());
  p.read_data(b.mesh, b.data, mesh_values);
  for (size_t j = 0; j < b.to_mesh.size(); ++j)
    for (size_t i = 0; i < nc; ++i) mine[nc * j + i] = mesh_values[nc * size_t(b.to_mesh[j]) + i];
  return mine;
}

void write_binding(Participant& p, const BodyBinding& b, const std::vector<double>& mine) {
  if (b.quantity == Quantity::compliance) {
    p.write_data(b.mesh, b.data, permute_square(b, mine, true));
    return;
  }
  const size_t nc = size_t(b.components);
  if (mine.size() != nc * b.to_mesh.size())
    throw UserError("data '" + b.data + "' has " + std::to_string(b.components) +
                    " components per node, "
                    "but '" +
                    std::string(to_string(b.quantity)) + "' has " +
                    std::to_string(mine.size() / std::max<size_t>(1, b.to_mesh.size())));
  std::vector<double> mesh_values(mine.size());
  for (size_t j = 0; j < b.to_mesh.size(); ++j)
    for (size_t i = 0; i < nc; ++i) mesh_values[nc * size_t(b.to_mesh[j]) + i] = mine[nc * j + i];
  p.write_data(b.mesh, b.data, mesh_values);
}

YAML::Node case_body(const cfg::CaseFile& c, const std::string& name, const std::string& type,
                     const std::string& what) {
  std::vector<std::string> names;
  for (const YAML::Node& b : c.root()["bodies"]) {
    if (b["type"].as<std::string>() != type) continue;
    names.push_back(b["name"].as<std::string>());
    if (names.back() == name) return b;
  }
  throw UserError("no " + what + " named '" + name + "'" + did_you_mean(name, names) + " (the case's " + type +
                  " bodies: " + (names.empty() ? std::string("none") : join(names)) + ")");
}

void check_quantities(const std::vector<BodyBinding>& bindings, const std::string& program,
                      const std::vector<Quantity>& reads, const std::vector<Quantity>& writes, bool can_robin) {
  for (const BodyBinding& b : bindings) {
    if (b.robin_stiffness > 0 && !can_robin)
      throw UserError(program + " reads the tied force '" + b.data + "' on '" + b.boundary +
                      "' but has no Robin springs (robin_stiffness): only a solid body has; let the solid "
                      "side read the force, or remove robin_stiffness");
    if (b.read_back) {
      const bool anchor = b.quantity == Quantity::displacement &&
                          std::any_of(bindings.begin(), bindings.end(), [&](const BodyBinding& o) {
                            return o.read && o.robin_stiffness > 0 && o.boundary == b.boundary;
                          });
      if (!anchor)
        throw UserError(program + " writes '" + b.data + "' and lists itself among its readers: reading back "
                        "its own data means only a solid's displacement on a boundary that reads a tied force "
                        "with robin_stiffness (the springs' anchor); remove it from 'to'");
      continue;
    }
    const std::vector<Quantity>& can = b.read ? reads : writes;
    if (std::find(can.begin(), can.end(), b.quantity) != can.end()) continue;
    throw UserError(program + " cannot " + (b.read ? "read '" : "write '") + to_string(b.quantity) + "' (data '" +
                    b.data + "' on '" + b.boundary + "'); it " + (b.read ? "reads " : "writes ") + names(can));
  }
}

}  // namespace asperity::coupling

#include "fem/gmsh_reader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "fem/errors.hpp"

namespace asperity {
namespace {

// Whitespace tokenizer that knows the line of every token, for error messages.
class Tokens {
 public:
  Tokens(const std::string& path) : path_(path), in_(path) {
    if (!in_)
      throw InputError(path, 0, 0, "cannot open mesh file",
                       "check the path (relative paths are relative to the case file)");
  }
  bool next(std::string& tok) {
    for (;;) {
      if (ls_ >> tok) return true;
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_;
      ls_.clear();
      ls_.str(line);
    }
  }
  std::string word(const char* what) {
    std::string t;
    if (!next(t)) fail(std::string("unexpected end of file, expected ") + what);
    return t;
  }
  long integer(const char* what) {
    std::string t = word(what);
    try {
      size_t used = 0;
      long v = std::stol(t, &used);
      if (used == t.size()) return v;
    } catch (...) {
    }
    fail("expected " + std::string(what) + " (an integer), found '" + t + "'");
  }
  double real(const char* what) {
    std::string t = word(what);
    try {
      size_t used = 0;
      double v = std::stod(t, &used);
      if (used == t.size()) return v;
    } catch (...) {
    }
    fail("expected " + std::string(what) + " (a number), found '" + t + "'");
  }
  // The rest of the current line (for quoted physical names).
  std::string rest_of_line() {
    std::string r;
    std::getline(ls_, r);
    return r;
  }
  [[noreturn]] void fail(const std::string& what, const std::string& hint = "") const {
    throw InputError(path_, line_, 0, what, hint);
  }
  void skip_section(const std::string& name) {
    std::string end = "$End" + name.substr(1), t;
    while (next(t))
      if (t == end) return;
    fail("section " + name + " is not closed by " + end);
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::istringstream ls_;
  int line_ = 0;
};

struct EntityKey {
  int dim, tag;
  bool operator==(const EntityKey& o) const { return dim == o.dim && tag == o.tag; }
};
struct EntityHash {
  size_t operator()(const EntityKey& k) const { return size_t(k.dim) * 1000003u + size_t(k.tag); }
};

}  // namespace

Mesh<2> read_gmsh(const std::string& path) {
  Tokens tk(path);
  std::unordered_map<long, std::string> physical_name[4];
  std::unordered_map<EntityKey, std::vector<long>, EntityHash> entity_physicals;
  std::unordered_map<long, int> node_index;
  Mesh<2> mesh;
  struct Line {
    std::array<long, 2> nodes;
    EntityKey entity;
  };
  std::vector<Line> lines;
  std::vector<std::pair<long, EntityKey>> points;
  std::vector<EntityKey> cell_entity;
  bool have_format = false;

  std::string t;
  while (tk.next(t)) {
    if (t == "$MeshFormat") {
      std::string version = tk.word("version");
      long binary = tk.integer("file type");
      tk.integer("data size");
      if (version.rfind("4.1", 0) != 0)
        tk.fail("mesh format version " + version + " is not supported (need 4.1)",
                "re-export with: gmsh FILE.geo -2 -format msh41 -o FILE.msh");
      if (binary != 0)
        tk.fail("binary .msh files are not supported",
                "save as ASCII (gmsh option -format msh41 with Mesh.Binary = 0)");
      tk.skip_section("$MeshFormat");
      have_format = true;
    } else if (t == "$PhysicalNames") {
      long n = tk.integer("number of physical names");
      for (long i = 0; i < n; ++i) {
        long dim = tk.integer("physical dimension");
        long tag = tk.integer("physical tag");
        std::string name = tk.rest_of_line();
        auto a = name.find('"'), b = name.rfind('"');
        if (a == std::string::npos || b == a) tk.fail("physical name must be quoted");
        if (dim < 0 || dim > 3) tk.fail("physical dimension must be 0..3");
        physical_name[dim][tag] = name.substr(a + 1, b - a - 1);
      }
      tk.skip_section("$PhysicalNames");
    } else if (t == "$Entities") {
      long counts[4];
      for (long& c : counts) c = tk.integer("entity count");
      for (int dim = 0; dim < 4; ++dim)
        for (long i = 0; i < counts[dim]; ++i) {
          long tag = tk.integer("entity tag");
          for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) tk.real("entity bounding box");
          long np = tk.integer("number of physical tags");
          auto& phys = entity_physicals[{dim, int(tag)}];
          for (long k = 0; k < np; ++k) phys.push_back(tk.integer("physical tag"));
          if (dim > 0) {
            long nb = tk.integer("number of bounding entities");
            for (long k = 0; k < nb; ++k) tk.integer("bounding entity tag");
          }
        }
      tk.skip_section("$Entities");
    } else if (t == "$Nodes") {
      long blocks = tk.integer("number of node blocks");
      tk.integer("number of nodes");
      tk.integer("min node tag");
      tk.integer("max node tag");
      for (long b = 0; b < blocks; ++b) {
        tk.integer("entity dimension");
        tk.integer("entity tag");
        long parametric = tk.integer("parametric flag");
        long n = tk.integer("nodes in block");
        if (parametric) tk.fail("parametric node coordinates are not supported", "save without Mesh.SaveParametric");
        std::vector<long> tags(static_cast<size_t>(n));
        for (long& tag : tags) tag = tk.integer("node tag");
        for (long tag : tags) {
          double x = tk.real("x"), y = tk.real("y"), z = tk.real("z");
          if (std::abs(z) > 1e-12)
            tk.fail("node " + std::to_string(tag) + " has z = " + std::to_string(z) +
                    "; asperity reads planar meshes in the x-y plane");
          node_index[tag] = mesh.n_nodes();
          mesh.nodes.emplace_back(x, y);
        }
      }
      tk.skip_section("$Nodes");
    } else if (t == "$Elements") {
      long blocks = tk.integer("number of element blocks");
      tk.integer("number of elements");
      tk.integer("min element tag");
      tk.integer("max element tag");
      for (long b = 0; b < blocks; ++b) {
        int dim = int(tk.integer("entity dimension"));
        int tag = int(tk.integer("entity tag"));
        long type = tk.integer("element type");
        long n = tk.integer("elements in block");
        int nn = type == 15 ? 1 : type == 1 ? 2 : type == 3 ? 4 : -1;
        if (nn < 0) {
          std::string kind = type == 2                               ? "triangles"
                             : type == 8 || type == 10 || type == 16 ? "second-order elements"
                                                                     : "element type " + std::to_string(type);
          tk.fail("the mesh contains " + kind + "; asperity needs first-order quadrilaterals",
                  "in Gmsh use 'Mesh.RecombineAll = 1;' (or Recombine Surface{...}) and "
                  "'Mesh.ElementOrder = 1;'");
        }
        for (long e = 0; e < n; ++e) {
          tk.integer("element tag");
          std::array<long, 4> ids{};
          for (int k = 0; k < nn; ++k) {
            ids[size_t(k)] = tk.integer("element node tag");
            if (!node_index.count(ids[size_t(k)]))
              tk.fail("element refers to unknown node " + std::to_string(ids[size_t(k)]));
          }
          if (type == 3) {
            Mesh<2>::Cell c;
            for (int k = 0; k < 4; ++k) c[size_t(k)] = node_index[ids[size_t(k)]];
            mesh.cells.push_back(c);
            cell_entity.push_back({dim, tag});
          } else if (type == 1) {
            lines.push_back({{ids[0], ids[1]}, {dim, tag}});
          } else {
            points.push_back({ids[0], {dim, tag}});
          }
        }
      }
      tk.skip_section("$Elements");
    } else if (t.size() > 1 && t[0] == '$' && t.rfind("$End", 0) != 0) {
      tk.skip_section(t);  // sections we do not need ($Periodic, $NodeData, ...)
    }
  }
  if (!have_format) tk.fail("no $MeshFormat section: this is not a Gmsh .msh file");
  if (mesh.cells.empty())
    tk.fail("the mesh has no quadrilateral cells",
            "mesh the surface with 'Recombine Surface' so that Gmsh writes quadrilaterals");

  auto group_names = [&](const EntityKey& e) {
    std::vector<std::string> names;
    auto it = entity_physicals.find(e);
    if (it == entity_physicals.end()) return names;
    for (long p : it->second) {
      auto n = physical_name[e.dim].find(p);
      names.push_back(n != physical_name[e.dim].end() ? n->second : "physical_" + std::to_string(p));
    }
    return names;
  };

  mesh.orient_cells();
  mesh.cell_subdomain.resize(mesh.cells.size());
  std::map<std::string, int> subdomain_id;
  for (size_t c = 0; c < mesh.cells.size(); ++c) {
    auto names = group_names(cell_entity[c]);
    std::string name = names.empty() ? "domain" : names.front();
    auto [it, inserted] = subdomain_id.emplace(name, int(subdomain_id.size()));
    if (inserted) mesh.subdomain_names.push_back(name);
    mesh.cell_subdomain[c] = it->second;
  }

  // Match boundary line elements to cell faces by their node pair.
  std::map<std::pair<int, int>, Mesh<2>::Facet> face_of;
  for (int c = 0; c < mesh.n_cells(); ++c)
    for (int f = 0; f < 4; ++f) {
      auto fn = mesh.facet_nodes({c, f});
      face_of[{std::min(fn[0], fn[1]), std::max(fn[0], fn[1])}] = {c, f};
    }
  for (const Line& l : lines) {
    int a = node_index[l.nodes[0]], b = node_index[l.nodes[1]];
    auto it = face_of.find({std::min(a, b), std::max(a, b)});
    for (const std::string& name : group_names(l.entity)) {
      if (it == face_of.end())
        throw InputError(path, 0, 0,
                         "boundary '" + name + "' has a line (nodes " + std::to_string(l.nodes[0]) + ", " +
                             std::to_string(l.nodes[1]) + ") that is not a face of any quadrilateral",
                         "boundary curves must be meshed together with the surface they bound");
      mesh.boundaries[name].push_back(it->second);
    }
  }
  for (const auto& [tag, entity] : points)
    for (const std::string& name : group_names(entity)) mesh.node_sets[name].push_back(node_index[tag]);
  return mesh;
}

}  // namespace asperity

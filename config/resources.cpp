#include "config/resources.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace asperity::cfg {
namespace {

int unknowns_per_node(const std::string& type) { return type == "poro" ? 5 : type == "fluid" ? 3 : 2; }

double memory_of(double unknowns, int per_node) {
  if (unknowns <= 0) return 0;
  const double row = 9.0 * per_node, fill = 16.0 * std::log2(std::max(unknowns, 2.0));
  return unknowns * (12.0 * row + 12.0 * fill + 300.0);
}

// Cells along one axis of a fluid grid: `cells` entry k, or the sum of a graded axis' segments.
double axis_cells(const YAML::Node& grid, int k) {
  if (grid["cells"]) return grid["cells"][k].as<double>();
  double n = 0;
  for (const YAML::Node& seg : grid[k == 0 ? "x" : "y"]) n += seg["cells"].as<double>();
  return n;
}

}  // namespace

std::vector<ResourceEstimate> estimate_resources(const CaseFile& c) {
  std::vector<ResourceEstimate> out;
  for (const YAML::Node& b : c.root()["bodies"]) {
    ResourceEstimate e;
    e.body = b["name"].as<std::string>();
    const std::string type = b["type"].as<std::string>();
    const int per_node = unknowns_per_node(type);
    double nodes = 0;
    if (type == "fluid" && b["grid"]) {
      const double nx = axis_cells(b["grid"], 0), ny = axis_cells(b["grid"], 1);
      e.cells = nx * ny, nodes = (nx + 1) * (ny + 1);
    } else if (b["mesh"] && b["mesh"]["cells"]) {
      const double nx = b["mesh"]["cells"][0].as<double>(), ny = b["mesh"]["cells"][1].as<double>();
      e.cells = nx * ny, nodes = (nx + 1) * (ny + 1);
    } else if (b["mesh"] && b["mesh"]["file"]) {
      std::error_code ec;
      const double size = double(std::filesystem::file_size(c.resolve_path(b["mesh"]["file"].as<std::string>()), ec));
      if (!ec) nodes = size / 60.0, e.cells = nodes;
    }
    e.unknowns = per_node * nodes;
    e.bytes = memory_of(e.unknowns, per_node);
    out.push_back(e);
  }
  return out;
}

double memory_limit_bytes() {
  if (const char* gb = std::getenv("ASPERITY_MAX_MEMORY_GB")) {
    const double v = std::atof(gb);
    if (v > 0) return v * 1e9;
  }
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  while (in >> key >> kb) {
    if (key == "MemTotal:") return 0.8 * kb * 1024.0;
    in.ignore(1 << 20, '\n');
  }
  return 8e9;  // no /proc: assume a modest machine
}

std::string human_bytes(double bytes) {
  char buf[32];
  if (bytes >= 1e9) std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  else std::snprintf(buf, sizeof buf, "%.0f MB", std::max(bytes / 1e6, 1.0));
  return buf;
}

void check_resources(const CaseFile& c) {
  const std::vector<ResourceEstimate> est = estimate_resources(c);
  double total = 0;
  const ResourceEstimate* largest = nullptr;
  for (const ResourceEstimate& e : est) {
    total += e.bytes;
    if (!largest || e.bytes > largest->bytes) largest = &e;
  }
  const double limit = memory_limit_bytes();
  if (!largest || total <= limit) return;
  std::ostringstream what;
  what << "the scene needs about " << human_bytes(total) << ", more than the " << human_bytes(limit)
       << " a run may use here (";
  for (size_t k = 0; k < est.size(); ++k)
    what << (k ? "; " : "") << est[k].body << ": " << std::llround(est[k].cells) << " cells, "
         << std::llround(est[k].unknowns) << " unknowns, ~" << human_bytes(est[k].bytes);
  what << ")";
  YAML::Node at;
  for (const YAML::Node& b : c.root()["bodies"])
    if (b["name"].as<std::string>() == largest->body)
      at = b["grid"] ? (b["grid"]["cells"] ? b["grid"]["cells"] : b["grid"])
                     : (b["mesh"]["cells"] ? b["mesh"]["cells"] : b["mesh"]);
  c.fail(at, what.str(),
         "use fewer cells, or set ASPERITY_MAX_MEMORY_GB if the estimate is too cautious for this machine");
}

}  // namespace asperity::cfg

#pragma once
// What a scene will ask of the machine, estimated from the case before any mesh is built (a
// 31623 x 31623 rectangle must be refused, not generated): cells, unknowns and memory per body,
// and the limit it must fit (issue 25, item 1).
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::cfg {

struct ResourceEstimate {
  std::string body;
  double cells = 0, unknowns = 0, bytes = 0;
};

// Generated meshes and fluid grids from their cell counts; a mesh file by its size on disk
// (about 60 bytes per node line). Memory: the sparse matrix (12 bytes per entry, 9 nodes per row
// in 2D) and a sparse direct factor of 2D nested-dissection size (~16 n log2 n entries), plus
// vectors and element data (~300 bytes per unknown).
std::vector<ResourceEstimate> estimate_resources(const CaseFile& c);

// The memory a run may take: ASPERITY_MAX_MEMORY_GB if set, else 80 % of the machine's.
double memory_limit_bytes();

// "1.2 GB", "340 MB".
std::string human_bytes(double bytes);

// Fails (at the largest body's cell count) when the scene cannot fit memory_limit_bytes().
void check_resources(const CaseFile& c);

}  // namespace asperity::cfg

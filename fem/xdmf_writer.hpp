#pragma once
// Time series of mesh fields in HDF5 with an XDMF index that ParaView opens. Each step is flushed
// as soon as it is written, so a run that fails later leaves every finished step readable; a
// step is written under /writing and moved to /step_N when complete, and the XDMF lists only
// complete steps.
// A step whose fields carry a nodal `displacement` is shown on its deformed geometry (reference
// + displacement, written with the step): ParaView needs no Warp filter, and warping by the
// displacement field would deform it twice.
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/mesh.hpp"

namespace asperity {

struct OutputField {
  enum class Center { node, cell };
  std::string name;
  Center center = Center::node;
  int components = 1;          // 1 (scalar), 3 (vector; 2D vectors are padded with z = 0),
                               // 9 (tensor, row-major 3 x 3)
  std::vector<double> values;  // entity-major
};

class XdmfWriter {
 public:
  // Writes the mesh (reference configuration) at construction. `h5_path` and `xdmf_path` should be
  // in the same folder: the XDMF refers to the HDF5 file by its name.
  XdmfWriter(const std::string& h5_path, const std::string& xdmf_path, const Mesh<2>& mesh,
             const std::string& grid_name);
  // Line segments (e.g. a contact interface): `segments` holds the two node indices of each.
  XdmfWriter(const std::string& h5_path, const std::string& xdmf_path, const std::vector<Eigen::Vector2d>& nodes,
             const std::vector<std::array<int, 2>>& segments, const std::string& grid_name);
  ~XdmfWriter();
  XdmfWriter(const XdmfWriter&) = delete;
  XdmfWriter& operator=(const XdmfWriter&) = delete;

  void write_step(double time, const std::vector<OutputField>& fields);
  int steps_written() const { return steps_; }

 private:
  void open(const std::string& h5_path, const std::string& xdmf_path, const std::vector<Eigen::Vector2d>& nodes,
            const std::vector<int>& topology);
  void write_dataset(const std::string& path, const std::vector<double>& v, int rows, int cols);
  long h5_file_ = -1;  // hid_t
  std::FILE* xdmf_ = nullptr;
  long footer_offset_ = 0;
  std::string h5_name_, grid_name_, topology_type_;
  int nodes_per_cell_;
  std::vector<double> reference_;  // node coordinates, xyz
  int n_nodes_ = 0, n_cells_ = 0, steps_ = 0;
};

}  // namespace asperity

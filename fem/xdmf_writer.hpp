#pragma once
// Time series of mesh fields in HDF5 with an XDMF index that ParaView opens. Each step is flushed
// as soon as it is written, so a run that fails later leaves every finished step readable.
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
  ~XdmfWriter();
  XdmfWriter(const XdmfWriter&) = delete;
  XdmfWriter& operator=(const XdmfWriter&) = delete;

  void write_step(double time, const std::vector<OutputField>& fields);
  int steps_written() const { return steps_; }

 private:
  void write_dataset(const std::string& path, const std::vector<double>& v, int rows, int cols);
  long h5_file_ = -1;  // hid_t
  std::FILE* xdmf_ = nullptr;
  long footer_offset_ = 0;
  std::string h5_name_, grid_name_;
  int n_nodes_, n_cells_, steps_ = 0;
};

}  // namespace asperity

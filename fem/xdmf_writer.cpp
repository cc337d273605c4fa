#include "fem/xdmf_writer.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdarg>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "fem/errors.hpp"

namespace asperity {
namespace {
const char* kFooter = "    </Grid>\n  </Domain>\n</Xdmf>\n";

void check(herr_t status, const std::string& what) {
  if (status < 0) throw UserError("HDF5 output failed: " + what);
}

// printf into a string of whatever length it takes (long body or pair names).
std::string format(const char* f, ...) {
  va_list args, again;
  va_start(args, f);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, f, args);
  va_end(args);
  std::string s(size_t(std::max(n, 0)) + 1, '\0');
  std::vsnprintf(s.data(), s.size(), f, again);
  va_end(again);
  s.resize(size_t(std::max(n, 0)));
  return s;
}
}  // namespace

XdmfWriter::XdmfWriter(const std::string& h5_path, const std::string& xdmf_path, const Mesh<2>& mesh,
                       const std::string& grid_name)
    : grid_name_(grid_name), topology_type_("Quadrilateral"), nodes_per_cell_(4) {
  std::vector<int> topo;
  topo.reserve(mesh.cells.size() * 4);
  for (const auto& c : mesh.cells) topo.insert(topo.end(), c.begin(), c.end());
  open(h5_path, xdmf_path, mesh.nodes, topo);
}

XdmfWriter::XdmfWriter(const std::string& h5_path, const std::string& xdmf_path, const std::vector<Eigen::Vector2d>& nodes,
                       const std::vector<std::array<int, 2>>& segments, const std::string& grid_name)
    : grid_name_(grid_name), topology_type_("Polyline"), nodes_per_cell_(2) {
  std::vector<int> topo;
  topo.reserve(segments.size() * 2);
  for (const auto& s : segments) topo.insert(topo.end(), s.begin(), s.end());
  open(h5_path, xdmf_path, nodes, topo);
}

void XdmfWriter::open(const std::string& h5_path, const std::string& xdmf_path, const std::vector<Eigen::Vector2d>& nodes,
                      const std::vector<int>& topology) {
  n_nodes_ = int(nodes.size());
  n_cells_ = int(topology.size()) / nodes_per_cell_;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us
  // Made under another name and renamed once its superblock and mesh are on disk: a process
  // killed in between leaves no file without an HDF5 signature under the name the XDMF reads
  // (caught by orchestrator_kill_trials, a SIGKILL 0.8 s into a run).
  const std::string partial = h5_path + ".part";
  h5_file_ = H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (h5_file_ < 0) throw UserError("cannot create '" + h5_path + "': check that the folder exists and is writable");
  h5_name_ = h5_path.substr(h5_path.find_last_of('/') + 1);
  reference_.reserve(size_t(n_nodes_) * 3);
  for (const auto& p : nodes) reference_.insert(reference_.end(), {p.x(), p.y(), 0.0});
  write_dataset("/mesh/geometry", reference_, n_nodes_, 3);
  {
    hsize_t dims[2] = {hsize_t(n_cells_), hsize_t(nodes_per_cell_)};
    hid_t space = H5Screate_simple(2, dims, nullptr);
    hid_t set = H5Dcreate2(h5_file_, "/mesh/topology", H5T_NATIVE_INT, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(H5Dwrite(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, topology.data()), "mesh topology");
    H5Dclose(set);
    H5Sclose(space);
  }
  H5Fflush(h5_file_, H5F_SCOPE_GLOBAL);
  if (std::rename(partial.c_str(), h5_path.c_str()) != 0)
    throw UserError("cannot rename '" + partial + "' to '" + h5_path + "': " + std::strerror(errno));

  xdmf_ = std::fopen(xdmf_path.c_str(), "w");
  if (!xdmf_) throw UserError("cannot create '" + xdmf_path + "'");
  std::fprintf(xdmf_,
               "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
               "    <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
               grid_name_.c_str());
  footer_offset_ = std::ftell(xdmf_);
  std::fputs(kFooter, xdmf_);
  std::fflush(xdmf_);
}

XdmfWriter::~XdmfWriter() {
  if (xdmf_) std::fclose(xdmf_);
  if (h5_file_ >= 0) H5Fclose(h5_file_);
}

void XdmfWriter::write_dataset(const std::string& path, const std::vector<double>& v, int rows, int cols) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hsize_t dims[2] = {hsize_t(rows), hsize_t(cols)};
  hid_t space = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
  hid_t set = H5Dcreate2(h5_file_, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw UserError("HDF5 output failed: cannot create " + path);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), path);
  H5Dclose(set);
  H5Sclose(space);
  H5Pclose(lcpl);
}

void XdmfWriter::write_step(double time, const std::vector<OutputField>& fields) {
  char group[64];
  std::snprintf(group, sizeof group, "/step_%06d", steps_);
  // The step's datasets go under /writing first and move to their name when all are written:
  // a process killed in the middle leaves no step_N that cannot be read.
  const std::string staging = std::string("/writing") + group;
  std::string geometry = "/mesh/geometry";
  for (const OutputField& f : fields)
    if (f.name == "displacement" && f.center == OutputField::Center::node && f.components == 3 &&
        f.values.size() == reference_.size()) {
      std::vector<double> x(reference_);
      for (size_t i = 0; i < x.size(); ++i) x[i] += f.values[i];
      geometry = std::string(group) + "/geometry";
      write_dataset(staging + "/geometry", x, n_nodes_, 3);
    }
  std::string block = format(
                "      <Grid Name=\"%s_%06d\" GridType=\"Uniform\">\n"
                "        <Time Value=\"%.17g\"/>\n"
                "        <Topology TopologyType=\"%s\" NumberOfElements=\"%d\"%s>\n"
                "          <DataItem Dimensions=\"%d %d\" NumberType=\"Int\" Format=\"HDF\">"
                "%s:/mesh/topology</DataItem>\n        </Topology>\n"
                "        <Geometry GeometryType=\"XYZ\">\n"
                "          <DataItem Dimensions=\"%d 3\" NumberType=\"Float\" Precision=\"8\" "
                "Format=\"HDF\">%s:%s</DataItem>\n        </Geometry>\n",
                grid_name_.c_str(), steps_, time, topology_type_.c_str(), n_cells_,
                nodes_per_cell_ == 2 ? " NodesPerElement=\"2\"" : "", n_cells_, nodes_per_cell_, h5_name_.c_str(),
                n_nodes_, h5_name_.c_str(), geometry.c_str());
  for (const OutputField& f : fields) {
    int rows = f.center == OutputField::Center::node ? n_nodes_ : n_cells_;
    if (f.values.size() != size_t(rows) * size_t(f.components))
      throw std::logic_error("XdmfWriter: field " + f.name + " has the wrong size");
    std::string path = std::string(group) + "/" + f.name;
    write_dataset(staging + "/" + f.name, f.values, rows, f.components);
    const char* type = f.components == 1 ? "Scalar" : f.components == 3 ? "Vector" : "Tensor";
    std::string dims =
        f.components == 1 ? std::to_string(rows) : std::to_string(rows) + " " + std::to_string(f.components);
    block += format("        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"%s\">\n"
                  "          <DataItem Dimensions=\"%s\" NumberType=\"Float\" Precision=\"8\" "
                  "Format=\"HDF\">%s:%s</DataItem>\n        </Attribute>\n",
                  f.name.c_str(), type, f.center == OutputField::Center::node ? "Node" : "Cell", dims.c_str(),
                  h5_name_.c_str(), path.c_str());
  }
  block += "      </Grid>\n";
  check(H5Lmove(h5_file_, staging.c_str(), h5_file_, group, H5P_DEFAULT, H5P_DEFAULT), std::string("moving ") + group);
  H5Fflush(h5_file_, H5F_SCOPE_GLOBAL);
  // Append the step before the footer, then rewrite the footer: the file is valid XML after
  // every step.
  std::fseek(xdmf_, footer_offset_, SEEK_SET);
  std::fputs(block.c_str(), xdmf_);
  footer_offset_ = std::ftell(xdmf_);
  std::fputs(kFooter, xdmf_);
  std::fflush(xdmf_);
  ++steps_;
}

}  // namespace asperity

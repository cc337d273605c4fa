#pragma once
// The unknowns of the fluid on its current cut: the active cells and nodes, which cells are
// aggregated into a neighbour (their hosts), the dof map with the box sides' velocity constraints
// and a pressure pin per closed fluid region, the assembler's cell and face patches, and the
// ghost-penalty weight of every grid face.
#include <memory>
#include <vector>

#include "fem/assembler.hpp"
#include "fem/dof_map.hpp"
#include "fluid_solver/cut_geometry.hpp"
#include "fluid_solver/fluid_setup.hpp"
#include "fluid_solver/step_retention.hpp"

namespace asperity::fluid {

class CutTopology {
 public:
  struct ConstraintRef {
    int side, node, component, id;  // side -1: a pinned pressure; <= -2: a zero tangential velocity
  };

  CutTopology(const FluidSetup& setup, const cut::CutMesh& cut) : setup_(setup), cut_(cut) {}

  // After a cut: a new dof map and pattern if the active cells or the hosts changed (true), else
  // only the ghost faces.
  bool update(StepRetention& retention);
  bool built() const { return dofs_ != nullptr; }
  int rebuilds() const { return rebuilds_; }

  int host(int c) const { return host_.empty() ? c : host_[size_t(c)]; }
  const std::vector<int>& hosts() const { return host_; }
  const std::vector<char>& active_nodes() const { return active_node_; }
  const std::vector<char>& active_cells() const { return active_cell_; }
  int patch_of_cell(int c) const { return patch_of_cell_[size_t(c)]; }
  int patch_of_face(int f) const { return patch_of_face_[size_t(f)]; }  // -1: no face terms
  double ghost_weight(int f) const { return ghost_weight_[size_t(f)]; }
  std::vector<char> ghost_pattern() const;  // which faces carry a ghost penalty
  const std::vector<ConstraintRef>& constraints() const { return constraints_; }
  int pressure_pin() const { return pressure_pin_; }  // constraint id, or -1 (an outflow everywhere)
  DofMap& dofs() { return *dofs_; }
  const DofMap& dofs() const { return *dofs_; }
  Assembler& assembler() { return *assembler_; }
  const Assembler& assembler() const { return *assembler_; }

 private:
  std::vector<int> host_cells(const StepRetention& retention) const;
  void constrain_sides(const std::vector<char>& active_node);
  void pin_closed_regions();
  std::vector<std::vector<int>> patches();
  void set_ghost_faces(StepRetention& retention);

  const FluidSetup& setup_;
  const cut::CutMesh& cut_;
  std::unique_ptr<DofMap> dofs_;
  std::unique_ptr<Assembler> assembler_;
  std::vector<int> patch_of_cell_, patch_of_face_;  // assembler patch index, -1 if inactive
  std::vector<double> ghost_weight_;
  std::vector<ConstraintRef> constraints_;
  int pressure_pin_ = -1;
  std::vector<char> active_node_, active_cell_;
  std::vector<int> host_;
  int rebuilds_ = 0;
};

// Which box side a condition names: 0 left, 1 right, 2 bottom, 3 top.
int side_index(const std::string& side);

}  // namespace asperity::fluid

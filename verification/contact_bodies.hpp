#pragma once
// The sides of a contact pair in the monolithic reference (contact_monolithic.cpp): a solid
// (solid_solver's SolidField) or a poroelastic layer (poro_solver's PoroField), seen through what
// the monolithic Newton needs: its residual and tangent in its own unknowns, how a nodal force on
// its contact surface enters the residual, how its surface positions (and a layer's pore
// pressure) depend on its unknowns, and, for a layer, the no-outflow flags of its closed facets.
#include <petscmat.h>

#include <array>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "config/case_file.hpp"

namespace asperity::contact {

// (unknown, weight) pairs: a row or column of a body's system and its coefficient.
using Terms = std::vector<std::pair<int, double>>;

class ContactBody {
 public:
  virtual ~ContactBody() = default;
  virtual void initialize(double t0) = 0;
  virtual void begin_step(double t) = 0;
  virtual void accept_step() = 0;
  // Contact forces, 2 per surface node (interface order), acting at the step's end.
  virtual void set_forces(const std::vector<double>& forces) = 0;
  virtual void set_closed(const std::vector<double>&) {}  // a layer: 1 on closed nodes
  virtual void assemble() = 0;                             // residual and tangent
  virtual std::span<const double> residual() const = 0;
  virtual Mat jacobian() const = 0;
  virtual void update(std::span<const double> delta) = 0;
  virtual int n_free() const = 0;
  virtual std::vector<double> positions() const = 0;  // 2 per surface node
  virtual bool has_pressure() const { return false; }
  virtual std::vector<double> pressures() const { return {}; }  // a layer's, 1 per surface node
  // The rows a unit nodal force (surface node, component) enters, with d(residual)/d(force).
  virtual Terms force_rows(int node, int component) const = 0;
  // The columns the position component (or a layer's pore pressure) of a surface node depends on.
  virtual Terms position_cols(int node, int component) const = 0;
  virtual Terms pressure_cols(int) const { return {}; }
  const std::vector<int>& nodes() const { return nodes_; }  // surface nodes, interface order
  const std::vector<std::array<int, 2>>& segments() const { return segments_; }

 protected:
  std::vector<int> nodes_;
  std::vector<std::array<int, 2>> segments_;
};

// The case's body `name` (a solid or a poro layer) with contact surface `boundary`.
std::unique_ptr<ContactBody> make_contact_body(const cfg::CaseFile& c, const std::string& name,
                                               const std::string& boundary);

}  // namespace asperity::contact

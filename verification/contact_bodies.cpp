#include "verification/contact_bodies.hpp"

#include "fem/errors.hpp"
#include "poro_solver/poro_case.hpp"
#include "poro_solver/poro_field.hpp"
#include "solid_solver/solid_case.hpp"
#include "solid_solver/solid_field.hpp"

namespace asperity::contact {
namespace {

// The surface in the order of the fields' interface vectors (mesh.boundary_nodes, which is also
// interface_mesh's node order, so its segments index it directly).
template <class Field>
void take_surface(const Field& f, const std::string& boundary, std::vector<int>& nodes,
                  std::vector<std::array<int, 2>>& segments) {
  const InterfaceMesh im = f.interface_mesh(boundary);
  nodes = f.mesh().boundary_nodes(boundary);
  if (im.nodes != nodes) throw SolverError("the interface mesh of '" + boundary + "' is not in boundary order");
  segments = im.segments;
}

// What both fields offer alike: stepping, the Newton's pieces, and the rows and columns of the
// surface's dofs (free_terms, load_rows).
template <class Field, class Setup>
class FieldBody : public ContactBody {
 public:
  FieldBody(Setup setup, const std::string& boundary) : field_(std::move(setup)), boundary_(boundary) {
    take_surface(field_, boundary_, nodes_, segments_);
  }
  void initialize(double t0) override { field_.initialize(t0); }
  void begin_step(double t) override { field_.begin_step(t); }
  void accept_step() override { field_.accept_step(); }
  void assemble() override { field_.assemble(true); }
  std::span<const double> residual() const override { return field_.residual(); }
  Mat jacobian() const override { return field_.jacobian(); }
  void update(std::span<const double> delta) override { field_.update(delta, 1.0); }
  int n_free() const override { return field_.n_free_dofs(); }
  Terms force_rows(int node, int component) const override { return field_.load_rows(nodes_[size_t(node)], component); }
  Terms position_cols(int node, int component) const override {
    return field_.free_terms(nodes_[size_t(node)], component);
  }

 protected:
  Field field_;
  std::string boundary_;
};

class SolidBody final : public FieldBody<solid::SolidField, solid::SolidSetup> {
 public:
  using FieldBody::FieldBody;
  void set_forces(const std::vector<double>& f) override { field_.set_interface_forces(boundary_, f); }
  std::vector<double> positions() const override { return field_.interface_positions(boundary_); }
};

class PoroBody final : public FieldBody<poro::PoroField, poro::PoroSetup> {
 public:
  using FieldBody::FieldBody;
  void set_forces(const std::vector<double>& f) override {
    field_.set_interface_forces(boundary_, "contact", poro::PoroField::Phase::skeleton, f);
  }
  void set_closed(const std::vector<double>& flags) override { field_.set_contact_flags(boundary_, flags); }
  std::vector<double> positions() const override {
    std::vector<double> x;
    for (int n : nodes_) {
      const Eigen::Vector2d p = field_.mesh().nodes[size_t(n)] + field_.nodal_displacement(n);
      x.insert(x.end(), {p.x(), p.y()});
    }
    return x;
  }
  bool has_pressure() const override { return true; }
  std::vector<double> pressures() const override {
    std::vector<double> p;
    for (int n : nodes_) p.push_back(field_.nodal_pressure(n));
    return p;
  }
  Terms pressure_cols(int node) const override { return field_.free_terms(nodes_[size_t(node)], 4); }
};

}  // namespace

std::unique_ptr<ContactBody> make_contact_body(const cfg::CaseFile& c, const std::string& name,
                                               const std::string& boundary) {
  for (const YAML::Node& b : c.root()["bodies"]) {
    if (b["name"].as<std::string>() != name) continue;
    const std::string type = b["type"].as<std::string>();
    if (type == "solid") return std::make_unique<SolidBody>(solid::solid_setup_from_case(c, b), boundary);
    if (type == "poro") return std::make_unique<PoroBody>(poro::poro_setup_from_case(c, b), boundary);
    throw UserError("body '" + name + "' is a " + type + " body: the monolithic contact reference takes solids and poro layers");
  }
  throw UserError("no body '" + name + "'");
}

}  // namespace asperity::contact

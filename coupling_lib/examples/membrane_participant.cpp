// A membrane patch of the linear toy chain (coupling_lib/examples/membranes.hpp) as a participant
// process named patchK. Case parameters: patch_count, interface_nodes. The report's "extra" holds
// the final interface displacements and the monolithic solution they should match.
#include "coupling_lib/examples/example_main.hpp"
#include "coupling_lib/examples/membranes.hpp"
#include "fem/structured_mesh.hpp"
#include "fem/xdmf_writer.hpp"

using namespace asperity;
using namespace asperity::coupling;

int main(int argc, char** argv) {
  return examples::run_example(
      argc, argv, "membrane_participant", [](const cfg::CaseFile& c, Participant& p, nlohmann::json& extra) {
        const int patches = int(c.parameters().at("patch_count"));
        const int m = int(c.parameters().at("interface_nodes"));
        if (p.name().rfind("patch", 0) != 0)
          throw UserError("membrane participants are named patch0..patch" + std::to_string(patches - 1));
        const int k = std::stoi(p.name().substr(5));
        auto chain = toy::default_chain(patches, m);
        // Fields for ParaView: the patch grid, placed after the patches to its left.
        const toy::PatchSpec& s = chain[size_t(k)];
        double x0 = 0;
        for (int i = 0; i < k; ++i) x0 += chain[size_t(i)].nx;
        Mesh<2> grid = make_structured_quad_mesh(rectangle({x0, 0}, {double(s.nx), double(m - 1)}, s.nx, m - 1));
        std::unique_ptr<XdmfWriter> out;
        if (std::string dir = examples::results_dir(); !dir.empty())
          out = std::make_unique<XdmfWriter>(dir + "/" + p.name() + ".h5", dir + "/" + p.name() + ".xdmf", grid,
                                             p.name());
        auto write = [&](const toy::MembranePatch& patch, double t) {
          if (!out) return;
          OutputField u{"displacement", OutputField::Center::node, 1, {}};
          for (int j = 0; j < m; ++j)  // grid nodes are j * (nx + 1) + i; patch dofs i * m + j
            for (int i = 0; i <= s.nx; ++i) u.values.push_back(patch.displacement()[i * m + j]);
          out->write_step(t, {u});
        };
        toy::PatchResult r = toy::run_membrane_participant(k, chain, p, write);
        extra["dofs"] = (s.nx + 1) * m;  // the patch's nodal displacements
        auto exact =
            toy::monolithic_interfaces(chain, c.root()["coupling"]["end"] ? c.root()["coupling"]["end"].as<double>()
                                                                          : c.root()["time"]["end"].as<double>());
        for (const auto& [i, d] : r.interfaces) {
          std::vector<double> v(d.data(), d.data() + d.size()),
              e(exact[size_t(i)].data(), exact[size_t(i)].data() + d.size());
          extra["interface_" + std::to_string(i)] = v;
          extra["monolithic_" + std::to_string(i)] = e;
          extra["rel_error_" + std::to_string(i)] = (d - exact[size_t(i)]).norm() / exact[size_t(i)].norm();
        }
      });
}

// A membrane patch of the linear toy chain (coupling_lib/examples/membranes.hpp) as a participant
// process named patchK. Case parameters: patch_count, interface_nodes. The report's "extra" holds
// the final interface displacements and the monolithic solution they should match.
#include "coupling_lib/examples/example_main.hpp"
#include "coupling_lib/examples/membranes.hpp"

using namespace asperity;
using namespace asperity::coupling;

int main(int argc, char** argv) {
  return examples::run_example(
      argc, argv, "membrane_participant",
      [](const cfg::CaseFile& c, Participant& p, nlohmann::json& extra) {
        const int patches = int(c.parameters().at("patch_count"));
        const int m = int(c.parameters().at("interface_nodes"));
        if (p.name().rfind("patch", 0) != 0)
          throw UserError("membrane participants are named patch0..patch" + std::to_string(patches - 1));
        const int k = std::stoi(p.name().substr(5));
        auto chain = toy::default_chain(patches, m);
        toy::PatchResult r = toy::run_membrane_participant(k, chain, p);
        auto exact = toy::monolithic_interfaces(chain, c.root()["coupling"]["end"]
                                                           ? c.root()["coupling"]["end"].as<double>()
                                                           : c.root()["time"]["end"].as<double>());
        for (const auto& [i, d] : r.interfaces) {
          std::vector<double> v(d.data(), d.data() + d.size()), e(exact[size_t(i)].data(),
                                                                   exact[size_t(i)].data() + d.size());
          extra["interface_" + std::to_string(i)] = v;
          extra["monolithic_" + std::to_string(i)] = e;
          extra["rel_error_" + std::to_string(i)] = (d - exact[size_t(i)]).norm() / exact[size_t(i)].norm();
        }
      });
}

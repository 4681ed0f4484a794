#include "sim/module_factory.hpp"

#include "ibm/body_case_table.hpp"
#include "ibm/immersed_bodies.hpp"

namespace thermosed {

std::vector<std::unique_ptr<SimulationModule>> buildModules(const CaseSpec& spec, const LatticeSetup& setup) {
  std::vector<std::unique_ptr<SimulationModule>> modules;
  // [[body]] tables -> one ImmersedBodies module (none: nothing is built, nothing is paid).
  if (const auto* bodies = spec.extensions.find<ibm::BodyList>(); bodies && !bodies->bodies.empty())
    modules.push_back(std::make_unique<ibm::ImmersedBodies>(bodies->bodies, setup.lattice));
  return modules;
}

}  // namespace thermosed

#include "sim/module_factory.hpp"

namespace thermosed {

std::vector<std::unique_ptr<SimulationModule>> buildModules(const CaseSpec& spec, const LatticeSetup& setup) {
  std::vector<std::unique_ptr<SimulationModule>> modules;
  (void)spec;
  (void)setup;
  return modules;
}

}  // namespace thermosed

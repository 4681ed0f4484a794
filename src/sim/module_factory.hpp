#pragma once
// The modules a case asks for ([[body]] tables -> immersed bodies, later particles).
#include <memory>
#include <vector>

#include "io/case_spec.hpp"
#include "io/units.hpp"
#include "sim/module.hpp"

namespace thermosed {

std::vector<std::unique_ptr<SimulationModule>> buildModules(const CaseSpec& spec, const LatticeSetup& setup);

}  // namespace thermosed

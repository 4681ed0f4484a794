#pragma once
// Splits [[body]] specs into what the Simulation owns (a BodyInit per body in its
// BodyState) and what the immersed-boundary module keeps (the numerics, by id). The
// [[body]] feature (coupling/features.cpp) and makeIbmScene both build through here.
#include <vector>

#include "ibm/body_spec.hpp"
#include "lattice/lattice_config.hpp"
#include "sim/body_state.hpp"

namespace thermosed::ibm {

// Adds every spec to `state` (ids in spec order, after the ids already there) and returns
// the module's view of them. Resolves what depends on the lattice: the default reference
// velocity (the inlet's) and heat_flux_dimensionless (q = value alpha / D). Throws
// std::runtime_error on an impossible spec or a thermal body on a lattice without heat.
std::vector<ImmersedBody> addImmersedBodies(std::vector<BodySpec> specs, const LatticeConfig& config,
                                            BodyState& state);

}  // namespace thermosed::ibm

#pragma once
// Edits of a running case's particles that apply between two steps (the window's live
// edits, through Run::post): each particle's thermal condition (Dirichlet temperature or
// Neumann flux, and switching between them) and the contact constants. The new values are
// built by the same feature code that builds a simulation from a case (coupling/features),
// so they are in lattice units exactly as a fresh run would have them.
#include <string>

#include "input/case_spec.hpp"
#include "input/units.hpp"
#include "sim/simulation.hpp"

namespace thermosed {

// Whether an edit of `dotted_key` is one of those: particles.thermal, .temperature,
// .heat_flux, .heat_flux_dimensionless (also of a [[particle]] or a generator), contact.*.
bool isLiveParticleKey(const std::string& dotted_key);

// Why going from case `now` to `next` cannot be applied live ("" when it can): a particle
// switched to or from thermal = "none" (the lattice has a heat-source field only when a body
// exchanges heat), or a different particle count.
std::string particleRebuildReason(const CaseSpec& now, const CaseSpec& next);

// Sets, in `sim` (between two steps), the thermal condition, surface temperature and heat flux
// of every free particle, and the contact law and sub-stepping, to those `spec` builds. A
// particle added by a click takes the values of the case's first particle, as it was copied
// from it. The immersed boundary lays a body out anew when its condition changes.
void applyParticleEdit(Simulation& sim, const CaseSpec& spec, const LatticeSetup& setup);

// A live change of the thermal lattice (Pr, Ra, tau_g, ...) changes what a flux given as
// heat_flux_dimensionless (q = value alpha / D, ibm/immersed_body_setup.cpp) or in physical
// units is in lattice units. Sets every body's lattice heat flux, fixed or free, to what
// `spec` and `setup` build now (matched by id; a clicked particle takes the case's first).
void refreshHeatFluxes(Simulation& sim, const CaseSpec& spec, const LatticeSetup& setup);

}  // namespace thermosed

#pragma once
// Whole-field diagnostics of the lattice, lattice units.
#include <map>
#include <string>

#include "lattice/fields.hpp"
#include "lattice/lattice_config.hpp"

namespace thermosed {

struct DiagnosticScales {
  double length = 1.0;             // L for Nusselt numbers [nodes]
  double temperature_difference = 1.0;
  double alpha = 0.0;              // thermal diffusivity [lattice]
};

// Inward normal gradient at a half-way wall held at t_wall, from the first two nodes
// (t0 at 1/2, t1 at 3/2 from the wall): the quadratic through the three, second order.
inline double wallNormalGradient(double t_wall, double t0, double t1) { return (9.0 * t0 - t1 - 8.0 * t_wall) / 3.0; }

// max_speed, max_mach, mass, kinetic_energy; with heat also mean_temperature and, for
// every side held at a fixed temperature, nusselt_<side> = mean wall-normal gradient x L / dT
// (second-order one-sided gradient through the half-way wall).
void addFieldDiagnostics(const MacroFields& m, const LatticeConfig& cfg, const DiagnosticScales& scales,
                         std::map<std::string, double>& out);

}  // namespace thermosed

#pragma once
// Small lattice set-ups shared by several tests (lattice units).
#include "lattice/lattice_config.hpp"

namespace thermosed::testing_boxes {

// A periodic thermal box, tau_f = tau_g = 0.8.
inline LatticeConfig periodicThermalBox(int nx, int ny) {
  LatticeConfig cfg;
  cfg.nx = nx;
  cfg.ny = ny;
  cfg.tau_f = 0.8;
  cfg.thermal = true;
  cfg.tau_g = 0.8;
  cfg.boundaries.setPeriodicAll();
  return cfg;
}

}  // namespace thermosed::testing_boxes

#pragma once
// A made-up but plausible snapshot (convection cells, warm plumes, orbiting particles
// with trails) for render benchmarks, demos and tests. No VTK.
#include "sim/snapshot.hpp"

namespace thermosed {

// nx x ny nodes with temperature, velocity and vorticity; `particles` discs with
// trajectories of `trail` points; `phase` moves everything along (one turn = 2 pi).
Snapshot syntheticSnapshot(int nx, int ny, int particles, int trail, double phase = 0.0, long step = 0);

}  // namespace thermosed

// Google Benchmark: DemIntegrator::advance with one sub-step (two contact evaluations, each
// a cell-list search plus the contact forces, and the Verlet update) for 50, 504 and 5000
// discs on a jittered square lattice at ~50% area fraction. The time per disc (items/s)
// should stay flat: the contact step is O(N).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "particles/dem_integrator.hpp"

using namespace thermosed::particles;

namespace {

void BM_DemContactStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double R = 8.0, spacing = 2.0 * R * 1.25;  // area fraction pi R^2 / spacing^2 = 0.5
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  DiscArrays discs;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 * R, 0.3 * R), speed(-0.01, 0.01);
  for (int k = 0; k < n; ++k)
    discs.addUniformDisc(k, R, 1.01, {(k % per_row + 0.5) * spacing + jitter(rng), (k / per_row + 0.5) * spacing + jitter(rng)},
                         {speed(rng), speed(rng)});
  const DemDomain domain = closedBox({0.0, 0.0}, {per_row * spacing, per_row * spacing});
  ContactLaw law;
  law.spring_dashpot.normal_stiffness = 20.0;
  DemIntegrator dem(law, domain);
  FrozenLoads loads;
  loads.gravity = {0.0, -1e-4};
  // Every iteration starts from the same packing (the copy is O(N) and cheap next to the
  // step), so that the discs do not settle into a pile over the iterations.
  const DiscArrays initial = discs;
  for (auto _ : state) {
    discs.position = initial.position;
    discs.velocity = initial.velocity;
    discs.angular_velocity = initial.angular_velocity;
    benchmark::DoNotOptimize(dem.advance(discs.view(), loads, 1.0, 1));
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_DemContactStep)->Arg(50)->Arg(504)->Arg(5000);

}  // namespace

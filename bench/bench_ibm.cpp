// Google Benchmark: one immersed-boundary step (module work only) and the full step with and
// without a D = 40 cylinder on 1000 x 400 (issue #3 speed target: ratio <= 1.15; the ratio
// itself is printed by `thermosed bench ibm`, src/ibm/ibm_bench.cpp).
#include <benchmark/benchmark.h>

#include <memory>

#include "ibm/immersed_bodies.hpp"
#include "lattice/lattice.hpp"

using namespace thermosed;
using namespace thermosed::ibm;

namespace {

LatticeConfig config(bool thermal) {
  LatticeConfig cfg;
  cfg.nx = 1000;
  cfg.ny = 400;
  cfg.tau_f = 0.56;
  cfg.thermal = thermal;
  cfg.tau_g = 0.6;
  cfg.boundaries.flowAt(Side::Left) = {FlowBoundaryKind::VelocityInlet, Eigen::Vector2d(0.05, 0.0), false};
  cfg.boundaries.flowAt(Side::Right).kind = FlowBoundaryKind::Outflow;
  return cfg;
}

BodySpec cylinder(bool thermal) {
  BodySpec b;
  b.position = {200.0, 199.5};
  b.diameter = 40.0;
  b.thermal = thermal ? ThermalCondition::Dirichlet : ThermalCondition::None;
  return b;
}

void BM_StepWithoutBody(benchmark::State& state) {
  auto lat = Lattice::create(config(state.range(0)));
  lat->initialize([](int, int) { return NodeMoments{1.0, 0.05, 0.0, 0.0}; });
  for (auto _ : state) lat->advance(1);
  state.SetItemsProcessed(state.iterations() * 400000);
}

// The lattice with one immersed cylinder, set up as the time loop does (module.hpp).
struct CylinderScene {
  LatticeConfig cfg;
  ImmersedBodies ibm;
  std::unique_ptr<Lattice> lat;
  explicit CylinderScene(bool thermal) : cfg(config(thermal)), ibm({cylinder(thermal)}, cfg) {
    ibm.requireFields(cfg);
    lat = Lattice::create(cfg);
    lat->initialize([](int, int) { return NodeMoments{1.0, 0.05, 0.0, 0.0}; });
  }
};

void BM_StepWithCylinder(benchmark::State& state) {
  CylinderScene scene(state.range(0));
  for (auto _ : state) {
    scene.ibm.beforeCollision(*scene.lat);
    scene.lat->advance(1);
    scene.ibm.afterStep(*scene.lat);
  }
  state.SetItemsProcessed(state.iterations() * 400000);
}

void BM_ImmersedBoundaryOnly(benchmark::State& state) {
  CylinderScene scene(state.range(0));
  for (auto _ : state) {
    scene.ibm.beforeCollision(*scene.lat);
    scene.ibm.afterStep(*scene.lat);
  }
}

}  // namespace

BENCHMARK(BM_StepWithoutBody)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StepWithCylinder)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImmersedBoundaryOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

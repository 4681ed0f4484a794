#include "bench/ibm_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "ibm/ibm_scene.hpp"
#include "lattice/lattice.hpp"
#include "util/json.hpp"

namespace thermosed::ibm {

namespace {

using Clock = std::chrono::steady_clock;

LatticeConfig benchConfig(bool thermal, int nx, int ny) {
  LatticeConfig cfg;
  cfg.nx = nx;
  cfg.ny = ny;
  cfg.tau_f = 0.56;  // Re = 40 with U = 0.05 and D = 40
  cfg.thermal = thermal;
  cfg.tau_g = 0.6;
  auto& b = cfg.boundaries;
  b.flowAt(Side::Left) = {FlowBoundaryKind::VelocityInlet, Eigen::Vector2d(0.05, 0.0), false};
  b.flowAt(Side::Right).kind = FlowBoundaryKind::Outflow;
  b.flowAt(Side::Bottom) = {FlowBoundaryKind::Wall, Eigen::Vector2d(0.05, 0.0), false};
  b.flowAt(Side::Top) = {FlowBoundaryKind::Wall, Eigen::Vector2d(0.05, 0.0), false};
  b.thermalAt(Side::Left) = {ThermalBoundaryKind::FixedTemperature, 0.0, 0.0};
  return cfg;
}

// Time per step of one batch of 10 steps.
template <class Step>
double batchSeconds(Step&& step) {
  const auto t0 = Clock::now();
  for (int i = 0; i < 10; ++i) step();
  return std::chrono::duration<double>(Clock::now() - t0).count() / 10.0;
}

}  // namespace

IbmBenchFigure measureIbmStep(bool thermal, double seconds, int nx, int ny, double diameter) {
  IbmBenchFigure fig;
  fig.thermal = thermal;
  auto init = [](int, int) {
    NodeMoments m;
    m.ux = 0.05;
    return m;
  };
  // Without the body the lattice has no force or heat-source field at all.
  auto bare = Lattice::create(benchConfig(thermal, nx, ny));
  bare->initialize(init);
  LatticeConfig cfg = benchConfig(thermal, nx, ny);
  BodySpec body;
  body.name = "cylinder";
  body.position = {0.2 * nx, 0.5 * (ny - 1)};
  body.diameter = diameter;
  body.thermal = thermal ? ThermalCondition::Dirichlet : ThermalCondition::None;
  body.reference_velocity = 0.05;
  // The step the run takes (Simulation::step), its module part timed by name.
  IbmScene scene = makeIbmScene(cfg, {body}, init);
  const std::string module_name = scene.bodies->name();
  double module_s = 0.0;
  auto plain = [&] { bare->advance(1); };
  auto with = [&] {
    PhaseTimes t;
    scene.sim->step(&t);
    module_s += t.seconds(module_name);
  };
  // Alternate short batches of both so that a load change on a shared machine hits both alike.
  double best_plain = 1e300, best_with = 1e300, best_module = 1e300;
  const auto start = Clock::now();
  int rounds = 0;
  do {
    best_plain = std::min(best_plain, batchSeconds(plain));
    module_s = 0.0;
    best_with = std::min(best_with, batchSeconds(with));
    best_module = std::min(best_module, module_s / 10.0);
    ++rounds;
  } while (rounds < 3 || std::chrono::duration<double>(Clock::now() - start).count() < seconds);
  fig.step_ms_without = 1e3 * best_plain;
  fig.step_ms_with = 1e3 * best_with;
  fig.ibm_ms = 1e3 * best_module;
  fig.ratio = fig.step_ms_with / fig.step_ms_without;
  return fig;
}

int benchIbm(bool json, double seconds) {
  const IbmBenchFigure a = measureIbmStep(false, seconds), b = measureIbmStep(true, seconds);
  if (json) {
    Json out = Json::object();
    out["benchmark"] = "ibm";
    out["lattice"] = Json(Json::Array{Json(1000), Json(400)});
    out["diameter"] = 40;
    out["limit"] = 1.15;
    Json cases = Json::array();
    for (const IbmBenchFigure* f : {&a, &b}) {
      Json c = Json::object();
      c["thermal"] = f->thermal;
      c["step_ms_without"] = f->step_ms_without;
      c["step_ms_with"] = f->step_ms_with;
      c["ibm_ms"] = f->ibm_ms;
      c["ratio"] = f->ratio;
      cases.push_back(c);
    }
    out["cases"] = cases;
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("immersed boundary cost: one cylinder D = 40 on 1000 x 400 (limit: ratio <= 1.15)\n");
    std::printf("%-8s %14s %14s %12s %8s\n", "case", "without [ms]", "with [ms]", "ibm [ms]", "ratio");
    for (const IbmBenchFigure* f : {&a, &b})
      std::printf("%-8s %14.3f %14.3f %12.4f %8.3f\n", f->thermal ? "thermal" : "flow", f->step_ms_without,
                  f->step_ms_with, f->ibm_ms, f->ratio);
  }
  return 0;
}

}  // namespace thermosed::ibm

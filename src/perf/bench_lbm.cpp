// `thermosed bench lbm`: MLUPS of the fused lattice kernels against the memory roofline
// measured in the same run (machines are shared: only same-run ratios mean anything).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands.hpp"
#include "io/json.hpp"
#include "lattice/lattice.hpp"
#include "perf/stream_triad.hpp"

namespace thermosed {

namespace {

struct KernelFigure {
  std::string kernel, precision;
  int threads;
  double mlups, bandwidth_gbs, roofline_gbs, roofline_fraction;
};

// Best MLUPS over repeated timed batches of steps (after a warm-up).
double timeKernel(Lattice& lat, double seconds) {
  lat.advance(4);
  const long nodes = static_cast<long>(lat.nx()) * lat.ny();
  double best = 0.0;
  const auto start = std::chrono::steady_clock::now();
  int batches = 0;
  do {
    const int steps = 10;
    const auto t0 = std::chrono::steady_clock::now();
    lat.advance(steps);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, static_cast<double>(nodes) * steps / dt / 1e6);
    ++batches;
  } while (batches < 3 || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds);
  return best;
}

}  // namespace

int benchCommand(const BenchOptions& options) {
  if (options.what != "lbm") {
    std::cerr << "bench: unknown benchmark '" << options.what << "' (known: lbm)\n";
    return 2;
  }
  const int nx = options.nx > 0 ? options.nx : 2048, ny = options.ny > 0 ? options.ny : 2048;
  const int max_threads = omp_get_max_threads();
  std::vector<int> thread_counts{1};
  if (max_threads > 1) thread_counts.push_back(max_threads);

  std::vector<KernelFigure> figures;
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    const double roofline = measureTriadBandwidth(threads, options.seconds * 0.5);
    for (bool thermal : {false, true}) {
      for (Precision prec : {Precision::Double, Precision::Float}) {
        LatticeConfig cfg;
        cfg.nx = nx;
        cfg.ny = ny;
        cfg.precision = prec;
        cfg.tau_f = 0.8;
        for (auto& fb : cfg.boundaries.flow) fb.kind = FlowBoundaryKind::Periodic;
        for (auto& tb : cfg.boundaries.thermal) tb.kind = ThermalBoundaryKind::Periodic;
        if (thermal) {
          // A real thermal case: heat lattice plus the Boussinesq coupling.
          cfg.thermal = true;
          cfg.tau_g = 0.9;
          cfg.buoyancy = Eigen::Vector2d(0.0, 1e-5);
        }
        auto lat = Lattice::create(cfg);
        lat->initialize([&](int x, int y) {
          NodeMoments m;
          m.ux = 0.01 * std::sin(0.01 * y);
          m.uy = 0.01 * std::cos(0.01 * x);
          m.T = 0.1 * std::sin(0.02 * x);
          return m;
        });
        const double mlups = timeKernel(*lat, options.seconds);
        const double gbs = mlups * 1e6 * lat->bytesPerNodeUpdate() / 1e9;
        figures.push_back({thermal ? "flow+temperature" : "flow", prec == Precision::Double ? "double" : "float",
                           threads, mlups, gbs, roofline, gbs / roofline});
      }
    }
  }
  omp_set_num_threads(max_threads);

  if (options.json) {
    Json arr = Json::array();
    for (const auto& f : figures) {
      Json o = Json::object();
      o["kernel"] = f.kernel;
      o["precision"] = f.precision;
      o["threads"] = f.threads;
      o["nx"] = nx;
      o["ny"] = ny;
      o["mlups"] = f.mlups;
      o["bandwidth_gbs"] = f.bandwidth_gbs;
      o["roofline_gbs"] = f.roofline_gbs;
      o["roofline_mlups"] = f.mlups / f.roofline_fraction;
      o["roofline_fraction"] = f.roofline_fraction;
      arr.push_back(o);
    }
    std::cout << arr.dump() << "\n";
  } else {
    std::printf("lattice %d x %d, periodic; roofline = STREAM triad bandwidth measured now\n", nx, ny);
    std::printf("%-17s %-7s %7s %9s %9s %9s %9s\n", "kernel", "prec", "threads", "MLUPS", "GB/s", "roof GB/s", "fraction");
    for (const auto& f : figures)
      std::printf("%-17s %-7s %7d %9.1f %9.1f %9.1f %8.0f%%\n", f.kernel.c_str(), f.precision.c_str(), f.threads,
                  f.mlups, f.bandwidth_gbs, f.roofline_gbs, 100.0 * f.roofline_fraction);
  }
  return 0;
}

}  // namespace thermosed

// `thermosed bench lbm|render|ibm|particles|accuracy`: the project's benchmarks, each reporting ratios
// against a reference measured in the same run (roofline, or the same step without
// the feature), because the machines are shared and noisy.
#include <iostream>

#include "bench/accuracy_bench.hpp"
#include "bench/bench_command.hpp"
#include "bench/ibm_bench.hpp"
#include "bench/particle_bench.hpp"
#include "bench/bench_lbm.hpp"
#ifdef THERMOSED_WITH_RENDER
#include "bench/bench_slowdown.hpp"
#include "bench/render_bench.hpp"
#endif
#ifdef THERMOSED_WITH_GUI
#include "bench/gui_bench.hpp"
#endif

namespace thermosed {

int benchCommand(const BenchOptions& options) {
  if (options.what == "lbm") return benchLbm(options);
  if (options.what == "ibm") return ibm::benchIbm(options.json, options.seconds);
  if (options.what == "accuracy") return benchAccuracy(options);
  if (options.what == "particles") return benchParticles(options.json, options.seconds);
#ifdef THERMOSED_WITH_RENDER
  if (options.what == "render") return benchRender(options.json);
  if (options.what == "slowdown") {
    SlowdownOptions s;
    s.case_path = options.case_path;
    if (options.nx > 0) s.nx = options.nx, s.ny = options.ny;
    s.every = options.every;
    s.team_toggle_steps = options.team_toggle;
    s.json = options.json;
    return benchSlowdown(s);
  }
#endif
#ifdef THERMOSED_WITH_GUI
  if (options.what == "gui") {
    GuiBenchOptions g;
    g.case_path = options.case_path;
    if (options.nx > 0) g.nx = options.nx, g.ny = options.ny;
    g.seconds = options.seconds > 1.0 ? options.seconds : g.seconds;
    g.json = options.json;
    g.window_sim_threads = options.window_threads;
    g.max_fps = options.max_fps;
    g.redraw_hz = options.redraw_hz;
    return benchGui(g);
  }
#endif
  std::cerr << "bench: unknown benchmark '" << options.what << "' (known: lbm, ibm, particles, accuracy"
#ifdef THERMOSED_WITH_RENDER
            << ", render, slowdown"
#endif
            << ")\n";
  return 2;
}

}  // namespace thermosed

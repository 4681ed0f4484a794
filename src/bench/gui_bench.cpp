#include "bench/gui_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "coupling/features.hpp"
#include "coupling/simulation_from_case.hpp"
#include "gui/gui_app.hpp"
#include "input/case_file.hpp"
#include "sim/run.hpp"
#include "util/json.hpp"

namespace thermosed {

namespace {

// Steps per second of the bare run: no snapshots, no window, every thread stepping.
double headlessStepsPerSecond(const CaseSpec& spec, const LatticeSetup& setup, double seconds) {
  auto sim = buildSimulation(spec, setup);
  Run run(*sim);
  run.advanceTo(20);  // first touch of the arrays
  const auto t0 = std::chrono::steady_clock::now();
  long steps = 0;
  double wall = 0;
  while (wall < seconds) {
    run.advanceTo(sim->stepsDone() + 10);
    steps += 10;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return steps / wall;
}

}  // namespace

int benchGui(const GuiBenchOptions& o) {
  CaseSpec spec;
  LatticeSetup setup;
  try {
    spec = loadCase(o.case_path,
                    {"domain.nx=" + std::to_string(o.nx), "domain.ny=" + std::to_string(o.ny), "run.steady_tolerance=0"},
                    caseSchema());
    setup = convertUnits(spec);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "thermosed: %s\n", e.what());
    return 2;
  }
  // ABBA: the machine's drifting speed cancels from the ratio.
  double headless[2] = {0, 0};
  WindowRunFigures window[2];
  try {
    headless[0] = headlessStepsPerSecond(spec, setup, o.seconds);
    window[0] = measureWindowRun(spec, setup, o.seconds, o.redraw_hz);
    window[1] = measureWindowRun(spec, setup, o.seconds, o.redraw_hz);
    headless[1] = headlessStepsPerSecond(spec, setup, o.seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermosed: bench gui: %s\n", e.what());
    return 1;
  }
  const double h = 0.5 * (headless[0] + headless[1]);
  const double w = 0.5 * (window[0].steps_per_s + window[1].steps_per_s);
  const double views = 0.5 * (window[0].snapshots_per_s + window[1].snapshots_per_s);
  const double ratio = w / h;
  if (o.json) {
    Json j = Json::object();
    j["case"] = o.case_path;
    j["nx"] = o.nx;
    j["ny"] = o.ny;
    j["headless_steps_per_s"] = h;
    j["window_steps_per_s"] = w;
    j["ratio"] = ratio;
    j["view_updates_per_s"] = views;
    j["window_frames_per_s"] = 0.5 * (window[0].frames_per_s + window[1].frames_per_s);
    j["draw_ms"] = window[1].draw_ms;
    j["longest_frame_ms"] = std::max(window[0].longest_frame_ms, window[1].longest_frame_ms);
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("bench gui: %s at %dx%d, %.1f s per block (headless, window, window, headless)\n",
                o.case_path.c_str(), o.nx, o.ny, o.seconds);
    std::printf("  headless          %8.1f %8.1f steps/s\n", headless[0], headless[1]);
    std::printf("  window open       %8.1f %8.1f steps/s   view %.1f, %.1f updates/s   window %.0f, %.0f fps   draw %.1f ms\n",
                window[0].steps_per_s, window[1].steps_per_s, window[0].snapshots_per_s, window[1].snapshots_per_s,
                window[0].frames_per_s, window[1].frames_per_s, window[1].draw_ms);
    std::printf("  ratio window/headless %.3f (target >= 0.75), view updated %.1f times a second (>= 10)\n", ratio,
                views);
    std::printf("  longest window frame %.1f ms (target <= 50 ms; its pacing wait of at most 16.7 ms included)\n",
                std::max(window[0].longest_frame_ms, window[1].longest_frame_ms));
  }
  return 0;
}

}  // namespace thermosed

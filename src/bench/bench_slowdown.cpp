// The rendering slowdown measured inside one process. Separate runs with and without
// frames, minutes apart, differed here by up to 2x in their plain speed (the machine's
// other tenants), which buries a 15% effect. So one simulation alternates timed blocks
// with frames (A) and without (B) in ABBA groups, which cancels a linear drift of the
// machine's speed within each group, and the slowdown is sum(A) / sum(B).
//
// The run is the one `run --frames` builds (CaseRun: the same simulation, steps, writers
// and renderer); a plain block switches its output step off. A frame block publishes a
// snapshot every `every` steps, as `run --frames` would, and ends only when its last frame
// is drawn and written: no picture work spills into a plain block. The frames are real PNG
// files, written to a temporary folder that is removed afterwards.
#include "bench/bench_slowdown.hpp"

#ifdef THERMOSED_WITH_RENDER

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "coupling/features.hpp"
#include "input/case_file.hpp"
#include "input/units.hpp"
#include "render/render_service.hpp"
#include "runner/case_run.hpp"
#include "util/core_share.hpp"
#include "util/json.hpp"

namespace thermosed {

int benchSlowdown(const SlowdownOptions& o) {
  namespace fs = std::filesystem;
  using clock = std::chrono::steady_clock;
  std::string tmpl = (fs::temp_directory_path() / "thermosed-slowdown-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    std::perror("bench slowdown: temporary folder");
    return 1;
  }
  const fs::path work(tmpl);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{work};

  try {
    // Fields are written only at the end and no steady stop, so both block kinds run the
    // same steps but the frames.
    const std::vector<std::string> sets = {"domain.nx=" + std::to_string(o.nx), "domain.ny=" + std::to_string(o.ny),
                                           "run.steady_tolerance=0", "output.every=0"};
    const CaseSpec spec = loadCase(o.case_path, sets, caseSchema());
    const LatticeSetup setup = convertUnits(spec);
    OutputOptions output;
    output.out_dir = (work / "out").string();
    output.frames_dir = (work / "frames").string();
    output.frame_every = o.every;
    output.quiet = true;
    CaseRun case_run(spec, setup, output);
    Run& run = case_run.run();
    CoreShare& cores = case_run.cores();
    RenderService& render = *case_run.renderer();

    // Steps on the full team, by block kind: in frame blocks they should cost what they cost
    // in plain ones. A difference means picture work overlapped steps that had both cores.
    // Measured from one probe call to the next (the probe runs last, after every step).
    double full_step_s[2] = {0, 0};
    long full_steps[2] = {0, 0};
    bool frames_on = true, was_full_team = false;
    clock::time_point last_probe{};
    run.addStep("bench_probe", 1, [&](Run& r) {
      const auto now = clock::now();
      if (was_full_team && last_probe != clock::time_point{}) {
        full_step_s[frames_on] += std::chrono::duration<double>(now - last_probe).count();
        ++full_steps[frames_on];
      }
      if (frames_on && o.team_toggle_steps > 0) {
        const long phase = r.simulation().stepsDone() % o.every;  // 0 where a frame would be published
        if (phase == 0) cores.acquire();
        if (phase == std::min(o.team_toggle_steps, o.every - 1)) cores.release();
      }
      cores.applyToSimulationThread();
      was_full_team = cores.simulationThreads() == cores.totalThreads();
      last_probe = clock::now();
      return StepOutcome{};
    }, /*timed=*/false);
    auto block = [&](bool frames, int steps) {
      frames_on = frames;
      // Team-toggle blocks stand in for frames without drawing any.
      run.setEnabled("output_schedule", frames && o.team_toggle_steps == 0);
      last_probe = {};
      const auto t0 = clock::now();
      run.advanceTo(run.simulation().stepsDone() + steps);
      if (frames) render.waitUntilIdle();
      return std::chrono::duration<double>(clock::now() - t0).count();
    };
    // Warm-up: shader compilation, first-touch pages, the flow's start-up transient.
    block(true, std::max(o.every, o.block_steps / 2));
    block(false, std::max(o.every, o.block_steps / 2));
    const RenderStats before = render.stats();
    run.resetTimes();
    full_step_s[0] = full_step_s[1] = 0, full_steps[0] = full_steps[1] = 0;

    double with = 0, without = 0;
    std::vector<double> group_ratios;
    for (int g = 0; g < o.groups; ++g) {
      const double a1 = block(true, o.block_steps);
      const double b1 = block(false, o.block_steps);
      const double b2 = block(false, o.block_steps);
      const double a2 = block(true, o.block_steps);
      with += a1 + a2;
      without += b1 + b2;
      group_ratios.push_back((a1 + a2) / (b1 + b2));
      if (!o.json)
        std::printf("  group %d: with frames %.3f + %.3f s, without %.3f + %.3f s, ratio %.3f\n", g + 1, a1, a2, b1,
                    b2, group_ratios.back());
    }
    const RenderStats after = render.stats();
    render.finish();
    if (!after.error.empty()) {
      std::fprintf(stderr, "bench slowdown: %s\n", after.error.c_str());
      return 1;
    }
    std::vector<double> sorted = group_ratios;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                            : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
    const double ratio = with / without;
    const long frames = after.rendered - before.rendered, dropped = after.dropped - before.dropped;
    const long steps = 2L * o.groups * o.block_steps;
    const long snapshots = after.published - before.published;
    const double snapshot_ms = snapshots ? 1e3 * run.times().seconds("snapshot") / snapshots : 0.0;
    auto mean_ms = [&](int k) { return full_steps[k] ? 1e3 * full_step_s[k] / full_steps[k] : 0.0; };
    const double full_step_excess = mean_ms(0) > 0 ? mean_ms(1) / mean_ms(0) - 1.0 : 0.0;
    if (o.json) {
      Json j = Json::object();
      j["bench"] = "slowdown";
      j["case"] = spec.name;
      j["nx"] = o.nx;
      j["ny"] = o.ny;
      j["every"] = o.every;
      j["width"] = render.width();
      j["height"] = render.height();
      j["views"] = static_cast<long>(spec.render.views.size());
      j["steps_each"] = steps;
      j["with_s"] = with;
      j["without_s"] = without;
      j["slowdown"] = ratio;
      j["median_group_slowdown"] = median;
      j["min_group"] = sorted.front();
      j["max_group"] = sorted.back();
      j["frames"] = frames;
      j["dropped"] = dropped;
      j["draw_ms"] = after.mean_ms_per_frame;
      j["encode_ms"] = after.mean_encode_ms;
      j["snapshot_ms"] = snapshot_ms;
      j["full_team_step_ms"] = Json(Json::Array{Json(mean_ms(0)), Json(mean_ms(1))});
      j["threads"] = cores.totalThreads();
      std::printf("%s\n", j.dump().c_str());
    } else {
      if (o.team_toggle_steps > 0)
        std::printf("team-toggle cost: %s %dx%d, %d of every %d steps on one OpenMP thread fewer, no frames, %d OpenMP "
                    "threads\n",
                    spec.name.c_str(), o.nx, o.ny, o.team_toggle_steps, o.every, cores.totalThreads());
      else
        std::printf("rendering slowdown: %s %dx%d, a %dx%d frame (%zu views) every %d steps, %d OpenMP threads\n",
                    spec.name.c_str(), o.nx, o.ny, render.width(), render.height(), spec.render.views.size(), o.every,
                    cores.totalThreads());
      std::printf("  %ld steps each way in %d ABBA groups of %d-step blocks\n", steps, o.groups, o.block_steps);
      std::printf(
          "  with frames     %.3f s  (%ld frames, %ld dropped; %.1f ms to draw, %.1f to encode, %.1f to take the "
          "snapshot each)\n",
          with, frames, dropped, after.mean_ms_per_frame, after.mean_encode_ms, snapshot_ms);
      std::printf("  without         %.3f s\n", without);
      std::printf("  full-team steps %.3f ms in frame blocks (%ld of them), %.3f ms in plain blocks: %+.1f%%\n",
                  mean_ms(1), full_steps[1], mean_ms(0), 100.0 * full_step_excess);
      std::printf("  slowdown        %.3f   (target below 1.15; groups: median %.3f, %.3f-%.3f)\n", ratio, median,
                  sorted.front(), sorted.back());
    }
    return 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "bench slowdown: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench slowdown: %s\n", e.what());
    return 1;
  }
}

}  // namespace thermosed
#endif  // THERMOSED_WITH_RENDER

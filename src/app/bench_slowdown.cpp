// The rendering slowdown measured inside one process. Separate runs with and without
// frames, minutes apart, differed here by up to 2x in their plain speed (the machine's
// other tenants), which buries a 15% effect. So one simulation alternates timed blocks
// with frames (A) and without (B) in ABBA groups, which cancels a linear drift of the
// machine's speed within each group, and the slowdown is sum(A) / sum(B).
//
// A frame block publishes a snapshot every `every` steps, half an interval out of phase
// (steps every/2, 3 every/2, ...), as `run --frames` would, and ends only when its last
// frame is drawn and written: no picture work spills into a plain block. The frames are
// real PNG files, written to a temporary folder that is removed afterwards.
#include "app/bench_slowdown.hpp"

#ifdef THERMOSED_WITH_RENDER

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "io/case_file.hpp"
#include "io/units.hpp"
#include "render/render_service.hpp"
#include "sim/module_factory.hpp"
#include "sim/simulation.hpp"
#include "util/core_share.hpp"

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
    const std::vector<std::string> sets = {"domain.nx=" + std::to_string(o.nx), "domain.ny=" + std::to_string(o.ny),
                                           "run.steady_tolerance=0"};
    const CaseSpec spec = loadCase(o.case_path, sets);
    const LatticeSetup setup = convertUnits(spec);
    CoreShare cores;
    RenderService render(spec.render, (work / "frames").string(), "", 0, 0, false, &cores);
    const SnapshotRequest request = render.request();
    Simulation sim(spec, setup, buildModules(spec, setup));

    double snapshot_s = 0;  // the simulation thread's own share of a frame: copying the fields out
    long snapshots = 0;
    // Steps on the full team, by block kind: in frame blocks they should cost what they cost
    // in plain ones. A difference means picture work overlapped steps that had both cores.
    double full_step_s[2] = {0, 0};
    long full_steps[2] = {0, 0};
    auto block = [&](bool frames, int steps) {
      const auto t0 = clock::now();
      for (int s = 1; s <= steps; ++s) {
        cores.applyToSimulationThread();
        const bool full_team = cores.simulationThreads() == cores.totalThreads();
        const auto q0 = clock::now();
        sim.step();
        if (full_team) {
          full_step_s[frames] += std::chrono::duration<double>(clock::now() - q0).count();
          ++full_steps[frames];
        }
        if (frames && o.team_toggle_steps > 0) {
          const int phase = (s + o.every / 2) % o.every;  // 0 where a frame would be published
          if (phase == 0) cores.acquire();
          if (phase == std::min(o.team_toggle_steps, o.every - 1)) cores.release();
        } else if (frames && (s + o.every / 2) % o.every == 0) {
          const auto s0 = clock::now();
          auto snap = sim.snapshot(request);
          snapshot_s += std::chrono::duration<double>(clock::now() - s0).count();
          ++snapshots;
          render.publish(std::move(snap));
        }
      }
      if (frames) render.waitUntilIdle();
      return std::chrono::duration<double>(clock::now() - t0).count();
    };
    // Warm-up: shader compilation, first-touch pages, the flow's start-up transient.
    block(true, std::max(o.every, o.block_steps / 2));
    block(false, std::max(o.every, o.block_steps / 2));
    const RenderStats before = render.stats();
    snapshot_s = 0, snapshots = 0;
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
    const double snapshot_ms = snapshots ? 1e3 * snapshot_s / snapshots : 0.0;
    auto mean_ms = [&](int k) { return full_steps[k] ? 1e3 * full_step_s[k] / full_steps[k] : 0.0; };
    const double full_step_excess = mean_ms(0) > 0 ? mean_ms(1) / mean_ms(0) - 1.0 : 0.0;
    if (o.json) {
      std::printf(
          "{\"bench\":\"slowdown\",\"case\":\"%s\",\"nx\":%d,\"ny\":%d,\"every\":%d,\"width\":%d,\"height\":%d,"
          "\"views\":%zu,\"steps_each\":%ld,\"with_s\":%.4f,\"without_s\":%.4f,\"slowdown\":%.4f,"
          "\"median_group_slowdown\":%.4f,\"min_group\":%.4f,\"max_group\":%.4f,\"frames\":%ld,\"dropped\":%ld,"
          "\"draw_ms\":%.2f,\"encode_ms\":%.2f,\"snapshot_ms\":%.2f,\"full_team_step_ms\":[%.4f,%.4f],"
          "\"threads\":%d}\n",
          spec.name.c_str(), o.nx, o.ny, o.every, render.width(), render.height(), spec.render.views.size(), steps,
          with, without, ratio, median, sorted.front(), sorted.back(), frames, dropped, after.mean_ms_per_frame,
          after.mean_encode_ms, snapshot_ms, mean_ms(0), mean_ms(1), cores.totalThreads());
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

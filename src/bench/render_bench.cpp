#include "bench/render_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

#include "render/frame_writer.hpp"
#include "render/offscreen_context.hpp"
#include "render/scene_pipeline.hpp"
#include "render/synthetic_scene.hpp"
#include "util/json.hpp"

namespace thermosed {

int benchRender(bool json) {
  using clock = std::chrono::steady_clock;
  constexpr int kWidth = 1280, kHeight = 720, kNodes = 512, kParticles = 500, kTrail = 200;
  constexpr int kWarmup = 3, kPhases = 8;
  constexpr double kSeconds = 3.0;
  try {
    OffscreenContext context(kWidth, kHeight);
    SceneOptions options;
    options.views = {"temperature"};
    ScenePipeline scene(context.window(), options);
    // Snapshots are made before timing: the simulation builds them, not the renderer.
    std::vector<Snapshot> snapshots;
    for (int k = 0; k < kPhases; ++k)
      snapshots.push_back(syntheticSnapshot(kNodes, kNodes, kParticles, kTrail, 0.05 * k, 100L * k));

    std::vector<double> frame_ms, update_ms, draw_ms, read_ms;
    std::vector<std::uint8_t> rgb;
    const auto begin = clock::now();
    for (int f = 0;; ++f) {
      const auto t0 = clock::now();
      scene.update(snapshots[f % kPhases]);
      const auto t1 = clock::now();
      context.render();
      const auto t2 = clock::now();
      context.copyRgb(rgb);
      const auto t3 = clock::now();
      if (f >= kWarmup) {
        auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
        frame_ms.push_back(ms(t0, t3));
        update_ms.push_back(ms(t0, t1));
        draw_ms.push_back(ms(t1, t2));
        read_ms.push_back(ms(t2, t3));
      }
      if (std::chrono::duration<double>(t3 - begin).count() > kSeconds && frame_ms.size() >= 10) break;
    }
    // PNG compression runs on the writer thread, beside rendering: reported, not in fps.
    // The frames' setting and libdeflate level 2 (the next one up) each pack the last frame
    // 7 times; the best time of each counts.
    const FrameWriter::Options frames;
    auto best_encode = [&](int level, std::string& png) {
      double best = 1e30;
      for (int k = 0; k < 7; ++k) {
        const auto p0 = clock::now();
        png = encodePng(rgb.data(), kWidth, kHeight, level, frames.deflater);
        best = std::min(best, std::chrono::duration<double, std::milli>(clock::now() - p0).count());
      }
      return best;
    };
    std::string png, png_level2;
    const double level2_ms = best_encode(2, png_level2);
    const double png_ms = best_encode(frames.png_level, png);

    auto mean = [](const std::vector<double>& v) {
      double s = 0;
      for (double x : v) s += x;
      return v.empty() ? 0.0 : s / v.size();
    };
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : v[v.size() / 2];
    };
    const double ms = mean(frame_ms), fps = ms > 0 ? 1000.0 / ms : 0.0;
    if (json) {
      Json j = Json::object();
      j["bench"] = "render";
      j["width"] = kWidth;
      j["height"] = kHeight;
      j["field"] = Json(Json::Array{Json(kNodes), Json(kNodes)});
      j["particles"] = kParticles;
      j["trajectory_points"] = kTrail;
      j["frames"] = static_cast<long>(frame_ms.size());
      j["fps"] = fps;
      j["ms_per_frame"] = ms;
      j["median_ms"] = median(frame_ms);
      j["update_ms"] = mean(update_ms);
      j["draw_ms"] = mean(draw_ms);
      j["readback_ms"] = mean(read_ms);
      j["png_ms"] = png_ms;
      j["png_bytes"] = static_cast<long>(png.size());
      j["png_level"] = frames.png_level;
      j["png_level2_ms"] = level2_ms;
      j["png_level2_bytes"] = static_cast<long>(png_level2.size());
      j["gl"] = context.glDescription();
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("render benchmark: %dx%d, %dx%d temperature field, %d discs, %d-point trajectories\n", kWidth,
                  kHeight, kNodes, kNodes, kParticles, kTrail);
      std::printf("  %s\n", context.glDescription());
      std::printf("  frames            %zu\n", frame_ms.size());
      std::printf("  fps               %.1f   (target 20 on llvmpipe)\n", fps);
      std::printf("  ms per frame      %.1f mean, %.1f median\n", ms, median(frame_ms));
      std::printf("    scene update    %.1f ms (CPU: arrays, colours)\n", mean(update_ms));
      std::printf("    draw            %.1f ms (llvmpipe)\n", mean(draw_ms));
      std::printf("    read-back       %.1f ms\n", mean(read_ms));
      std::printf("  PNG encode        %.1f ms, %zu kB (libdeflate level %d; writer thread, not in fps)\n", png_ms,
                  png.size() / 1024, frames.png_level);
      std::printf("    level 2         %.1f ms, %zu kB (time ratio %.2f)\n", level2_ms, png_level2.size() / 1024,
                  png_ms / level2_ms);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench render: %s\n", e.what());
    return 1;
  }
}

}  // namespace thermosed

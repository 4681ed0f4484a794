// Micro-benchmarks of the render side: one frame of the standard scene, the snapshot
// handoff, PNG compression. `thermosed bench render` (src/render/render_bench.cpp) is
// the user-facing fps number; these split it into parts.
#include <benchmark/benchmark.h>

#include <memory>

#include "sim/snapshot_buffer.hpp"

#ifdef THERMOSED_WITH_RENDER
#include "render/frame_writer.hpp"
#include "render/synthetic_scene.hpp"
#include "render/offscreen_context.hpp"
#include "render/scene_pipeline.hpp"
#endif

using namespace thermosed;

static void BM_SnapshotHandoff(benchmark::State& state) {
  SnapshotBuffer buffer(SnapshotBuffer::Mode::LatestOnly);
  auto snapshot = std::make_shared<Snapshot>();
  snapshot->nx = snapshot->ny = 64;
  snapshot->temperature.assign(64 * 64, 1.0);
  std::shared_ptr<const Snapshot> s = snapshot;
  for (auto _ : state) {
    buffer.publish(s);
    benchmark::DoNotOptimize(buffer.tryTake());
  }
}
BENCHMARK(BM_SnapshotHandoff);

#ifdef THERMOSED_WITH_RENDER
// 1280x720, 512x512 temperature field, 500 discs with 200-point trails, through OSMesa.
static void BM_RenderFrame(benchmark::State& state) {
  OffscreenContext context(1280, 720);
  SceneOptions options;
  options.views = {"temperature"};
  if (state.range(0) == 2) options.views = {"temperature", "vorticity"};
  ScenePipeline scene(context.window(), options);
  Snapshot snaps[2] = {syntheticSnapshot(512, 512, 500, 200, 0.0, 0), syntheticSnapshot(512, 512, 500, 200, 0.1, 1)};
  std::vector<std::uint8_t> rgb;
  long k = 0;
  for (auto _ : state) {
    scene.update(snaps[k++ % 2]);
    context.render();
    context.copyRgb(rgb);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(1.0)->UseRealTime();

static void BM_EncodePng(benchmark::State& state) {
  OffscreenContext context(1280, 720);
  ScenePipeline scene(context.window(), SceneOptions{});
  scene.update(syntheticSnapshot(512, 512, 500, 200));
  context.render();
  std::vector<std::uint8_t> rgb;
  context.copyRgb(rgb);
  const auto deflater = state.range(1) ? PngDeflater::Zlib : PngDeflater::Libdeflate;
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = encodePng(rgb.data(), 1280, 720, static_cast<int>(state.range(0)), deflater);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["kB"] = static_cast<double>(bytes) / 1024.0;
}
// {level, 0 = libdeflate (the frames' encoder) | 1 = zlib (the reference it replaced, level 1)}
BENCHMARK(BM_EncodePng)->Args({2, 0})->Args({1, 1})->Args({6, 0})->Args({3, 1})->Unit(benchmark::kMillisecond);
#endif

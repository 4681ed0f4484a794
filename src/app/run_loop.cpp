// The time loop of `thermosed run`: steps the simulation, checks its health, and hands
// snapshots to the file writers and (when asked) to the renderer, which runs on its own
// thread. Every file is complete at every moment: written to a temporary name, renamed.
#include <csignal>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "app/progress.hpp"
#include "io/atomic_file.hpp"
#include "io/case_file.hpp"
#include "io/diagnostics_log.hpp"
#include "io/json.hpp"
#include "io/vtk_export.hpp"
#include "sim/module_factory.hpp"
#include "sim/run_case.hpp"
#include "sim/simulation.hpp"
#include "util/core_share.hpp"
#ifdef THERMOSED_WITH_RENDER
#include "render/render_service.hpp"
#endif

namespace thermosed {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

Json diagnosticsJson(const std::map<std::string, double>& d) {
  Json o = Json::object();
  for (const auto& [k, v] : d) o[k] = v;
  return o;
}

}  // namespace

int runSimulation(const CaseSpec& spec, const LatticeSetup& setup, const RunOptions& options) {
  namespace fs = std::filesystem;
  if (options.interactive) {
    // Said plainly rather than ignored: the ImGui/GLFW window is not part of this build yet.
    std::fprintf(stderr, "thermosed: --gui: the interactive window is not available yet; use --frames DIR or --movie FILE.mp4\n");
    return 2;
  }
  const long total_steps = options.steps.value_or(setup.steps);
  const fs::path out_dir = options.out_dir.empty() ? fs::path("out") / spec.name : fs::path(options.out_dir);

  // The renderer is set up first: a movie without ffmpeg, or no OpenGL context, fails
  // before anything is written.
  const bool pictures = !options.frames_dir.empty() || !options.movie_path.empty();
  const int frame_every = std::max(1, options.frame_every.value_or(spec.render.every));
  CoreShare cores;  // the picture threads borrow a core from the simulation while they work
#ifdef THERMOSED_WITH_RENDER
  std::unique_ptr<RenderService> render;
  if (pictures) {
    render = std::make_unique<RenderService>(spec.render, options.frames_dir, options.movie_path,
                                             options.width.value_or(0), options.height.value_or(0),
                                             options.every_frame, &cores);
  }
  const SnapshotRequest render_request = render ? render->request() : SnapshotRequest{};
#else
  if (pictures) throw std::runtime_error("this build has no renderer (configured with THERMOSED_WITH_RENDER=OFF)");
#endif
  fs::create_directories(out_dir);

  Simulation sim(spec, setup, buildModules(spec, setup));
  VtkSeriesWriter fields(out_dir, VtkExportOptions::fromOutputSpec(spec.output, spec.name));
  const SnapshotRequest field_request = fields.request();
  DiagnosticsLog log(out_dir / "diagnostics.csv");

  g_interrupted = 0;
  auto previous_handler = std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);

  const int check_every = std::max(1, spec.run.check_every);
  const int diag_every = spec.output.diagnostics_every;
  const int out_every = spec.output.every;
  const long nodes = static_cast<long>(setup.lattice.nx) * setup.lattice.ny;

  std::string status = "completed", message;
  std::map<std::string, double> last_good_diagnostics = sim.diagnostics();
  long last_checked = 0;
  auto healthy = [&]() {
    if (last_checked == sim.stepsDone()) return true;
    last_checked = sim.stepsDone();
    const HealthReport h = sim.checkHealth(spec.run.max_mach);
    if (!h.ok) {
      status = "diverged";
      message = h.message;
    }
    return h.ok;
  };

  log.add(0, 0.0, last_good_diagnostics);
  long last_field_step = -1;
  auto writeFields = [&]() {
    fields.write(*sim.snapshot(field_request));
    last_field_step = sim.stepsDone();
  };
  // One snapshot serves the writer and the renderer when both are due at the same step.
  auto publishFrame = [&](bool fields_due) {
#ifdef THERMOSED_WITH_RENDER
    if (!render) return false;
    SnapshotRequest request = render_request;
    if (fields_due) request.merge(field_request);
    std::shared_ptr<const Snapshot> snap = sim.snapshot(request);
    if (fields_due) {
      fields.write(*snap);
      last_field_step = sim.stepsDone();
    }
    render->publish(std::move(snap));
    return true;
#else
    (void)fields_due;
    return false;
#endif
  };
  const bool first_fields = out_every > 0;
  if (!publishFrame(first_fields) && first_fields) writeFields();

  Progress progress(total_steps, nodes, options.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.stepsDone() < total_steps) {
    cores.applyToSimulationThread();
    sim.step();
    const long n = sim.stepsDone();
    const bool output_now = out_every > 0 && n % out_every == 0;
    const bool diag_now = diag_every > 0 && n % diag_every == 0;
    if (n % check_every == 0 || output_now || diag_now) {
      if (!healthy()) break;
    }
    if (diag_now) {
      last_good_diagnostics = sim.diagnostics();
      log.add(n, sim.time(), last_good_diagnostics);
    }
    const bool frame_now = pictures && n % frame_every == 0;
    if (frame_now) publishFrame(output_now);
    else if (output_now) writeFields();
    if (output_now) log.flush();
    if (spec.run.steady_tolerance > 0.0 && n % check_every == 0) {
      if (sim.relativeChangeSinceLastCall() < spec.run.steady_tolerance) {
        status = "steady";
        break;
      }
    }
    progress.update(n);
    if (g_interrupted) {
      status = "interrupted";
      break;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();
#ifdef THERMOSED_WITH_RENDER
  if (render) {
    // The last healthy state is drawn too, so the movie ends where the run did.
    if (status != "diverged" && sim.stepsDone() % frame_every != 0) publishFrame(false);
    render->finish();
  }
#endif
  cores.applyToSimulationThread();  // no leases left: the final output gets every thread
  std::signal(SIGINT, previous_handler);
  std::signal(SIGTERM, SIG_DFL);

  if (status != "diverged" && healthy()) {
    last_good_diagnostics = sim.diagnostics();
    if (log.lastStep() != sim.stepsDone()) log.add(sim.stepsDone(), sim.time(), last_good_diagnostics);
    // The final state is always written, whatever the schedule.
    if (last_field_step != sim.stepsDone()) writeFields();
    for (const auto& m : sim.modules()) m->writeFinalOutputs(sim.lattice(), out_dir.string());
  }
  log.flush();

  Json summary = Json::object();
  summary["case"] = caseToJson(spec);
  Json run = Json::object();
  run["status"] = status;
  if (!message.empty()) run["message"] = message;
  run["steps"] = sim.stepsDone();
  run["time"] = sim.time();
  run["wall_time_s"] = wall;
  run["mlups"] = wall > 0 ? static_cast<double>(nodes) * sim.stepsDone() / wall / 1e6 : 0.0;
  run["nx"] = setup.lattice.nx;
  run["ny"] = setup.lattice.ny;
  run["tau_f"] = setup.lattice.tau_f;
  if (setup.lattice.thermal) run["tau_g"] = setup.lattice.tau_g;
  run["mach"] = setup.mach;
  run["dx"] = setup.dx;
  run["dt"] = setup.dt;
#ifdef THERMOSED_WITH_RENDER
  if (render) {
    const RenderStats rs = render->stats();
    Json r = Json::object();
    r["frames_rendered"] = rs.rendered;
    r["frames_dropped"] = rs.dropped;
    r["frames_written"] = rs.written;
    r["mean_ms_per_frame"] = rs.mean_ms_per_frame;
    r["gl"] = rs.gl;
    if (!rs.error.empty()) r["error"] = rs.error;
    run["render"] = r;
    std::fprintf(stderr,
                 "frames: %ld rendered, %ld dropped, %ld written; %.1f ms per frame to draw (%.1f of it building "
                 "the scene), %.1f ms to encode (%s)\n",
                 rs.rendered, rs.dropped, rs.written, rs.mean_ms_per_frame, rs.mean_update_ms, rs.mean_encode_ms,
                 rs.gl.c_str());
    if (!rs.error.empty()) std::fprintf(stderr, "thermosed: render error: %s\n", rs.error.c_str());
  }
#endif
  summary["run"] = run;
  summary["diagnostics"] = diagnosticsJson(last_good_diagnostics);
  writeFileAtomically(out_dir / "summary.json", summary.dump() + "\n");

  if (status == "diverged") {
    std::cerr << "thermosed: run stopped: " << message << "\n";
    if (last_field_step >= 0)
      std::cerr << "thermosed: " << out_dir.string() << " keeps the last good fields (step " << last_field_step
                << ") and diagnostics up to step " << log.lastStep() << "\n";
    else
      std::cerr << "thermosed: no fields were due before the failure (output.every = " << out_every << "); "
                << (out_dir / "diagnostics.csv").string() << " holds the diagnostics up to step " << log.lastStep()
                << "\n";
    return 3;
  }
  std::fprintf(stderr, "%s after %ld steps in %.1f s (%.1f MLUPS); output in %s\n", status.c_str(), sim.stepsDone(),
               wall, wall > 0 ? static_cast<double>(nodes) * sim.stepsDone() / wall / 1e6 : 0.0,
               out_dir.string().c_str());
  return status == "interrupted" ? 130 : 0;
}

}  // namespace thermosed

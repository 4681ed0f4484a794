// `thermosed run CASE.toml`: everything up to the time loop. A case that cannot run is
// reported (exit 2) before anything is written, so a bad case never leaves an output folder.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "app/commands.hpp"
#include "io/case_file.hpp"
#include "io/units.hpp"
#include "sim/run_case.hpp"

namespace thermosed {

int runCommand(const RunOptions& options) {
  CaseSpec spec;
  LatticeSetup setup;
  try {
    spec = loadCase(options.case_path, options.sets);
    setup = convertUnits(spec);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "thermosed: %s\n", e.what());
    return 2;
  }

  RunOptions resolved = options;
  if (resolved.steps) setup.steps = *resolved.steps;
  if (resolved.out_dir.empty()) resolved.out_dir = (std::filesystem::path("out") / spec.name).string();

  if (!resolved.quiet) {
    std::printf("thermosed %s: case %s (%s)\n%s", THERMOSED_VERSION, spec.name.c_str(), spec.source_path.c_str(),
                setup.report().c_str());
    std::printf("  %-14s%s\n", "output", resolved.out_dir.c_str());
    std::fflush(stdout);
  }
  for (const auto& w : setup.warnings) std::fprintf(stderr, "thermosed: warning: %s\n", w.c_str());

  try {
    return runSimulation(spec, setup, resolved);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "thermosed: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thermosed: error: %s\n", e.what());
    return 1;
  }
}

}  // namespace thermosed

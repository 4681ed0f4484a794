#pragma once
// The subcommands of the `thermosed` program; src/app/cli.cpp parses the command line
// into these options and calls the matching function. Each returns the exit status.
#include <optional>
#include <string>
#include <vector>

namespace thermosed {

struct RunOptions {
  std::string case_path;
  std::string out_dir;               // --out (default: out/<case name>)
  std::vector<std::string> sets;     // --set KEY=VALUE, in order
  std::optional<long> steps;         // --steps
  std::string frames_dir;            // --frames DIR
  std::string movie_path;            // --movie FILE.mp4
  std::optional<int> width, height;  // --size WxH
  std::optional<int> frame_every;    // --every N
  bool every_frame = false;          // movies: the simulation waits for the renderer
  bool interactive = false;          // --gui
  bool quiet = false;                // --quiet: no progress output
};

struct ValidateOptions {
  std::vector<std::string> names;  // empty = every check
  bool json = false;
  bool list = false;               // --list: names only
  std::string out_dir = "out/validation";
};

struct BenchOptions {
  std::string what = "lbm";
  bool json = false;
  int nx = 0, ny = 0;  // 0: default sizes
  double seconds = 1.0;
  std::string case_path = "cases/natural-convection-cavity.toml";  // slowdown: the run to measure
  int every = 50;                                                  // slowdown: steps between frames
  int team_toggle = 0;  // slowdown: > 0 measures the OpenMP team change alone (SlowdownOptions)
};

int runCommand(const RunOptions& options);
int validateCommand(const ValidateOptions& options);
int benchCommand(const BenchOptions& options);

}  // namespace thermosed

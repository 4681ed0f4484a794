#pragma once
// `thermosed bench slowdown`: what in-situ rendering costs a run (issue 4: a frame every
// 50 steps should slow the run by less than 1.15x).
#include <string>

namespace thermosed {

struct SlowdownOptions {
  std::string case_path = "cases/natural-convection-cavity.toml";
  int nx = 512, ny = 512;   // lattice
  int every = 50;           // steps between frames
  int block_steps = 1000;   // steps per timed block
  int groups = 4;           // ABBA groups of four blocks each
  bool json = false;
};

int benchSlowdown(const SlowdownOptions& options);

}  // namespace thermosed

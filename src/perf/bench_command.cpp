// `thermosed bench lbm|render|ibm`: the project's benchmarks, each reporting ratios
// against a reference measured in the same run (roofline, or the same step without
// the feature), because the machines are shared and noisy.
#include <iostream>

#include "app/commands.hpp"
#include "ibm/ibm_bench.hpp"
#include "perf/bench_lbm.hpp"
#ifdef THERMOSED_WITH_RENDER
#include "render/render_bench.hpp"
#endif

namespace thermosed {

int benchCommand(const BenchOptions& options) {
  if (options.what == "lbm") return benchLbm(options);
  if (options.what == "ibm") return ibm::benchIbm(options.json, options.seconds);
#ifdef THERMOSED_WITH_RENDER
  if (options.what == "render") return benchRender(options.json);
#endif
  std::cerr << "bench: unknown benchmark '" << options.what << "' (known: lbm, ibm"
#ifdef THERMOSED_WITH_RENDER
            << ", render"
#endif
            << ")\n";
  return 2;
}

}  // namespace thermosed

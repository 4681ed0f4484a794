#pragma once
// STREAM-like triad a = b + s c on arrays far larger than the caches: the
// memory-bandwidth roofline the lattice kernels are measured against.
namespace thermosed {

// Best-of-`repeats` bandwidth in GB/s with `threads` OpenMP threads, counting
// 3 arrays x 8 bytes per element moved (as STREAM does; non-temporal stores avoid
// the write-allocate that would otherwise add a fourth).
double measureTriadBandwidth(int threads, double seconds = 0.5, long elements = 1L << 25);

}  // namespace thermosed

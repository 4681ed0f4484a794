#pragma once
// STREAM-like triad a = b + s c on arrays far larger than the caches: the
// memory-bandwidth roofline the lattice kernels are measured against.
namespace thermosed {

// Best bandwidth in GB/s with `threads` OpenMP threads over repeated runs of two
// kernels, each counting 3 x 8 bytes per element: the STREAM triad with non-temporal
// stores, and an in-place update a = s a + c (read and write of the same lines, like
// the AA-pattern lattice kernel). The larger is the roofline.
double measureTriadBandwidth(int threads, double seconds = 0.5, long elements = 1L << 25);

}  // namespace thermosed

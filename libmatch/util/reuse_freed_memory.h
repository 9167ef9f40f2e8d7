// Keeps memory a program frees for its next allocations instead of returning it to the system.
//
// Every deformation step builds and frees a Ceres problem, its Jacobian and its linear-solver
// workspace (arrays of 0.1–30 MB). glibc serves such sizes by mmap and returns them on free, so
// each step faults its pages in again: ≈ 7K page faults per outer iteration of the paper schedule
// on FAUST_r, with their system time and cache misses (BENCHMARKS.md, "energy core"). Raising the
// mmap and trim thresholds keeps the freed blocks in the heap for reuse. For long-running
// programs (`match`); a process-wide setting, so programs opt in from main().
#pragma once

namespace libmatch {

// Sets glibc's M_MMAP_THRESHOLD to 64 MiB and M_TRIM_THRESHOLD to 256 MiB (no-op elsewhere).
void ReuseFreedMemory();

}  // namespace libmatch

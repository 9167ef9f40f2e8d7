// Runs the OpenMP parallel regions of libraries called within a scope on the calling thread alone.
//
// CHOLMOD as Debian 12 builds it (SuiteSparse 5.12 with OpenMP) runs small loops of every
// supernode of a numeric factorisation as OpenMP parallel regions with a fixed team of 4 threads
// (a num_threads clause, so OMP_NUM_THREADS has no effect): thousands of regions per
// factorisation whose workers sleep and wake on futexes. Under Ceres' SPARSE_NORMAL_CHOLESKY on
// 2 cores that cost ≈ 44K context switches per outer iteration of the paper schedule, 10–15 % more
// CPU (much of it system time) and wall time well above CPU time (BENCHMARKS.md, "energy core").
// With max-active-levels 0 on the calling thread the regions run inline; the maps stayed
// bit-identical. The OpenMP runtime is looked up on first use: whichever one CHOLMOD loaded, none
// (nothing to do) if it was built without OpenMP.
#pragma once

namespace libmatch {

// Sets the calling thread's OpenMP max-active-levels to 0 for its lifetime, then restores it.
class InlineOpenMpRegions {
 public:
  InlineOpenMpRegions();
  ~InlineOpenMpRegions();
  InlineOpenMpRegions(const InlineOpenMpRegions&) = delete;
  InlineOpenMpRegions& operator=(const InlineOpenMpRegions&) = delete;

 private:
  int saved_ = -1;  // the setting before, -1 when no OpenMP runtime is loaded
};

}  // namespace libmatch

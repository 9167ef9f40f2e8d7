// Eigen's heap blocks cross into the prebuilt libceres and back (Ceres allocates a Jacobian, we
// free it), so both sides must use the same Eigen allocator. libceres was built with
// EIGEN_MALLOC_ALREADY_ALIGNED on (plain malloc/free); the sanitized builds force it on too
// (LIBMATCH_SANITIZER_DEFINITIONS in CMakeLists.txt: the whole sanitized build and test_sanitized,
// which runs these tests as well), which is only right while malloc returns Eigen-aligned blocks,
// ASan's included.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace {

TEST(EigenAllocation, EveryTranslationUnitUsesPlainMalloc) {
  EXPECT_EQ(EIGEN_MALLOC_ALREADY_ALIGNED, 1)
      << "Eigen offsets its heap blocks here, unlike libceres: matrices freed across the library "
         "boundary go to the wrong allocator";
}

TEST(EigenAllocation, MallocReturnsBlocksAlignedForEigen) {
  std::vector<void*> blocks;
  for (std::size_t size = 1; size <= 5000; size += 7) {
    void* p = std::malloc(size);
    ASSERT_NE(p, nullptr);
    blocks.push_back(p);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % EIGEN_DEFAULT_ALIGN_BYTES, 0u)
        << size << " bytes";
  }
  for (void* p : blocks) std::free(p);
  // An Eigen vector's data, allocated and freed by Eigen, is aligned for its packets.
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(37, 0.0, 1.0);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % EIGEN_DEFAULT_ALIGN_BYTES, 0u);
}

}  // namespace

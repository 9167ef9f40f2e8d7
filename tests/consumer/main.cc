// Builds against the installed package; exits 0 only if the library computes the right area.
#include <libmatch/mesh/generators.h>

#include <cmath>
#include <cstdio>

int main() {
  const libmatch::TriangleMesh grid = libmatch::MakeGrid(4, 3, 2.0, 1.0);
  std::printf("area %.6f\n", grid.total_area());
  return std::abs(grid.total_area() - 2.0) < 1e-12 ? 0 : 1;
}

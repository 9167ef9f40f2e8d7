// Meshes for the shell-space tests: a strip that is mirror-symmetric under x ↦ −x, connectivity
// included, and its isometric bending around the y axis.
#pragma once

#include <cmath>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch::testing {

// [−1, 1] × [0, height] in z = 0 with (2·half_nx + 1) × (ny + 1) vertices; vertex (i, j) is
// row j·(2 half_nx + 1) + i. Each cell's diagonal leans away from x = 0, so the mirror x ↦ −x
// maps vertex (i, j) to (2 half_nx − i, j) and faces to faces.
inline TriangleMesh MakeSymmetricStrip(int half_nx, int ny, double height) {
  const int nx = 2 * half_nx, cols = nx + 1;
  Vertices V((ny + 1) * cols, 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) V.row(j * cols + i) << -1.0 + 2.0 * i / nx, height * j / ny, 0.0;
  Faces F(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * cols + i, b = a + 1, c = a + cols,
                d = c + 1;  // a b / c d, counter-clockwise
      if (i < half_nx) {    // diagonal b–c
        F.row(f++) << a, b, c;
        F.row(f++) << b, d, c;
      } else {  // diagonal a–d
        F.row(f++) << a, b, d;
        F.row(f++) << a, d, c;
      }
    }
  return TriangleMesh(V, F);
}

// The mirror partner of each vertex of MakeSymmetricStrip(half_nx, ny, ·).
inline int MirrorVertex(int v, int half_nx) {
  const int cols = 2 * half_nx + 1;
  return (v / cols) * cols + (2 * half_nx - v % cols);
}

// Bends the flat strip isometrically onto a cylinder arc around an axis parallel to y:
// x ↦ (sin(κx)/κ, y, (1 − cos(κx))/κ). Keeps the mirror symmetry x ↦ −x.
inline Vertices BendAroundY(const Vertices& flat, double curvature) {
  Vertices out = flat;
  for (int i = 0; i < flat.rows(); ++i) {
    const double s = curvature * flat(i, 0);
    out(i, 0) = std::sin(s) / curvature;
    out(i, 2) = (1.0 - std::cos(s)) / curvature;
  }
  return out;
}

}  // namespace libmatch::testing

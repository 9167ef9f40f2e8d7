// Helpers shared by the test programs.
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/util/error.h"

namespace libmatch::testing {

// ../shared/data beside the checkout (or $LIBMATCH_DATA), or "" when absent.
std::string SharedDataDir();

// A fresh, empty temporary directory for one tag within the running test
// (build/test-tmp/PROGRAM/TAG/SUITE.NAME; not removed afterwards).
std::string MakeTempDir(const std::string& tag);

struct ProgramResult {
  int exit_code = -1;  // -1 when the program could not be run or did not exit normally
  std::string output;  // stdout and stderr together
};
// Runs build/bin/PROGRAM with `args` (a shell word list) and captures its output.
ProgramResult RunProgram(const std::string& program, const std::string& args);

// The row of V (#V×3) nearest p (the first of equals).
int NearestVertex(const Vertices& V, const Eigen::RowVector3d& p);

// The message of the InputError that f() throws, or "no error" (for tests of error texts).
template <typename F>
std::string InputErrorMessage(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// V (#V×3) with independent Gaussian noise of standard deviation sigma on every coordinate.
Vertices Noisy(const Vertices& V, double sigma, std::mt19937& rng);

// A smooth non-rigid deformation of V (#V×3), e.g. a stand-in for the deformed target Ỹ.
Vertices Bend(const Vertices& V);

// Positions of `mesh` moved by a random rotation + translation (for invariance tests).
Vertices RandomRigidMotion(const Vertices& V, std::mt19937& rng);

// A mesh with its vertices and faces renumbered at random and each face's corners rotated at
// random (the same surface), for tests that a result does not depend on the numbering.
struct ShuffledMesh {
  TriangleMesh mesh;
  std::vector<int> old_vertex;  // shuffled vertex i is input vertex old_vertex[i]
  std::vector<int> old_face;    // shuffled face f is input face old_face[f], whose corner
  std::vector<int> rotation;    // (k + rotation[f]) % 3 is corner k of shuffled face f
  Vertices Rows(const Vertices& input) const;              // #V×3 per-vertex rows, shuffled
  SurfacePoint Point(const SurfacePoint& on_input) const;  // the same point, on the shuffled mesh
};
ShuffledMesh Shuffle(const TriangleMesh& mesh, std::mt19937& rng);
// `map` (rows on the vertices of `rows`' input, points on `faces`' input) in the shuffled ids.
SurfaceMap ShuffleMap(const SurfaceMap& map, const ShuffledMesh& rows, const ShuffledMesh& faces);

// Mean distance, in the units of `onto`, between the points of two maps onto it (#V rows each).
// (libmatch/eval/euclidean_error.h gives the same at unit area.)
double MeanMapDistance(const SurfaceMap& a, const SurfaceMap& b, const TriangleMesh& onto);

}  // namespace libmatch::testing

// Skips the current test, saying so in the output, when the shared benchmark data is absent.
#define LIBMATCH_REQUIRE_SHARED_DATA(dir_var)                                             \
  const std::string dir_var = ::libmatch::testing::SharedDataDir();                       \
  if (dir_var.empty()) {                                                                  \
    GTEST_SKIP() << "../shared/data not found (set LIBMATCH_DATA to run this data test)"; \
  }

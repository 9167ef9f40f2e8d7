// remeshed_target.obj, the consistent remeshing a match writes: the target in the source's
// triangulation (vertex i at P(i)). Every vertex lies on the target, the faces are the source's,
// and a triangle points against the target only where the map itself flips it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/projection/projector.h"
#include "libmatch/synthetic/deformed_pair.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(RemeshedTarget, IsTheTargetInTheSourceTriangulation) {
  const std::string dir = testing::MakeTempDir("remeshed_target");
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  const SyntheticPair pair = MakeDeformedRemeshedPair(spot, ExampleDeformation, 0.12, 0.13, 2);
  WriteMesh(dir + "/s.obj", pair.source.V(), pair.source.F());
  WriteMesh(dir + "/t.obj", pair.target.V(), pair.target.F());
  std::ofstream(dir + "/c.yaml")
      << "source: s.obj\ntarget: t.obj\nmodel: injective\n"
         "schedule:\n  beta: {kind: linear, start: 1.0e+3, end: 1.0e+4, iterations: 4}\n"
         "iterations:\n  max: 4\nthreads: 2\noutput:\n  panel: false\n  progress: false\n";
  const testing::ProgramResult run =
      testing::RunProgram("match", "--config " + dir + "/c.yaml --output " + dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.output;

  const TriangleMesh& source = pair.source;
  const TriangleMesh& target = pair.target;
  const MeshData remeshed = ReadMesh(dir + "/out/remeshed_target.obj");
  EXPECT_EQ(remeshed.F, source.F());
  const SurfaceMap P = ReadSurfaceMap(dir + "/out/map.txt", source.num_vertices(),
                                      target.num_vertices(), target.num_faces());
  EXPECT_LT((remeshed.V - P.Apply(target.V(), target.F())).cwiseAbs().maxCoeff(), 1e-12);

  // Every vertex on T.
  const SurfaceMap closest = ProjectOnce(remeshed.V, target.V(), target.F(), 1);
  for (int i = 0; i < remeshed.V.rows(); ++i)
    ASSERT_LT((closest[i].Evaluate(target.V(), target.F()) - remeshed.V.row(i)).norm(), 1e-12)
        << "vertex " << i;

  // Orientation of each remeshed triangle against T's normal at its centroid's closest point:
  // reversed only where the map's own orientation check finds a flip (or a degenerate image).
  const OrientationCheck map_check = CheckOrientation(source, target, P);
  Vertices centroids(source.num_faces(), 3);
  for (int f = 0; f < source.num_faces(); ++f)
    centroids.row(f) = (remeshed.V.row(source.F()(f, 0)) + remeshed.V.row(source.F()(f, 1)) +
                        remeshed.V.row(source.F()(f, 2))) /
                       3.0;
  const SurfaceMap at_centroid = ProjectOnce(centroids, target.V(), target.F(), 1);
  int reversed = 0;
  for (int f = 0; f < source.num_faces(); ++f) {
    const Eigen::Vector3d a = remeshed.V.row(source.F()(f, 0)),
                          b = remeshed.V.row(source.F()(f, 1)),
                          c = remeshed.V.row(source.F()(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const Eigen::Vector3d nt = target.face_normals().row(at_centroid[f].face);
    if (n.dot(nt) < 0.0) {
      ++reversed;
      EXPECT_TRUE(map_check.flipped(f) == 1 || n.norm() < 1e-9) << "face " << f;
    }
  }
  std::printf("remeshed target: %d faces, %d reversed, the map flips %d (%d degenerate)\n",
              source.num_faces(), reversed, map_check.num_flipped, map_check.num_degenerate);
  EXPECT_LT(reversed, source.num_faces() / 100);
}

}  // namespace
}  // namespace libmatch

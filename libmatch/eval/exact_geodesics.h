// Exact polyhedral geodesic distances on a triangle mesh (CGAL Surface_mesh_shortest_path, an
// implementation of the Xin–Wang window propagation), from and to arbitrary surface points.
//
// Cost: building the sequence tree for one source is the expensive part (timings in BENCHMARKS.md,
// "eval"); querying any number of points for that source is cheap. Use HeatGeodesics for
// dense evaluations with thousands of sources.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

class ExactGeodesics {
 public:
  // Copies the mesh (V #V×3, F #F×3) into CGAL's structure. Throws InputError if CGAL refuses a
  // face (non-manifold or inconsistently oriented).
  explicit ExactGeodesics(const TriangleMesh& mesh);
  // The same from plain arrays: V #V×3, F #F×3 (any subset of a manifold mesh's faces that CGAL
  // accepts, e.g. a patch cut out around a point).
  ExactGeodesics(const Vertices& V, const Faces& F);
  ~ExactGeodesics();
  ExactGeodesics(const ExactGeodesics&) = delete;
  ExactGeodesics& operator=(const ExactGeodesics&) = delete;

  // Geodesic distance from `source` to each of `targets` (result: #targets). Points on a component
  // not reachable from the source get +infinity.
  Eigen::VectorXd Distances(const SurfacePoint& source, const std::vector<SurfacePoint>& targets);

  // Geodesic distance from `source` to every vertex (#V).
  Eigen::VectorXd VertexDistances(const SurfacePoint& source);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-off: the exact geodesic distance between two surface points of `mesh`.
double ExactGeodesicDistance(const TriangleMesh& mesh, const SurfacePoint& a,
                             const SurfacePoint& b);

}  // namespace libmatch

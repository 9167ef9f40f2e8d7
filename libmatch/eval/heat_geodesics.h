// Approximate geodesic distances by the heat method (Crane, Weischedel, Wardetzky 2013; CGAL
// Heat_method_3 on an intrinsic Delaunay triangulation of the mesh). One sparse factorisation is
// done in the constructor; each source then costs two back-substitutions (a few ms on 10K
// vertices).
//
// The heat method needs vertex sources. A source in the interior of a face is handled by the
// corner rule d(p, q) ≈ min_k (|p − c_k| + d(c_k, q)) over the face's corners c_k (exact when the
// geodesic leaves p through a corner, an overestimate of at most one edge length otherwise).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

class HeatGeodesics {
 public:
  // intrinsic_delaunay: run on CGAL's intrinsic Delaunay retriangulation (more accurate on poorly
  // shaped triangles); false uses the mesh as is (it must then have no degenerate faces).
  explicit HeatGeodesics(const TriangleMesh& mesh, bool intrinsic_delaunay = true);
  ~HeatGeodesics();
  HeatGeodesics(const HeatGeodesics&) = delete;
  HeatGeodesics& operator=(const HeatGeodesics&) = delete;

  // Approximate distance from vertex `source` to every vertex (#V), 0 at the source.
  Eigen::VectorXd VertexDistances(int source);

  // Approximate distance from `source` to each of `targets` (#targets): the vertex field is
  // interpolated linearly inside the target faces.
  Eigen::VectorXd Distances(const SurfacePoint& source, const std::vector<SurfacePoint>& targets);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Vertices V_;
  Faces F_;
};

}  // namespace libmatch

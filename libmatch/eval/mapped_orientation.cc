#include "libmatch/eval/mapped_orientation.h"

#include <Eigen/Geometry>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/ground_truth.h"

namespace libmatch {
namespace {

bool Contains(const int* begin, const int* end, int face) {
  for (const int* it = begin; it != end; ++it)
    if (*it == face) return true;
  return false;
}

}  // namespace

MappedTriangleOrientation::MappedTriangleOrientation(const TriangleMesh& source,
                                                     const TriangleMesh& target,
                                                     double degenerate_ratio)
    : source_(source),
      target_(target),
      degenerate_ratio_(degenerate_ratio),
      vertex_normals_(VertexNormals(target.V(), target.F())),
      faces_of_vertex_(target) {}

void MappedTriangleOrientation::FacesOfPoint(const SurfacePoint& p, const int** begin,
                                             const int** end) const {
  const int v = VertexOfSurfacePoint(p, target_.F(), 1e-9);
  if (v >= 0) {
    *begin = faces_of_vertex_.begin(v);
    *end = faces_of_vertex_.end(v);
  } else {
    *begin = &p.face;
    *end = &p.face + 1;
  }
}

Eigen::Vector3d MappedTriangleOrientation::ReferenceNormal(int f, const SurfaceMap& map) const {
  const Faces& F = source_.F();
  const Faces& TF = target_.F();
  // A target face holding all three mapped corners if there is one (exact for a map that sends
  // the triangle into one face), else the target's smooth vertex-normal field summed over the
  // three mapped corners.
  const int *b0, *e0, *b1, *e1, *b2, *e2;
  FacesOfPoint(map[F(f, 0)], &b0, &e0);
  FacesOfPoint(map[F(f, 1)], &b1, &e1);
  FacesOfPoint(map[F(f, 2)], &b2, &e2);
  int common = -1;
  for (const int* it = b0; it != e0 && common < 0; ++it)
    if (Contains(b1, e1, *it) && Contains(b2, e2, *it)) common = *it;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (common >= 0) {
    n = target_.face_normals().row(common).transpose();
  } else {
    for (int k = 0; k < 3; ++k) {
      const SurfacePoint& p = map[F(f, k)];
      for (int j = 0; j < 3; ++j) n += p.bary(j) * vertex_normals_.row(TF(p.face, j)).transpose();
    }
  }
  const double length = n.norm();
  if (length > 0.0) n /= length;
  return n;
}

MappedTriangleOrientation::State MappedTriangleOrientation::Of(int f, const SurfaceMap& map,
                                                               const Vertices& images,
                                                               double* mapped_area) const {
  const Faces& F = source_.F();
  const Eigen::Vector3d e1 = (images.row(F(f, 1)) - images.row(F(f, 0))).transpose();
  const Eigen::Vector3d e2 = (images.row(F(f, 2)) - images.row(F(f, 0))).transpose();
  const Eigen::Vector3d normal = e1.cross(e2);
  const double area = 0.5 * normal.norm();
  if (mapped_area != nullptr) *mapped_area = area;
  if (!(area > degenerate_ratio_ * source_.face_areas()(f))) return kDegenerate;
  return normal.dot(ReferenceNormal(f, map)) < 0.0 ? kFlipped : kOk;
}

}  // namespace libmatch

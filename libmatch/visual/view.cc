#include "libmatch/visual/view.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {

double SilhouetteArea(const Vertices& V, const Faces& F, const Eigen::Vector3d& direction,
                      int resolution) {
  if (resolution < 2) throw InputError("silhouette: resolution must be at least 2");
  const Eigen::Vector3d d = direction.normalized();
  const Eigen::Vector3d u = d.unitOrthogonal(), w = d.cross(u);
  Eigen::MatrixX2d P(V.rows(), 2);
  for (int i = 0; i < V.rows(); ++i) P.row(i) << V.row(i).dot(u), V.row(i).dot(w);
  const Eigen::RowVector2d lo = P.colwise().minCoeff(), hi = P.colwise().maxCoeff();
  const double side = std::max((hi - lo).maxCoeff(), 1e-300), cell = side / resolution;
  std::vector<char> covered(static_cast<size_t>(resolution) * resolution, 0);
  for (int f = 0; f < F.rows(); ++f) {
    Eigen::Vector2d c[3];
    for (int k = 0; k < 3; ++k) c[k] = ((P.row(F(f, k)) - lo) / cell).transpose();
    const double area =
        (c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x();
    if (std::abs(area) < 1e-12) continue;
    const int x0 =
        std::max(0, static_cast<int>(std::floor(std::min({c[0].x(), c[1].x(), c[2].x()}))));
    const int x1 = std::min(resolution - 1,
                            static_cast<int>(std::floor(std::max({c[0].x(), c[1].x(), c[2].x()}))));
    const int y0 =
        std::max(0, static_cast<int>(std::floor(std::min({c[0].y(), c[1].y(), c[2].y()}))));
    const int y1 = std::min(resolution - 1,
                            static_cast<int>(std::floor(std::max({c[0].y(), c[1].y(), c[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        double b[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector2d e = c[(k + 2) % 3] - c[(k + 1) % 3], q = p - c[(k + 1) % 3];
          b[k] = (e.x() * q.y() - e.y() * q.x()) / area;
        }
        if (b[0] >= 0 && b[1] >= 0 && b[2] >= 0)
          covered[static_cast<size_t>(y) * resolution + x] = 1;
      }
  }
  return static_cast<double>(std::count(covered.begin(), covered.end(), 1)) * cell * cell;
}

RenderView AutomaticView(const std::vector<const TriangleMesh*>& shapes, const RenderView& base) {
  if (shapes.empty()) throw InputError("automatic view: no shapes");
  // Each shape centred and scaled to unit RMS radius.
  std::vector<Vertices> normalised;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const TriangleMesh* shape : shapes) {
    if (shape->num_faces() == 0) throw InputError("automatic view: a shape has no faces");
    Vertices X = shape->V().rowwise() - shape->V().colwise().mean();
    const double rms = std::sqrt(X.squaredNorm() / X.rows());
    if (rms > 0.0) X /= rms;
    covariance += X.transpose() * X / static_cast<double>(X.rows());
    normalised.push_back(std::move(X));
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  // Ascending spread: axis 0 is the thinnest, the texture projection's normal (planar_uv.h). When
  // the next is nearly as thin, the more horizontal of the two (a y-up shape seen from the side).
  Eigen::Vector3d axes[3];
  double areas[3];
  for (int c = 0; c < 3; ++c) {
    axes[c] = eigen.eigenvectors().col(c);
    areas[c] = 0.0;
    for (size_t s = 0; s < shapes.size(); ++s)
      areas[c] += SilhouetteArea(normalised[s], shapes[s]->F(), axes[c]);
  }
  const Eigen::Vector3d spread = eigen.eigenvalues();
  int best = spread(1) < kNearlyAsThin * spread(0) && std::abs(axes[1].y()) < std::abs(axes[0].y())
                 ? 1
                 : 0;
  int largest_area = 0;
  for (int c = 1; c < 3; ++c)
    if (areas[c] > areas[largest_area]) largest_area = c;
  if (areas[largest_area] > kSilhouetteAdvantage * areas[best]) best = largest_area;
  Eigen::Vector3d direction = axes[best];
  Eigen::Index largest;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction(largest) < 0.0) direction = -direction;
  RenderView view = base;
  view.direction = direction;
  view.up = std::abs(direction.y()) > 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
  return view;
}

}  // namespace libmatch

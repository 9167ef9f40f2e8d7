#include "libmatch/init/orientation_operators.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixXd FlattenedOrientationOperators(const Vertices& V, const Faces& F,
                                              const Eigen::MatrixXd& Phi,
                                              const Eigen::MatrixXd& D) {
  if (Phi.rows() != V.rows() || D.rows() != V.rows())
    throw InputError("orientation operators: basis (" + std::to_string(Phi.rows()) +
                     " rows) and descriptors (" + std::to_string(D.rows()) +
                     " rows) must have one row per vertex (" + std::to_string(V.rows()) + ")");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw InputError("orientation operators: face index out of range");
  const Eigen::Index k = Phi.cols(), nf = F.rows(), d = D.cols();
  // Per face: the area and the gradients of the three hat functions, q_i = n × e_i / (2·area)
  // with e_i the edge opposite corner i (anticlockwise), so that ∇u = Σ_i u_i q_i.
  Eigen::VectorXd area = Eigen::VectorXd::Zero(nf);
  std::vector<Eigen::Matrix3d> q(nf, Eigen::Matrix3d::Zero());  // column i = q_i
  std::vector<Eigen::Vector3d> normal(nf, Eigen::Vector3d::Zero());
  Eigen::MatrixXd Phi_bar(nf, k);  // the basis averaged over each face's corners
  for (Eigen::Index t = 0; t < nf; ++t) {
    const Eigen::Vector3d x0 = V.row(F(t, 0)), x1 = V.row(F(t, 1)), x2 = V.row(F(t, 2));
    Phi_bar.row(t) = (Phi.row(F(t, 0)) + Phi.row(F(t, 1)) + Phi.row(F(t, 2))) / 3.0;
    const Eigen::Vector3d N = (x1 - x0).cross(x2 - x0);
    const double twice_area = N.norm();
    if (!(twice_area > 0.0)) continue;  // degenerate: no gradient, no contribution
    area(t) = 0.5 * twice_area;
    normal[t] = N / twice_area;
    const Eigen::Vector3d e[3] = {x2 - x1, x0 - x2, x1 - x0};
    for (int i = 0; i < 3; ++i) q[t].col(i) = normal[t].cross(e[i]) / twice_area;
  }
  Eigen::MatrixXd out(k * k, d);
  // Descriptors in blocks, so that one product Φ̄ᵀ·[W_1 … W_b] forms b operators at once while the
  // #F×(k·b) block stays small.
  const Eigen::Index block = std::max<Eigen::Index>(1, std::min<Eigen::Index>(d, 8));
  Eigen::MatrixXd W(nf, k * block);
  for (Eigen::Index start = 0; start < d; start += block) {
    const Eigen::Index b = std::min(block, d - start);
    for (Eigen::Index j = 0; j < b; ++j) {
      const Eigen::Index col = start + j;
      for (Eigen::Index t = 0; t < nf; ++t) {
        if (area(t) == 0.0) {
          W.block(t, j * k, 1, k).setZero();
          continue;
        }
        const Eigen::Vector3d f(D(F(t, 0), col), D(F(t, 1), col), D(F(t, 2), col));
        const Eigen::Vector3d rotated = normal[t].cross(q[t] * f);  // n × ∇f
        // ⟨n × ∇f, ∇φ_m⟩ = Σ_i φ_m(corner i) ⟨n × ∇f, q_i⟩, times the face area.
        const Eigen::Vector3d c = area(t) * (q[t].transpose() * rotated);
        W.block(t, j * k, 1, k) =
            c(0) * Phi.row(F(t, 0)) + c(1) * Phi.row(F(t, 1)) + c(2) * Phi.row(F(t, 2));
      }
    }
    const Eigen::MatrixXd O = Phi_bar.transpose() * W.leftCols(k * b);  // k×(k·b)
    for (Eigen::Index j = 0; j < b; ++j)
      out.col(start + j) = Eigen::Map<const Eigen::VectorXd>(O.data() + j * k * k, k * k);
  }
  return out;
}

}  // namespace libmatch

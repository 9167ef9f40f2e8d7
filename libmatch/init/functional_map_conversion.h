// Conversions between a functional map C_AB (k_B×k_A, see functional_map.h) and point-to-point
// maps B → A. A point y of B goes to the point x of A whose embedding Φ_A(x)·C_ABᵀ is nearest to
// Φ_B(y): the adjoint conversion, which for an orthogonal C is the same as matching Φ_B(y)·C_AB
// against Φ_A(x).
#pragma once

#include <Eigen/Core>

#include "libmatch/init/laplace_spectrum.h"
#include "libmatch/mesh/surface_map.h"

namespace libmatch {

// Phi_A #V_A×k_A, Phi_B #V_B×k_B (leading eigenvectors), C_AB k_B×k_A.
// Returns #V_B vertex ids of A.
Eigen::VectorXi VertexMapFromFunctionalMap(const Eigen::MatrixXd& C_AB,
                                           const Eigen::MatrixXd& Phi_A,
                                           const Eigen::MatrixXd& Phi_B);

// As above, then each vertex y of B is refined from its nearest vertex of A to the nearest point of
// the embedded triangles around that vertex (F_A #F_A×3): one SurfacePoint on A per vertex of B.
SurfaceMap SurfaceMapFromFunctionalMap(const Eigen::MatrixXd& C_AB, const Eigen::MatrixXd& Phi_A,
                                       const Eigen::MatrixXd& Phi_B, const Faces& F_A);

// Face refinement only: vertex y of B goes to the nearest point of the embedded triangles of A
// (embedding Φ_A·C_ABᵀ) incident to vertex T_BA(y) (#V_B ids of A, e.g. from ZoomOut).
SurfaceMap RefineVertexMapToSurfacePoints(const Eigen::MatrixXd& C_AB, const Eigen::MatrixXd& Phi_A,
                                          const Eigen::MatrixXd& Phi_B, const Faces& F_A,
                                          const Eigen::VectorXi& T_BA);
// The same with the embedding already computed: embedded_A = Φ_A·C_ABᵀ (#V_A×k_B).
SurfaceMap RefineVertexMapToSurfacePoints(const Eigen::MatrixXd& embedded_A,
                                          const Eigen::MatrixXd& Phi_B, const Faces& F_A,
                                          const Eigen::VectorXi& T_BA);

// The functional map k_B×k_A induced by a vertex map T_BA (#V_B ids of A): C = Φ_BᵀM_B Φ_A[T_BA],
// the pull-back of A's first k_A basis functions expressed in B's first k_B.
Eigen::MatrixXd FunctionalMapFromVertexMap(const Eigen::VectorXi& T_BA, const LaplaceSpectrum& A,
                                           const LaplaceSpectrum& B, int k_A, int k_B);

// FunctionalMapFromVertexMap (k×k, both bases of size k) for a sequence of vertex maps and
// growing k, as ZoomOut needs it: each Update reuses the previous map's k×k block, so a step
// k → k′ whose map differs from the previous one in c vertices costs c·k² for the old block and
// ≈ 2·#V_B·(k + k′) for the new rows and columns instead of #V_B·k′². Equal to the direct product
// to round-off (a different summation order). A and B must outlive the object.
class InducedFunctionalMaps {
 public:
  InducedFunctionalMaps(const LaplaceSpectrum& A, const LaplaceSpectrum& B) : A_(A), B_(B) {}
  // T_BA  #V_B ids of A. Returns C (k×k), valid until the next call.
  const Eigen::MatrixXd& Update(const Eigen::VectorXi& T_BA, int k);

 private:
  const LaplaceSpectrum& A_;
  const LaplaceSpectrum& B_;
  Eigen::VectorXi T_BA_;  // the map C_ was induced by (empty before the first Update)
  Eigen::MatrixXd C_;
};

// The same for a map to surface points (map_BA: one point of A per vertex of B, F_A #F_A×3): A's
// basis functions are interpolated at each point.
Eigen::MatrixXd FunctionalMapFromSurfaceMap(const SurfaceMap& map_BA, const Faces& F_A,
                                            const LaplaceSpectrum& A, const LaplaceSpectrum& B,
                                            int k_A, int k_B);

// Closest point to q on the triangle (a, b, c) in any dimension (row vectors of one length):
// barycentric weights (wa, wb, wc), non-negative and summing to 1. Contiguous rows (e.g. of a
// row-major matrix) bind without a copy; the computation itself allocates nothing.
Eigen::Vector3d ClosestPointOnTriangleBarycentric(const Eigen::Ref<const Eigen::RowVectorXd>& q,
                                                  const Eigen::Ref<const Eigen::RowVectorXd>& a,
                                                  const Eigen::Ref<const Eigen::RowVectorXd>& b,
                                                  const Eigen::Ref<const Eigen::RowVectorXd>& c);

}  // namespace libmatch

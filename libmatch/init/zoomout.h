// ZoomOut (Melzi et al. 2019): refine a functional map by spectral upsampling — alternate the
// point-to-point conversion and the functional map it induces while the basis grows from k₀ to k₁.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "libmatch/init/laplace_spectrum.h"

namespace libmatch {

struct ZoomOutOptions {
  int k_end = 100;  // final basis size on both meshes (≤ each spectrum's size)
  int step = 1;     // basis growth per iteration
  // true: every iteration's conversion is an exact k-d tree search. false (needs the neighbours of
  // A): the first is exact, later ones descend the mesh graph of A from the previous iteration's
  // answer (NearestRowsByGraphDescent) — the embedding changes little per step, so this finds
  // the same vertex almost always at a fraction of the cost.
  bool exact_nearest = false;
};

// Landmark guidance for the point-to-point steps (optional). Each step matches the rows of
// [Φ_A C_ABᵀ | features_A] against [Φ_B | features_B] instead of the spectral embeddings alone, so
// extra coordinates that agree between the meshes (e.g. scaled distances to corresponding
// landmarks) pull every vertex towards the right side of a symmetric shape; then each pinned pair
// (vertex a of A, vertex b of B) is set to b ↦ a. The induced functional maps follow.
struct ZoomOutGuidance {
  Eigen::MatrixXd features_A;               // #V_A×m, or empty (no extra coordinates)
  Eigen::MatrixXd features_B;               // #V_B×m, the same m columns in the same order
  std::vector<std::pair<int, int>> pinned;  // (vertex of A, vertex of B)
};

struct ZoomOutResult {
  Eigen::MatrixXd C_AB;        // k_end×k_end refined functional map A → B
  Eigen::VectorXi map_BA;      // #V_B vertex ids of A from the last iteration
  Eigen::MatrixXd embedded_A;  // #V_A×k_end Φ_A·C_ABᵀ, the embedding the last iteration matched
};

// C0_AB  k×k square initial map (k ≤ k_end). A and B hold at least k_end eigenpairs.
// neighbours_A: one-ring of every vertex of A (VertexNeighbours), needed unless exact_nearest.
// guidance: optional, see ZoomOutGuidance (throws InputError on mismatched sizes or ids).
ZoomOutResult ZoomOut(const Eigen::MatrixXd& C0_AB, const LaplaceSpectrum& A,
                      const LaplaceSpectrum& B, const ZoomOutOptions& options = {},
                      const std::vector<std::vector<int>>* neighbours_A = nullptr,
                      const ZoomOutGuidance* guidance = nullptr);

}  // namespace libmatch

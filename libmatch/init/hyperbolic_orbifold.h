// Hyperbolic orbifold Tutte embeddings (HOT; Aigerman & Lipman, SIGGRAPH Asia 2016) and the
// bijective initial maps they induce between two closed genus-0 meshes with n ≥ 3 landmark pairs.
//
// The orbifold: the sphere with n cones of order p (cone angle 2π/p), p the smallest order that
// makes it hyperbolic (n = 3: p = 4; n = 4: p = 3; n ≥ 5: p = 2, as in the reference, whose cones
// all have angle π). It is the double of the regular hyperbolic n-gon with interior angles π/p.
// Cut along c1 → c2 → … → cn it unfolds into the (2n−2)-gon Π = P ∪ σP (P the n-gon, σ the
// reflection in its side cn c1): counter-clockwise v1 … vn, then σv_{n−1} … σv2. The copy of
// side s (v_s v_{s+1}) is glued to it by g_s = σ ∘ ρ_s (ρ_s the reflection in that side), an
// orientation-preserving isometry; the g_s generate a discrete group tiling the hyperbolic plane by
// Π.
//
// The embedding: the mesh is cut through the cones (cone_cut.h), cones and their copies are pinned
// at the vertices of Π, every other vertex is the weighted hyperbolic centroid of its neighbours
// (Σ_j w_ij log_x_i(x_j) = 0, positive symmetric weights: mean-value by default, see TutteWeights),
// and the two sides of each cut segment satisfy x_copy = g_s(x_original) — the seams are free.
// Points are kept on the hyperboloid model {X ∈ R³: −X0² + X1² + X2² = −1, X0 > 0}, where the
// isometries are linear (Lorentz matrices) and the centroid condition reads
//   Σ_j w̃_ij X_j = (Σ_j w̃_ij cosh d_ij) X_i,   w̃_ij = w_ij d_ij / sinh d_ij,
// so each iteration is one sparse linear solve with the coefficients of the previous iterate
// (the first one, all d = 0, is the linear "pseudo-Tutte" of the homogeneous coordinates).
// A part crushed towards a cone (a protrusion whose tip is a cone ends within ~1e-13 of its
// corner) is solved in the corner's chart (coordinates after the boost that centres the corner),
// with distances computed without cancellation, so it stays resolved and unflipped.
//
// The map: every vertex of one embedding is moved into the other's tile by an element of the
// group (identity first, then the tiles around Π) and located in a triangle there, in the chart
// of that triangle (rotations about a corner are kept exact between charts); barycentric
// coordinates are those of the hyperboloid point in the cone over the triangle, which isometries
// preserve. Landmarks map exactly onto their partners.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "libmatch/init/landmarks.h"
#include "libmatch/init/protrusion_cones.h"
#include "libmatch/init/spectral_init.h"  // InitialMaps
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// The cut-open orbifold Π for n cones (n ≥ 3).
struct HyperbolicOrbifold {
  int num_cones = 0;
  int cone_order = 2;                    // p: every cone angle is 2π/p
  std::vector<Eigen::Vector3d> corners;  // 2n−2 hyperboloid points: v1 … vn, then σv_{n−1} … σv2
  std::vector<Eigen::Matrix3d>
      gluings;  // n−1 Lorentz matrices g_s: copy = g_s · original on side s
  // Position of cone s (0-based, cut order) on the original side, and of its copy.
  const Eigen::Vector3d& cone(int s) const { return corners[s]; }
  const Eigen::Vector3d& cone_copy(int s) const { return corners[2 * num_cones - 2 - s]; }
};
HyperbolicOrbifold MakeHyperbolicOrbifold(int num_cones);

// Group elements h whose tile h(Π) shares at least a corner with Π (identity first): a point of
// one embedding lies in the other's tile after one of them.
std::vector<Eigen::Matrix3d> NeighbourTiles(const HyperbolicOrbifold& orbifold);

// Minkowski inner product −a0 b0 + a1 b1 + a2 b2 and hyperbolic distance of hyperboloid points.
double MinkowskiDot(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
double HyperbolicDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Positive edge weights of the Tutte equations. kMeanValue (default): Floater's mean-value
// weights, symmetrised; kCotangent: ½(cot α + cot β) raised to min_weight (the reference's
// choice); kUniform: 1 per edge. Mean-value weights gave lower errors and far fewer degenerate
// mapped triangles than cotangents on FAUST_r and TOSCA (measured when HOT was written; the
// figures are no longer in BENCHMARKS.md).
enum class TutteWeights { kCotangent, kMeanValue, kUniform };

struct HyperbolicTutteOptions {
  TutteWeights weights = TutteWeights::kMeanValue;
  int max_iterations = 40;
  double tolerance = 1e-9;   // stop when no vertex moved farther (hyperbolic distance)
  double min_weight = 1e-2;  // cotangent edge weights below this are raised to it (positivity)
};

struct HyperbolicEmbedding {
  Eigen::MatrixX3d X;  // #V_cut×3 hyperboloid positions of the cut mesh's vertices
  // The same positions in charts, which resolve parts squeezed towards a cone: chart(i) = 0 is the
  // model itself, 1 + c the boost centred at corner c of Π (X = Boost(corner c) · Y). Y keeps
  // full relative precision within ~1e-13 of a corner, where X keeps a few digits.
  Eigen::MatrixX3d Y;               // #V_cut×3
  Eigen::VectorXi chart;            // #V_cut
  Faces cut_faces;                  // #F×3, face f of the input with its vertices in the cut mesh
  Eigen::VectorXi original_vertex;  // #V_cut: input vertex of each cut vertex (first #V: itself)
  std::vector<int> cones;           // input vertex ids, in cut order
  std::vector<int> cut_path;        // input vertex ids along the cut
  int iterations = 0;               // linear solves done
  double last_step =
      0.0;  // largest vertex move of the last iteration / that vertex's shortest edge
  // #V_cut×2 positions in the Poincaré disk (X1, X2)/(1 + X0) and the Klein disk (X1, X2)/X0.
  Eigen::MatrixX2d Poincare() const;
  Eigen::MatrixX2d Klein() const;
};

// Throws InputError unless the mesh is closed, connected, genus 0 and the cones (in the cut order
// used) are n ≥ 3 distinct, pairwise non-adjacent vertices; SolveError if a solve fails.
HyperbolicEmbedding HyperbolicTutteEmbedding(const TriangleMesh& mesh,
                                             const std::vector<int>& cones,
                                             const HyperbolicTutteOptions& options = {});

// Signed areas of the embedded triangles in the Klein model, where geodesic triangles are
// straight (#F); all positive for an orientation-preserving injective embedding.
Eigen::VectorXd HyperbolicSignedAreas(const HyperbolicEmbedding& embedding);

// The map from mesh A to mesh B (embedded with corresponding cones in the same order): one
// SurfacePoint on B per vertex of A. `located_outside` (optional) counts vertices found in no
// triangle of any candidate tile (then placed at the nearest one by barycentric score).
SurfaceMap ComposeHyperbolicEmbeddings(const HyperbolicEmbedding& A, const HyperbolicEmbedding& B,
                                       int num_vertices_A, int* located_outside = nullptr);

// The order in which the cut visits the cones: a shortest closed tour through them (edge-path
// distances on `mesh`; exact for n ≤ 12, 2-opt beyond) opened at its longest leg, as the
// reference does, so the cut is short. Returns indices into `cones`.
std::vector<int> ConeCutOrder(const TriangleMesh& mesh, const std::vector<int>& cones);

struct HotInitOptions {
  HyperbolicTutteOptions tutte;
  // Extra cones at matched protrusion tips far from the landmarks (protrusion_cones.h); on by
  // default. Off: the landmarks are the only cones.
  ProtrusionConeOptions protrusion_cones;
  std::string source_name = "source", target_name = "target";  // for error messages
};

struct HotInitReport {
  ProtrusionMatch protrusions;  // the extra cones used (empty when disabled or none found)
  int num_cones = 0;            // landmarks + extra cones
};

// Both directions from all landmark pairs (n ≥ 3) as cones, plus the matched protrusion tips
// (options.protrusion_cones), ordered by ConeCutOrder on the source. Every landmark maps exactly
// onto its partner either way. spectral_guide: the select-guided spectral maps when the caller
// has them already (hot_or_spectral), else they are computed if the guided tip matching needs them.
InitialMaps HotInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                           const LandmarkPairs& landmarks, const HotInitOptions& options = {},
                           HotInitReport* report = nullptr,
                           const InitialMaps* spectral_guide = nullptr);

}  // namespace libmatch

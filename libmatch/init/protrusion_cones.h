// Automatic extra cones for the hyperbolic orbifold Tutte maps (hyperbolic_orbifold.h): the tips
// of protrusions far from every landmark, matched between the two meshes.
//
// Why: a Tutte/harmonic embedding squeezes a part without a cone exponentially in its length (an
// arm with no landmark ends below 1e-15 of the disk), and the two meshes squeeze it differently,
// so the part maps to the wrong place. A cone at the part's tip keeps it open.
//
// Tips: f = edge-path distance to the nearest landmark, in units of √(mesh area). A tip is a local
// maximum of f whose prominence (0-dimensional persistence of the superlevel sets: f at the
// maximum minus f at the saddle where its region joins a higher one; f itself for the global
// maximum) is large. Matching: each tip is described by its (normalised) distances to the L
// landmarks; source and target tips are paired by the assignment of least total relative
// descriptor difference, a pair only when that difference is below `max_mismatch` (an unmatched
// tip adds no cone). Because the descriptor names the landmarks, the left and the right hand are
// told apart whenever the landmarks are not themselves symmetric.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "libmatch/init/landmarks.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct ProtrusionTip {
  int vertex = -1;
  double height = 0.0;      // f at the tip (distance to the nearest landmark / √area)
  double prominence = 0.0;  // persistence of the maximum, same units
};

// Local maxima of f = min_l to_landmarks(v, l) / √area with prominence ≥ min_prominence, most
// prominent first. to_landmarks: #V×L edge-path distances (LandmarkEdgeDistances).
std::vector<ProtrusionTip> ProtrusionTips(const TriangleMesh& mesh,
                                          const Eigen::MatrixXd& to_landmarks,
                                          double min_prominence);

struct ProtrusionConeOptions {
  bool enabled = true;
  // A pair needs prominence ≥ min_prominence on at least one mesh and ≥ half of it on the other
  // (so a tip just below the threshold on one shape still finds its partner).
  double min_prominence = 0.15;
  // Largest ‖d_s − d_t‖ / max(‖d_s‖, ‖d_t‖) of the tips' landmark-distance descriptors.
  double max_mismatch = 0.2;
  int max_tips = 8;  // per mesh, the most prominent
  // With a guide (MatchGuidedProtrusionTips): the largest guide distance of a pair, the mean of
  // d̃(P(s), t) and d(Q(t), s) in √area units (edge paths; P, Q the guide's vertex maps).
  double max_guide_distance = 0.15;
  // With a guide: the least edge-path distance between two tip cones on either mesh (√area units).
  double min_tip_separation = 0.25;
  // HotInitialMaps (hyperbolic_orbifold.h): the pairs arbitrated by the landmark-guided spectral
  // maps (MatchGuidedProtrusionTips; SelectSpectralInitialMaps over DefaultGuidanceCandidates, as
  // landmark guidance `select`), computed only when both meshes have candidate tips. Off: by the
  // landmark distances alone.
  bool spectral_guide = true;
};

struct ProtrusionMatch {
  std::vector<std::pair<int, int>> pairs;  // (source vertex, target vertex), new cones
  std::vector<double> mismatch;            // per pair
  std::vector<double> guide_distance;      // per pair, when guided (else empty)
  int source_tips = 0, target_tips = 0;    // candidates found (prominence ≥ half the threshold;
                                           // guided: a quarter, in the first round)
};

// Tips of both meshes and their matching. Tips adjacent to a landmark (or to another tip) are
// dropped, so landmarks plus pairs are valid, non-adjacent cones.
ProtrusionMatch MatchProtrusionTips(const TriangleMesh& source, const TriangleMesh& target,
                                    const LandmarkPairs& landmarks,
                                    const ProtrusionConeOptions& options = {});

// An independent pair of maps that arbitrates the matching, as nearest vertices of the images:
// forward #V (source vertex → target vertex), backward #Ṽ (target vertex → source vertex).
struct ProtrusionGuide {
  Eigen::VectorXi forward, backward;
};

// The matching arbitrated by a guide, for when the landmark distances cannot tell tips apart (a
// pair of legs far below every landmark: the crotch and either foot are about equally far from
// each landmark, and the farthest point is the crotch on one shape and a foot on the other). In
// rounds: each pairs the tips that are each other's nearest by the guide distance, when that is
// below max_guide_distance, their mismatch below max_mismatch and their prominence ≥
// min_prominence on one mesh and ≥ a quarter of it on the other, closest first and each at least
// min_tip_separation from the tip cones made before (not two peaks of one hand); the pairs join the
// landmarks as cones for the next round's prominences and descriptors, so a protrusion hidden
// behind a near-equal peak (the second leg) stands out once its neighbour is a cone. Later rounds
// draw only on the first round's tips (those of the landmarks alone): a cone makes new maxima
// around itself (half-way along the arm whose end it is), which are no features. make_guide is
// called only when both meshes have candidate tips (a guide may be costly: spectral maps).
ProtrusionMatch MatchGuidedProtrusionTips(const TriangleMesh& source, const TriangleMesh& target,
                                          const LandmarkPairs& landmarks,
                                          const std::function<ProtrusionGuide()>& make_guide,
                                          const ProtrusionConeOptions& options = {});

}  // namespace libmatch

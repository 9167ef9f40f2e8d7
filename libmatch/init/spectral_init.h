// Spectral initial maps from landmarks: a functional map fitted to wave-kernel descriptors and
// landmark-centred wave kernel maps, refined by ZoomOut, converted to surface points — in both
// directions. Works for any genus; landmarks fix orientation and break intrinsic symmetries.
#pragma once

#include <vector>

#include "libmatch/init/functional_map.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/init/laplace_spectrum.h"
#include "libmatch/init/map_pair_choice.h"
#include "libmatch/init/zoomout.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct SpectralInitOptions {
  int num_eigs_fmap = 35;  // size of the fitted functional map
  bool zoomout = true;     // false: convert the fitted map directly (no refinement)
  int zoomout_start = 20;  // ZoomOut starts from the leading block of the fitted map
  int zoomout_end = 150;   // and grows the basis to this size (150, step 2: BENCHMARKS.md)
  int zoomout_step = 2;
  int num_wks_energies = 100;  // energies of the WKS and of each landmark's wave kernel map
  int descriptor_stride = 5;   // keep every n-th energy as a descriptor (fewer, less redundant)
  FunctionalMapOptions fmap;
  // Landmark guidance of ZoomOut (all off by default). landmark_distance_weight w > 0: every
  // point-to-point step also compares w·(edge-path distance to each landmark) on the unit-area
  // meshes, so that a vertex goes to a place about as far from each partner landmark as it is
  // from its own: this keeps parts of an intrinsically symmetric or non-isometric shape
  // (wings, arms, plier handles) on the side the landmarks say. pin_landmarks: every landmark
  // vertex maps exactly onto its partner vertex.
  double landmark_distance_weight = 0.0;
  // Divide each landmark's distance column by its area-weighted mean before weighting, so that
  // parts stretched differently on the two shapes (a long fuselage against a short one) still
  // agree in relative terms.
  bool normalize_landmark_distances = false;
  // Extrinsic guidance (off by default; for shapes in comparable poses, e.g. rigid objects):
  // w > 0 rigidly aligns one unit-area mesh to the other by the landmark positions (Kabsch, no
  // reflection; ≥ 3 landmarks not on one line) and appends w·(aligned vertex positions) to the
  // embeddings of ZoomOut's point-to-point steps. Separates intrinsic twins (the top and bottom
  // of a thin wing) that no intrinsic quantity can.
  double landmark_position_weight = 0.0;
  bool pin_landmarks = false;
  // Final conversion to points inside triangles (true) or to target vertices (false).
  bool refine_to_surface_points = true;
  LaplaceSpectrumOptions spectrum;
};

// Maps in both directions between two meshes.
struct InitialMaps {
  SurfaceMap forward;   // P: one point on the target per source vertex
  SurfaceMap backward;  // Q: one point on the source per target vertex
};

// Both meshes are scaled to unit area internally (the maps do not depend on it). Landmarks are
// checked (CheckLandmarks); at least one pair is required. Throws InputError on bad input,
// SolveError if an eigen-solve fails.
InitialMaps SpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks,
                                const SpectralInitOptions& options = {});

// Automatic choice among several settings (e.g. guidance off, moderate, strong) by criteria of
// the inputs only (ChooseMapPair, map_pair_choice.h): candidates whose maps flip most mapped
// triangles are refused (mirrored: the landmarks lie near a mirror plane of the shape), the others
// ranked by the round-trip error ‖Q P X̃ − X̃‖ + ‖P Q X − X‖ (ComputeReversibility, unit-area
// norms) penalised by their flipped fraction. A pair of maps that is wrong on a symmetric or
// misaligned part rarely stays consistent in both directions; one that is mirrored can.
struct SpectralSelection {
  InitialMaps maps;                       // the chosen candidate's maps
  int chosen = 0;                         // its index in `candidates`
  std::vector<double> round_trips;        // one per candidate
  std::vector<double> flipped_fractions;  // one per candidate (MapPairScore)
};
// candidates: at least one; they must need the same number of eigenpairs (the spectra are computed
// once). Throws InputError on an empty list, bad candidates or different spectrum sizes. The
// criterion compares similar settings; it favours collapsed maps (e.g. a tiny functional map
// without ZoomOut), so do not offer those as candidates. choice.mirrored_fraction = 1 and
// flip_penalty = 0 restore the round trip alone.
SpectralSelection SelectSpectralInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                            const LandmarkPairs& landmarks,
                                            const std::vector<SpectralInitOptions>& candidates,
                                            const MapPairChoiceOptions& choice = {});
// The three candidates measured on SHREC'07 (BENCHMARKS.md): guidance off; distances 3
// (normalised) + positions 10 + pins; distances 10 (normalised) + positions 30 + pins.
std::vector<SpectralInitOptions> DefaultGuidanceCandidates(const SpectralInitOptions& base = {});

// The parts of SpectralInitialMaps, for callers that keep the spectra (e.g. to try several
// landmark sets). A mesh prepared for spectral matching: spectrum of its unit-area copy with
// enough eigenpairs for the options, its faces and vertex one-rings.
struct SpectralShape {
  LaplaceSpectrum spectrum;
  Vertices V;  // #V×3 positions of the unit-area copy (for landmark distances)
  Faces F;
  std::vector<std::vector<int>> neighbours;
};
SpectralShape PrepareSpectralShape(const TriangleMesh& mesh,
                                   const SpectralInitOptions& options = {});

// The map from shape B to shape A: one SurfacePoint on A per vertex of B. landmarks_AB pairs
// (vertex of A, vertex of B).
SurfaceMap SpectralMapBA(const SpectralShape& A, const SpectralShape& B,
                         const LandmarkPairs& landmarks_AB,
                         const SpectralInitOptions& options = {});

// The second half of SpectralMapBA for any starting functional map: ZoomOut from C0_AB (k0×k0,
// k0 ≤ options.zoomout_end) to options.zoomout_end with the options' landmark guidance and pins,
// then the surface-point refinement (or vertices, as the options say). Refines another
// initializer's map once it is expressed as a functional map (FunctionalMapFromSurfaceMap).
// extra: optional further ZoomOut features (appended after the options' ones) and pins.
SurfaceMap ZoomOutMapBA(const SpectralShape& A, const SpectralShape& B,
                        const Eigen::MatrixXd& C0_AB, const LandmarkPairs& landmarks_AB,
                        const SpectralInitOptions& options = {},
                        const ZoomOutGuidance* extra = nullptr);

}  // namespace libmatch

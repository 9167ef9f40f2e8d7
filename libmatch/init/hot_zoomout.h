// HOT refined by ZoomOut: the hyperbolic orbifold Tutte maps (globally right — every landmark hits
// its partner, no part swapped — but locally distorted by the embedding) are read as functional
// maps in the Laplace bases of both meshes and refined by ZoomOut exactly as the spectral
// initializer refines its fitted map, in both directions. ZoomOut keeps the low frequencies that
// HOT got right and replaces HOT's local stretch by a near-isometric alignment of the bases.
#pragma once

#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/landmarks.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct HotZoomOutOptions {
  // w > 0: every ZoomOut point-to-point step also compares w·(position on the other unit-area
  // mesh): of each vertex's HOT image on one side, of the candidate vertex on the other. It keeps
  // ZoomOut near HOT's globally right layout (a part cannot drift to where HOT did not put it)
  // while the spectral embedding fixes HOT's local stretch. 0: ZoomOut from HOT's map alone,
  // which on TOSCA falls back into the spectral initializer's wrong regions; 30 measured best
  // (10 and 100 worse; BENCHMARKS.md, "HOT initial maps").
  double anchor_weight = 30.0;
};

// hot: the HOT maps to start from (HotInitialMaps; n ≥ 3 landmarks, closed genus-0 meshes).
// spectral: the ZoomOut schedule — the functional map taken from HOT's map has size
// zoomout_start, grown to zoomout_end by zoomout_step — with the landmark guidance and pins and the
// final surface-point refinement of SpectralInitOptions (fmap_size and the descriptors are
// unused; zoomout must be true). Throws InputError on bad input (as HotInitialMaps and
// SpectralInitialMaps do), SolveError if a solve fails.
InitialMaps HotZoomOutInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                  const LandmarkPairs& landmarks, const HotInitOptions& hot = {},
                                  const SpectralInitOptions& spectral = {},
                                  const HotZoomOutOptions& options = {},
                                  HotInitReport* report = nullptr);

}  // namespace libmatch

// The nearest-point initial maps: optionally align the source rigidly to the target (landmarks,
// ICP, or landmarks then ICP), then send every vertex to the closest point of the other surface.
// Good for pairs in similar poses; the spectral initializer handles the rest.
#pragma once

#include "libmatch/init/landmarks.h"
#include "libmatch/init/rigid_alignment.h"
#include "libmatch/init/spectral_init.h"  // InitialMaps
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

enum class RigidAlignmentMethod {
  kNone,              // the meshes are already in one frame
  kLandmarks,         // Kabsch on the landmark positions (≥ 3 pairs)
  kIcp,               // ICP from the principal axes (no landmarks needed)
  kLandmarksThenIcp,  // Kabsch, then ICP from there
};

struct NearestInitOptions {
  RigidAlignmentMethod alignment = RigidAlignmentMethod::kIcp;
  IcpOptions icp;  // icp.allow_reflection also governs the landmark fit
  // Scale both meshes to unit area about their centroids before aligning (DESIGN §2); off only
  // when the inputs are already in one frame and size (alignment kNone).
  bool normalize_area = true;
};

struct NearestInitResult {
  InitialMaps maps;
  RigidTransform alignment;  // unit-area source frame → unit-area target frame (if normalised)
  IcpReport icp;             // filled when ICP ran
};

// Throws InputError for bad landmarks (when the method uses them) or empty meshes.
NearestInitResult NearestInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                     const LandmarkPairs& landmarks,
                                     const NearestInitOptions& options = {});

}  // namespace libmatch

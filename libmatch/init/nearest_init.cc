#include "libmatch/init/nearest_init.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

NearestInitResult NearestInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                     const LandmarkPairs& landmarks,
                                     const NearestInitOptions& options) {
  if (source.num_faces() == 0 || target.num_faces() == 0)
    throw InputError("nearest init: a mesh has no faces");
  const bool uses_landmarks = options.alignment == RigidAlignmentMethod::kLandmarks ||
                              options.alignment == RigidAlignmentMethod::kLandmarksThenIcp;
  if (uses_landmarks) CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  Similarity to_unit_s, to_unit_t;  // identity unless normalising
  if (options.normalize_area) {
    to_unit_s = UnitAreaSimilarity(source);
    to_unit_t = UnitAreaSimilarity(target);
  }
  const TriangleMesh S = source.WithVertices(to_unit_s.Apply(source.V()));
  const TriangleMesh T = target.WithVertices(to_unit_t.Apply(target.V()));
  NearestInitResult result;
  switch (options.alignment) {
    case RigidAlignmentMethod::kNone:
      break;
    case RigidAlignmentMethod::kLandmarks:
      result.alignment = AlignByLandmarks(S.V(), T.V(), landmarks, options.icp.allow_reflection);
      break;
    case RigidAlignmentMethod::kIcp:
      result.alignment = AlignIcp(S, T, options.icp, &result.icp);
      break;
    case RigidAlignmentMethod::kLandmarksThenIcp:
      result.alignment =
          RefineIcp(S, T, AlignByLandmarks(S.V(), T.V(), landmarks, options.icp.allow_reflection),
                    options.icp);
      break;
  }
  const Vertices aligned_source = result.alignment.Apply(S.V());
  result.maps.forward = ProjectOnce(aligned_source, T.V(), T.F());
  result.maps.backward = ProjectOnce(T.V(), aligned_source, S.F());
  return result;
}

}  // namespace libmatch

#include "libmatch/driver/initial_maps.h"

#include <cstdio>
#include <string>
#include <vector>

#include "libmatch/init/initial_maps.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

RigidAlignmentMethod Alignment(const std::string& name) {
  if (name == "none") return RigidAlignmentMethod::kNone;
  if (name == "landmarks") return RigidAlignmentMethod::kLandmarks;
  if (name == "icp") return RigidAlignmentMethod::kIcp;
  return RigidAlignmentMethod::kLandmarksThenIcp;  // "landmarks+icp" (the config checks the name)
}

}  // namespace

LandmarkPairs ConfiguredLandmarks(const MatchConfig& config, const TriangleMesh& source,
                                  const TriangleMesh& target) {
  const InitialMapConfig& c = config.initial_map;
  if (c.method == "map_file" || c.method == "vertex_map") return {};
  LandmarkPairs lm;
  if (!c.landmarks.empty()) {
    lm.pairs = ReadLandmarkPairs(c.landmarks, source.num_vertices(), target.num_vertices());
  } else if (!c.source_landmarks.empty() || !c.target_landmarks.empty()) {
    if (c.source_landmarks.empty() || c.target_landmarks.empty())
      throw InputError("initial_map: source_landmarks and target_landmarks go together");
    const std::vector<int> a = ReadVts(c.source_landmarks, source.num_vertices());
    const std::vector<int> b = ReadVts(c.target_landmarks, target.num_vertices());
    if (a.size() != b.size())
      throw InputError(c.source_landmarks + " and " + c.target_landmarks + " have " + std::to_string(a.size()) +
                       " and " + std::to_string(b.size()) + " lines; line k must correspond to line k");
    std::vector<int> lines = c.landmark_lines;
    if (lines.empty())
      for (size_t k = 0; k < a.size(); ++k) lines.push_back(static_cast<int>(k));
    for (int k : lines) {
      if (k < 0 || k >= static_cast<int>(a.size()))
        throw InputError("initial_map.landmark_lines: line " + std::to_string(k) + " is outside [0, " +
                         std::to_string(a.size()) + ")");
      lm.pairs.emplace_back(a[k], b[k]);
    }
  }
  return lm;
}

InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target) {
  return BuildInitialMaps(config, source, target, ConfiguredLandmarks(config, source, target));
}

InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target, const LandmarkPairs& landmarks) {
  const InitialMapConfig& c = config.initial_map;
  const int threads = config.threads;
  InitialMapPair maps;
  if (c.method == "map_file") {
    maps.P = ReadSurfaceMap(c.file, source.num_vertices(), target.num_vertices(), target.num_faces());
    maps.Q = c.reverse_file.empty()
                 ? ProjectOnce(target.V(), source.V(), source.F(), threads)
                 : ReadSurfaceMap(c.reverse_file, target.num_vertices(), source.num_vertices(), source.num_faces());
    maps.description = "P from " + c.file +
                       (c.reverse_file.empty() ? ", Q by nearest-point projection" : ", Q from " + c.reverse_file);
    return maps;
  }
  if (c.method == "vertex_map") {
    const Eigen::VectorXi v2v = ReadVertexMap(c.file, source.num_vertices(), target.num_vertices(), c.one_based);
    maps.P = SurfaceMap::FromVertexMap(v2v, target.F());
    maps.Q = ProjectOnce(target.V(), source.V(), source.F(), threads);
    maps.description = "P from vertex map " + c.file + ", Q by nearest-point projection";
    return maps;
  }

  // Built-in initializers (libmatch/init), on the working (unit-area) meshes.
  InitOptions options;
  options.method = ParseInitMethod(c.method);
  options.spectral = c.spectral;
  options.nearest.alignment = Alignment(c.align);
  options.nearest.icp.allow_reflection = c.allow_reflection;
  options.nearest.normalize_area = false;  // the driver has already normalised both meshes
  options.orbifold = c.orbifold == "2222" ? OrbifoldType::k2222 : OrbifoldType::k442;
  const std::vector<SpectralInitOptions> guided = DefaultGuidanceCandidates(c.spectral);
  std::string guidance;
  InitialMaps built;
  if (options.method == InitMethod::kSpectral && c.landmark_guidance == "select") {
    const SpectralSelection selection = SelectSpectralInitialMaps(source, target, landmarks, guided);
    static const char* kNames[] = {"none", "moderate", "strong"};
    char text[160];
    std::snprintf(text, sizeof text, ", landmark guidance selected: %s (round trips %.4g / %.4g / %.4g)",
                  kNames[selection.chosen], selection.round_trips[0], selection.round_trips[1],
                  selection.round_trips[2]);
    guidance = text;
    built = selection.maps;
  } else {
    if (c.landmark_guidance == "moderate") options.spectral = guided[1];
    if (c.landmark_guidance == "strong") options.spectral = guided[2];
    if (options.method == InitMethod::kSpectral && c.landmark_guidance != "none")
      guidance = ", landmark guidance " + c.landmark_guidance;
    built = ComputeInitialMaps(source, target, landmarks, options);
  }
  maps.P = built.forward;
  maps.Q = built.backward;
  maps.description = c.method + " initial maps" + guidance;
  if (c.method == "nearest") maps.description += " (alignment: " + c.align + ")";
  if (!landmarks.empty()) maps.description += " from " + std::to_string(landmarks.size()) + " landmarks";
  return maps;
}

}  // namespace libmatch

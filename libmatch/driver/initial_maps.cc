#include "libmatch/driver/initial_maps.h"

#include <cstdio>
#include <string>
#include <vector>

#include "libmatch/init/init_choices.h"
#include "libmatch/init/initial_maps.h"
#include "libmatch/init/landmark_files.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {

LandmarkPairs ConfiguredLandmarks(const InitialMapConfig& c, const TriangleMesh& source,
                                  const TriangleMesh& target) {
  LandmarkFiles files;
  files.pairs = c.landmarks;
  files.source_vts = c.source_landmarks;
  files.target_vts = c.target_landmarks;
  files.lines = c.landmark_lines;
  try {
    return ReadLandmarkFiles(files, source.num_vertices(), target.num_vertices());
  } catch (const InputError& e) {
    throw InputError(std::string("initial_map: ") + e.what());
  }
}

InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target) {
  if (config.initial_map.method == "map_file" || config.initial_map.method == "vertex_map")
    return BuildInitialMaps(config, source, target, LandmarkPairs());
  return BuildInitialMaps(config, source, target,
                          ConfiguredLandmarks(config.initial_map, source, target));
}

InitialMapPair BuildInitialMaps(const MatchConfig& config, const TriangleMesh& source,
                                const TriangleMesh& target, const LandmarkPairs& landmarks) {
  const InitialMapConfig& c = config.initial_map;
  const int threads = config.threads;
  InitialMapPair maps;
  if (c.method == "map_file") {
    maps.P =
        ReadSurfaceMap(c.file, source.num_vertices(), target.num_vertices(), target.num_faces());
    maps.Q = c.reverse_file.empty() ? ProjectOnce(target.V(), source.V(), source.F(), threads)
                                    : ReadSurfaceMap(c.reverse_file, target.num_vertices(),
                                                     source.num_vertices(), source.num_faces());
    maps.description =
        "P from " + c.file +
        (c.reverse_file.empty() ? ", Q by nearest-point projection" : ", Q from " + c.reverse_file);
    return maps;
  }
  if (c.method == "vertex_map") {
    const Eigen::VectorXi v2v =
        ReadVertexMap(c.file, source.num_vertices(), target.num_vertices(), c.one_based);
    maps.P = SurfaceMap::FromVertexMap(v2v, target.F());
    maps.Q = ProjectOnce(target.V(), source.V(), source.F(), threads);
    maps.description = "P from vertex map " + c.file + ", Q by nearest-point projection";
    return maps;
  }

  // Built-in initializers (libmatch/init), on the working (unit-area) meshes.
  InitOptions options;
  options.method = ParseInitMethod(c.method);
  options.spectral = c.spectral;
  options.nearest.alignment = ParseChoice(c.align, "initial_map.align", AlignmentChoices());
  options.nearest.icp.allow_reflection = c.allow_reflection;
  options.nearest.normalize_area = false;  // the driver has already normalised both meshes
  options.orbifold = ParseChoice(c.orbifold, "initial_map.orbifold", OrbifoldChoices());
  options.hot.protrusion_cones = c.protrusion_cones;
  options.hot_zoomout = c.hot_zoomout;
  const LandmarkGuidance guidance_choice = ParseChoice(
      c.landmark_guidance, "initial_map.spectral.landmark_guidance", LandmarkGuidanceChoices());
  CheckLandmarkGuidance(options.method, guidance_choice, "initial_map.spectral.landmark_guidance");
  CheckOrientationWeight(options.method, c.spectral.fmap.orientation_weight,
                         "initial_map.spectral.orientation_weight");
  options.guidance = guidance_choice;
  std::string guidance;
  InitialMaps built;
  if (options.method == InitMethod::kSpectral && guidance_choice == LandmarkGuidance::kSelect) {
    const SpectralSelection selection =
        SelectSpectralInitialMaps(source, target, landmarks, DefaultGuidanceCandidates(c.spectral));
    char text[240];
    std::snprintf(text, sizeof text,
                  ", landmark guidance selected: %s (round trips %.4g / %.4g / %.4g, flipped "
                  "%.4f / %.4f / %.4f)",
                  LandmarkGuidanceChoices()[selection.chosen].name, selection.round_trips[0],
                  selection.round_trips[1], selection.round_trips[2],
                  selection.flipped_fractions[0], selection.flipped_fractions[1],
                  selection.flipped_fractions[2]);
    guidance = text;
    built = selection.maps;
  } else if (options.method == InitMethod::kHotOrSpectral) {
    const HotOrSpectralSelection selection =
        SelectHotOrSpectral(source, target, landmarks, options);
    char text[240];
    std::snprintf(text, sizeof text,
                  ", selected: %s (round trips hot %.4g, spectral %.4g; flipped hot %.4f, "
                  "spectral %.4f)",
                  selection.chose_hot ? "hot" : "spectral", selection.hot_round_trip,
                  selection.spectral_round_trip, selection.hot_flipped_fraction,
                  selection.spectral_flipped_fraction);
    guidance = text;
    if (!selection.hot_refusal.empty()) guidance += "; hot refused: " + selection.hot_refusal;
    built = selection.maps;
  } else {
    if (guidance_choice != LandmarkGuidance::kNone)
      guidance = ", landmark guidance " + c.landmark_guidance;
    built = ComputeInitialMaps(source, target, landmarks, options);
  }
  maps.P = built.forward;
  maps.Q = built.backward;
  maps.description = c.method + " initial maps" + guidance;
  if (c.method == "nearest") maps.description += " (alignment: " + c.align + ")";
  if (!landmarks.empty())
    maps.description += " from " + std::to_string(landmarks.size()) + " landmarks";
  return maps;
}

}  // namespace libmatch

// init-map: built-in initial maps between two meshes, written as surface-map files (DESIGN §2).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "libmatch/init/init_choices.h"
#include "libmatch/init/initial_maps.h"
#include "libmatch/init/landmark_files.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/atomic_file.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"

namespace {

const char* kUsage =
    "usage: init-map --source S --target T\n"
    "                --method spectral|nearest|orbifold|hot|hot_or_spectral|hot_zoomout\n"
    "                --output MAP"
    " [--reverse-output MAP2] [landmarks] [options]\n"
    "Computes an initial map source -> target (one surface point per source vertex) and, with\n"
    "--reverse-output, the map target -> source, written in the libmatch surface-map format.\n"
    "Landmarks (0-based vertex ids):\n"
    "  --landmarks FILE            pairs 'source_vertex target_vertex' per line ('#' comments)\n"
    "  --source-vts A --target-vts B\n"
    "                              dataset landmark files (SHREC'07 'vid x y z', FAUST_r 1-based\n"
    "                              ids); line k of A corresponds to line k of B\n"
    "  --landmark-lines L1,L2,...  use only these lines of the .vts files, 0-based (the first\n"
    "                              landmark is line 0), as initial_map.landmark_lines in configs\n"
    "Spectral options:\n"
    "  --fmap-size K               functional map size (default 35)\n"
    "  --zoomout K0:K1             ZoomOut from K0 to K1 eigenfunctions (default 20:150)\n"
    "  --zoomout-step N            basis growth per ZoomOut iteration (default 2)\n"
    "  --no-zoomout                convert the fitted functional map directly\n"
    "  --vertex-output             map to vertices instead of points inside triangles\n"
    "  --landmark-distances W      ZoomOut also matches W x (edge distance to each landmark)\n"
    "  --normalize-landmark-distances  each landmark's distances divided by their mean first\n"
    "  --landmark-positions W      ZoomOut also matches W x (positions after landmark Kabsch)\n"
    "  --pin-landmarks             landmark vertices map exactly onto their partners\n"
    "  --orientation-weight W      orientation-preserving term of the functional-map fit\n"
    "                              (default 0: off; also under --landmark-guidance)\n"
    "  --landmark-guidance G       none (default) | moderate (3, 10, pins) | strong (10, 30, pins) "
    "|\n"
    "                              select: all three, keeping the pair with the smallest "
    "round-trip\n"
    "                              error x (1 + 4 x flipped fraction) of those not "
    "mirrored (over\n"
    "                              half the mapped triangles flipped; no ground truth used); as\n"
    "                              initial_map.spectral.landmark_guidance in configs\n"
    "  --select-guidance           the same as --landmark-guidance select\n"
    "                              (SHREC'07: --landmark-distances 10 "
    "--normalize-landmark-distances\n"
    "                               --landmark-positions 30 --pin-landmarks)\n"
    "                              Guidance is for spectral, hot_or_spectral (its spectral maps)\n"
    "                              and hot_zoomout (not select); other methods refuse it\n"
    "Orbifold options (both meshes closed and genus 0; the first landmark pairs are the cones):\n"
    "  --orbifold 442|2222         (4,4,2): 3 cones c1, c2 (order 4), c3 (order 2; default);\n"
    "                              (2,2,2,2): 4 cones of order 2\n"
    "HOT (hyperbolic orbifold Tutte; both meshes closed and genus 0): every landmark pair is a\n"
    "  cone (at least 3, distinct, not adjacent); the maps are bijective and landmark-exact\n"
    "  --hot-weights cotangent|mean-value|uniform   Tutte edge weights (default mean-value)\n"
    "  --no-protrusion-cones       only the landmarks are cones (default: also the matched tips "
    "of\n"
    "                              protrusions far from every landmark, which keeps them "
    "resolved)\n"
    "  --protrusion-prominence P   least tip prominence, in sqrt(area) units (default 0.15)\n"
    "  --protrusion-mismatch M     largest relative landmark-distance mismatch of a tip pair\n"
    "                              (default 0.2)\n"
    "  --no-protrusion-guide       tip pairs by the landmark distances alone (default: arbitrated\n"
    "                              by the spectral maps of guidance select, computed when both\n"
    "                              meshes have candidate tips; docs/init.md)\n"
    "  --protrusion-guide-distance G  largest distance of a tip to its partner's image under the\n"
    "                              guide, in sqrt(area) units (default 0.15)\n"
    "  hot_or_spectral computes both (spectral with the options above) and keeps the pair of maps\n"
    "  with the smaller round-trip error |QPX~ - X~| + |PQX - X|\n"
    "  hot_zoomout refines the HOT maps by ZoomOut (--zoomout K0:K1, --zoomout-step, the landmark\n"
    "  guidance and --pin-landmarks as for spectral; the K0 x K0 start is read off HOT's maps)\n"
    "  --hot-anchor W              hot_zoomout: ZoomOut also matches W x (HOT image position)\n"
    "                              (default 30; 0: ZoomOut from HOT's map alone)\n"
    "Nearest options:\n"
    "  --alignment none|landmarks|icp|landmarks+icp   rigid alignment first (default icp)\n"
    "  --allow-reflection          let the alignment mirror the source\n"
    "Exit codes: 0 ok, 2 bad input, 3 solver failure.\n";

int Run(int argc, char** argv) {
  using namespace libmatch;
  std::string source_path, target_path, method, output, reverse_output;
  LandmarkFiles landmark_files;
  std::string alignment = "icp";
  SpectralInitOptions spectral;
  LandmarkGuidance guidance = LandmarkGuidance::kNone;
  bool explicit_guidance_weights = false;
  NearestInitOptions nearest;
  OrbifoldType orbifold_type = OrbifoldType::k442;
  constexpr int kMaxBasis = 100000;  // eigenfunctions; far beyond any mesh this program can load
  TutteWeights hot_weights = TutteWeights::kMeanValue;
  HotZoomOutOptions init_hot_zoomout;
  ProtrusionConeOptions protrusions;
  for (CommandLine args(argc, argv); args.Next();) {
    const std::string arg = args.arg();
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    } else if (arg == "--source")
      source_path = args.Value();
    else if (arg == "--target")
      target_path = args.Value();
    else if (arg == "--method")
      method = args.Value();
    else if (arg == "--output")
      output = args.Value();
    else if (arg == "--reverse-output")
      reverse_output = args.Value();
    else if (arg == "--landmarks")
      landmark_files.pairs = args.Value();
    else if (arg == "--source-vts")
      landmark_files.source_vts = args.Value();
    else if (arg == "--target-vts")
      landmark_files.target_vts = args.Value();
    else if (arg == "--landmark-lines")
      landmark_files.lines =
          ParseIntList(args.Value(), "--landmark-lines", 0, std::numeric_limits<int>::max());
    else if (arg == "--vts-lines")
      throw InputError(
          "--vts-lines (1-based) was replaced by --landmark-lines, which is 0-based like "
          "initial_map.landmark_lines in configs: subtract 1 from each line");
    else if (arg == "--fmap-size")
      spectral.num_eigs_fmap = args.IntValue(2, kMaxBasis);
    else if (arg == "--zoomout") {
      const std::string v = args.Value();
      const size_t colon = v.find(':');
      if (colon == std::string::npos) throw InputError("--zoomout expects K0:K1, got '" + v + "'");
      spectral.zoomout_start = ParseInt(v.substr(0, colon), "--zoomout K0", 1, kMaxBasis);
      spectral.zoomout_end = ParseInt(v.substr(colon + 1), "--zoomout K1", 1, kMaxBasis);
    } else if (arg == "--zoomout-step")
      spectral.zoomout_step = args.IntValue(1, kMaxBasis);
    else if (arg == "--no-zoomout")
      spectral.zoomout = false;
    else if (arg == "--vertex-output")
      spectral.refine_to_surface_points = false;
    else if (arg == "--landmark-distances") {
      spectral.landmark_distance_weight = args.NumberValue(0);
      explicit_guidance_weights = true;
    } else if (arg == "--normalize-landmark-distances")
      spectral.normalize_landmark_distances = true;
    else if (arg == "--landmark-positions") {
      spectral.landmark_position_weight = args.NumberValue(0);
      explicit_guidance_weights = true;
    } else if (arg == "--pin-landmarks")
      spectral.pin_landmarks = true;
    else if (arg == "--orientation-weight")
      spectral.fmap.orientation_weight = args.NumberValue(0);
    else if (arg == "--landmark-guidance")
      guidance = ParseChoice(args.Value(), "--landmark-guidance", LandmarkGuidanceChoices());
    else if (arg == "--select-guidance")
      guidance = LandmarkGuidance::kSelect;
    else if (arg == "--alignment")
      alignment = args.Value();
    else if (arg == "--orbifold")
      orbifold_type = ParseChoice(args.Value(), "--orbifold", OrbifoldChoices());
    else if (arg == "--hot-weights")
      hot_weights = ParseChoice(args.Value(), "--hot-weights", TutteWeightChoices());
    else if (arg == "--no-protrusion-cones")
      protrusions.enabled = false;
    else if (arg == "--protrusion-prominence")
      protrusions.min_prominence = args.NumberValue(0);
    else if (arg == "--protrusion-mismatch")
      protrusions.max_mismatch = args.NumberValue(0);
    else if (arg == "--no-protrusion-guide")
      protrusions.spectral_guide = false;
    else if (arg == "--protrusion-guide-distance")
      protrusions.max_guide_distance = args.NumberValue(0);
    else if (arg == "--hot-anchor")
      init_hot_zoomout.anchor_weight = args.NumberValue(0);
    else if (arg == "--allow-reflection")
      nearest.icp.allow_reflection = true;
    else
      throw InputError("unknown option '" + arg + "' (see --help)");
  }
  if (source_path.empty() || target_path.empty() || method.empty() || output.empty())
    throw InputError("--source, --target, --method and --output are required (see --help)");
  const InitMethod init_method = ParseChoice(method, "--method", InitMethodChoices());
  CheckLandmarkGuidance(init_method, guidance, "--landmark-guidance");
  CheckOrientationWeight(init_method, spectral.fmap.orientation_weight, "--orientation-weight");
  nearest.alignment = ParseChoice(alignment, "--alignment", AlignmentChoices());
  if (spectral.zoomout_start > spectral.num_eigs_fmap ||
      spectral.zoomout_end < spectral.zoomout_start)
    throw InputError("--zoomout K0:K1 needs K0 <= --fmap-size and K1 >= K0");
  if (guidance != LandmarkGuidance::kNone && explicit_guidance_weights)
    throw InputError(
        "--landmark-guidance chooses the guidance weights; do not combine it with "
        "--landmark-distances or --landmark-positions");
  // Refuse unwritable outputs before any work, and never write one of them without the other.
  CheckWritable(output);
  if (!reverse_output.empty()) CheckWritable(reverse_output);
  if (!reverse_output.empty() &&
      std::filesystem::absolute(reverse_output) == std::filesystem::absolute(output))
    throw InputError("--output and --reverse-output name the same file");

  const TriangleMesh source = LoadMesh(source_path).mesh;
  const TriangleMesh target = LoadMesh(target_path).mesh;
  const LandmarkPairs landmarks =
      ReadLandmarkFiles(landmark_files, source.num_vertices(), target.num_vertices());
  if ((init_method == InitMethod::kSpectral || init_method == InitMethod::kHotOrSpectral) &&
      landmarks.empty())
    throw InputError("method '" + method +
                     "' needs landmarks (--landmarks or --source-vts/--target-vts)");
  const int num_cones = orbifold_type == OrbifoldType::k442 ? 3 : 4;
  if (init_method == InitMethod::kOrbifold && landmarks.size() < num_cones)
    throw InputError("method 'orbifold' needs " + std::to_string(num_cones) +
                     " landmark pairs (the cones; further pairs are ignored)");

  if ((init_method == InitMethod::kHot || init_method == InitMethod::kHotZoomOut) &&
      landmarks.size() < 3)
    throw InputError("method '" + method +
                     "' needs at least 3 landmark pairs (all of them become cones), got " +
                     std::to_string(landmarks.size()));

  InitOptions init;
  init.method = init_method;
  init.spectral = spectral;
  init.nearest = nearest;
  init.orbifold = orbifold_type;
  init.hot.tutte.weights = hot_weights;
  init.hot.protrusion_cones = protrusions;
  init.hot.source_name = source_path;
  init.hot.target_name = target_path;
  init.hot_zoomout = init_hot_zoomout;
  init.guidance = guidance;
  const auto t0 = std::chrono::steady_clock::now();
  InitialMaps maps;
  if (init.method == InitMethod::kNearest) {
    // Called directly to report the alignment and a suspected mirror image.
    const NearestInitResult r = NearestInitialMaps(source, target, landmarks, nearest);
    maps = r.maps;
    std::printf("alignment: %s, rms %.6g (unit-area units)%s\n", alignment.c_str(),
                r.alignment.rms_error, r.alignment.reflection ? ", mirrored" : "");
    if (nearest.alignment == RigidAlignmentMethod::kIcp) {
      std::printf("icp: best rotation rms %.6g, best reflection rms %.6g\n", r.icp.best_proper_rms,
                  r.icp.best_improper_rms);
      if (r.icp.mirror_suspected && !nearest.icp.allow_reflection)
        std::fprintf(stderr,
                     "warning: a reflection fits the target much better than any rotation; "
                     "the source may be mirrored (try --allow-reflection)\n");
    }
  } else if (guidance == LandmarkGuidance::kSelect && init.method == InitMethod::kSpectral) {
    const SpectralSelection sel =
        SelectSpectralInitialMaps(source, target, landmarks, DefaultGuidanceCandidates(spectral));
    for (size_t c = 0; c < sel.round_trips.size(); ++c)
      std::printf("guidance %s: round trip %.6g, flipped %.4f%s\n",
                  LandmarkGuidanceChoices()[c].name, sel.round_trips[c], sel.flipped_fractions[c],
                  static_cast<int>(c) == sel.chosen ? " (chosen)" : "");
    maps = sel.maps;
  } else if (init.method == InitMethod::kHot || init.method == InitMethod::kHotZoomOut) {
    HotInitReport report;
    maps = init.method == InitMethod::kHot
               ? HotInitialMaps(source, target, landmarks, init.hot, &report)
               : HotZoomOutInitialMaps(source, target, landmarks, init.hot,
                                       GuidedSpectralOptions(spectral, guidance), init.hot_zoomout,
                                       &report);
    const ProtrusionMatch& p = report.protrusions;
    std::printf("hot: %d cones (%d protrusion tips matched of %d source / %d target candidates)\n",
                report.num_cones, static_cast<int>(p.pairs.size()), p.source_tips, p.target_tips);
    for (size_t k = 0; k < p.pairs.size(); ++k) {
      std::printf("  tip cone: source vertex %d <-> target vertex %d (mismatch %.3f",
                  p.pairs[k].first, p.pairs[k].second, p.mismatch[k]);
      if (k < p.guide_distance.size()) std::printf(", guide distance %.3f", p.guide_distance[k]);
      std::printf(")\n");
    }
  } else if (init.method == InitMethod::kHotOrSpectral) {
    const HotOrSpectralSelection sel = SelectHotOrSpectral(source, target, landmarks, init);
    std::printf("hot: round trip %.6g, flipped %.4f%s\nspectral: round trip %.6g, flipped %.4f%s\n",
                sel.hot_round_trip, sel.hot_flipped_fraction, sel.chose_hot ? " (chosen)" : "",
                sel.spectral_round_trip, sel.spectral_flipped_fraction,
                sel.chose_hot ? "" : " (chosen)");
    if (!sel.hot_refusal.empty()) std::printf("hot refused: %s\n", sel.hot_refusal.c_str());
    maps = sel.maps;
  } else {
    maps = ComputeInitialMaps(source, target, landmarks, init);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Both maps are complete in temporaries before either final name appears.
  AtomicPath forward_file(output);
  WriteSurfaceMap(forward_file.temporary(), maps.forward, target.num_vertices(),
                  target.num_faces());
  std::optional<AtomicPath> backward_file;
  if (!reverse_output.empty()) {
    backward_file.emplace(reverse_output);
    WriteSurfaceMap(backward_file->temporary(), maps.backward, source.num_vertices(),
                    source.num_faces());
    backward_file->Commit();
  }
  forward_file.Commit();
  std::printf("method %s, %d landmarks, %.2f s; wrote %s (%d rows)%s%s\n", method.c_str(),
              landmarks.size(), seconds, output.c_str(), maps.forward.size(),
              reverse_output.empty() ? "" : " and ", reverse_output.c_str());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const libmatch::InputError& e) {
    std::fprintf(stderr, "init-map: %s\n", e.what());
    return libmatch::kExitBadInput;
  } catch (const libmatch::SolveError& e) {
    std::fprintf(stderr, "init-map: solver failed: %s\n", e.what());
    return libmatch::kExitSolveFailed;
  } catch (const std::exception& e) {  // e.g. out of memory: still a message and an exit code
    std::fprintf(stderr, "init-map: error: %s\n", e.what());
    return libmatch::kExitBadInput;
  }
}

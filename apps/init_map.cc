// init-map: built-in initial maps between two meshes, written as surface-map files (DESIGN §2).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/init/initial_maps.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

namespace {

const char* kUsage =
    "usage: init-map --source S --target T --method spectral|nearest|orbifold|hot|hot_or_spectral\n"
    "                --output MAP"
    " [--reverse-output MAP2] [landmarks] [options]\n"
    "Computes an initial map source -> target (one surface point per source vertex) and, with\n"
    "--reverse-output, the map target -> source, written in the libmatch surface-map format.\n"
    "Landmarks (0-based vertex ids):\n"
    "  --landmarks FILE            pairs 'source_vertex target_vertex' per line ('#' comments)\n"
    "  --source-vts A --target-vts B\n"
    "                              dataset landmark files (SHREC'07 'vid x y z', FAUST_r 1-based\n"
    "                              ids); line k of A corresponds to line k of B\n"
    "  --vts-lines L1,L2,...       use only these 1-based lines of the .vts files\n"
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
    "  --select-guidance           compute the maps with guidance off, moderate (3, 10, pins) and\n"
    "                              strong (10, 30, pins) and keep the pair with the smallest\n"
    "                              round-trip error (no ground truth used)\n"
    "                              (SHREC'07: --landmark-distances 10 --normalize-landmark-distances\n"
    "                               --landmark-positions 30 --pin-landmarks)\n"
    "Orbifold options (both meshes closed and genus 0; the first landmark pairs are the cones):\n"
    "  --orbifold 442|2222         (4,4,2): 3 cones c1, c2 (order 4), c3 (order 2; default);\n"
    "                              (2,2,2,2): 4 cones of order 2\n"
    "HOT (hyperbolic orbifold Tutte; both meshes closed and genus 0): every landmark pair is a\n"
    "  cone (at least 3, distinct, not adjacent); the maps are bijective and landmark-exact\n"
    "  --hot-weights cotangent|mean-value|uniform   Tutte edge weights (default mean-value)\n"
    "  hot_or_spectral computes both (spectral with the options above) and keeps the pair of maps\n"
    "  with the smaller round-trip error |QPX~ - X~| + |PQX - X|\n"
    "Nearest options:\n"
    "  --alignment none|landmarks|icp|landmarks+icp   rigid alignment first (default icp)\n"
    "  --allow-reflection          let the alignment mirror the source\n"
    "Exit codes: 0 ok, 2 bad input, 3 solver failure.\n";

std::vector<int> ParseIntList(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0') throw libmatch::InputError("not an integer list: '" + text + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

int ParseInt(const std::string& text, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') throw libmatch::InputError(std::string(what) + ": not an integer: '" + text + "'");
  return static_cast<int>(v);
}

double ParseDouble(const std::string& text, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw libmatch::InputError(std::string(what) + ": not a number: '" + text + "'");
  return v;
}

int Run(int argc, char** argv) {
  using namespace libmatch;
  std::string source_path, target_path, method, output, reverse_output, landmarks_path;
  std::string source_vts, target_vts, vts_lines, alignment = "icp";
  SpectralInitOptions spectral;
  bool select_guidance = false;
  NearestInitOptions nearest;
  OrbifoldType orbifold_type = OrbifoldType::k442;
  TutteWeights hot_weights = TutteWeights::kMeanValue;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("option " + arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    } else if (arg == "--source") source_path = value();
    else if (arg == "--target") target_path = value();
    else if (arg == "--method") method = value();
    else if (arg == "--output") output = value();
    else if (arg == "--reverse-output") reverse_output = value();
    else if (arg == "--landmarks") landmarks_path = value();
    else if (arg == "--source-vts") source_vts = value();
    else if (arg == "--target-vts") target_vts = value();
    else if (arg == "--vts-lines") vts_lines = value();
    else if (arg == "--fmap-size") spectral.num_eigs_fmap = ParseInt(value(), "--fmap-size");
    else if (arg == "--zoomout") {
      const std::string v = value();
      const size_t colon = v.find(':');
      if (colon == std::string::npos) throw InputError("--zoomout expects K0:K1, got '" + v + "'");
      spectral.zoomout_start = ParseInt(v.substr(0, colon), "--zoomout");
      spectral.zoomout_end = ParseInt(v.substr(colon + 1), "--zoomout");
    } else if (arg == "--zoomout-step") spectral.zoomout_step = ParseInt(value(), "--zoomout-step");
    else if (arg == "--no-zoomout") spectral.zoomout = false;
    else if (arg == "--vertex-output") spectral.refine_to_surface_points = false;
    else if (arg == "--landmark-distances")
      spectral.landmark_distance_weight = ParseDouble(value(), "--landmark-distances");
    else if (arg == "--normalize-landmark-distances") spectral.normalize_landmark_distances = true;
    else if (arg == "--landmark-positions")
      spectral.landmark_position_weight = ParseDouble(value(), "--landmark-positions");
    else if (arg == "--pin-landmarks") spectral.pin_landmarks = true;
    else if (arg == "--select-guidance") select_guidance = true;
    else if (arg == "--alignment") alignment = value();
    else if (arg == "--orbifold") {
      const std::string v = value();
      if (v == "442") orbifold_type = OrbifoldType::k442;
      else if (v == "2222") orbifold_type = OrbifoldType::k2222;
      else throw InputError("--orbifold expects 442 or 2222, got '" + v + "'");
    }
    else if (arg == "--hot-weights") {
      const std::string v = value();
      if (v == "cotangent") hot_weights = TutteWeights::kCotangent;
      else if (v == "mean-value") hot_weights = TutteWeights::kMeanValue;
      else if (v == "uniform") hot_weights = TutteWeights::kUniform;
      else throw InputError("--hot-weights expects cotangent, mean-value or uniform, got '" + v + "'");
    }
    else if (arg == "--allow-reflection") nearest.icp.allow_reflection = true;
    else throw InputError("unknown option '" + arg + "' (see --help)");
  }
  if (source_path.empty() || target_path.empty() || method.empty() || output.empty())
    throw InputError("--source, --target, --method and --output are required (see --help)");
  ParseInitMethod(method);  // refuses unknown names before any file is read
  if (alignment == "none") nearest.alignment = RigidAlignmentMethod::kNone;
  else if (alignment == "landmarks") nearest.alignment = RigidAlignmentMethod::kLandmarks;
  else if (alignment == "icp") nearest.alignment = RigidAlignmentMethod::kIcp;
  else if (alignment == "landmarks+icp") nearest.alignment = RigidAlignmentMethod::kLandmarksThenIcp;
  else throw InputError("unknown --alignment '" + alignment + "'");

  const TriangleMesh source = LoadMesh(source_path).mesh;
  const TriangleMesh target = LoadMesh(target_path).mesh;
  LandmarkPairs landmarks;
  if (!landmarks_path.empty()) {
    landmarks.pairs = ReadLandmarkPairs(landmarks_path, source.num_vertices(), target.num_vertices());
  } else if (!source_vts.empty() || !target_vts.empty()) {
    if (source_vts.empty() || target_vts.empty())
      throw InputError("--source-vts and --target-vts go together");
    const std::vector<int> a = ReadVts(source_vts, source.num_vertices());
    const std::vector<int> b = ReadVts(target_vts, target.num_vertices());
    if (a.size() != b.size())
      throw InputError(source_vts + " has " + std::to_string(a.size()) + " landmarks, " + target_vts +
                       " has " + std::to_string(b.size()));
    std::vector<int> lines;
    if (vts_lines.empty()) {
      for (size_t k = 0; k < a.size(); ++k) lines.push_back(static_cast<int>(k) + 1);
    } else {
      lines = ParseIntList(vts_lines);
    }
    for (int line : lines) {
      if (line < 1 || line > static_cast<int>(a.size()))
        throw InputError("--vts-lines: line " + std::to_string(line) + " outside [1, " +
                         std::to_string(a.size()) + "]");
      landmarks.pairs.emplace_back(a[line - 1], b[line - 1]);
    }
  } else if (vts_lines.size()) {
    throw InputError("--vts-lines needs --source-vts and --target-vts");
  }
  if ((method == "spectral" || method == "hot_or_spectral") && landmarks.empty())
    throw InputError("method '" + method + "' needs landmarks (--landmarks or --source-vts/--target-vts)");
  const int num_cones = orbifold_type == OrbifoldType::k442 ? 3 : 4;
  if (method == "orbifold" && landmarks.size() < num_cones)
    throw InputError("method 'orbifold' needs " + std::to_string(num_cones) +
                     " landmark pairs (the cones; further pairs are ignored)");

  if (method == "hot" && landmarks.size() < 3)
    throw InputError("method 'hot' needs at least 3 landmark pairs (all of them become cones), got " +
                     std::to_string(landmarks.size()));

  InitOptions init;
  init.method = ParseInitMethod(method);
  init.spectral = spectral;
  init.nearest = nearest;
  init.orbifold = orbifold_type;
  init.hot.tutte.weights = hot_weights;
  init.hot.source_name = source_path;
  init.hot.target_name = target_path;
  const auto t0 = std::chrono::steady_clock::now();
  InitialMaps maps;
  if (init.method == InitMethod::kNearest) {
    // Called directly to report the alignment and a suspected mirror image.
    const NearestInitResult r = NearestInitialMaps(source, target, landmarks, nearest);
    maps = r.maps;
    std::printf("alignment: %s, rms %.6g (unit-area units)%s\n", alignment.c_str(), r.alignment.rms_error,
                r.alignment.reflection ? ", mirrored" : "");
    if (nearest.alignment == RigidAlignmentMethod::kIcp) {
      std::printf("icp: best rotation rms %.6g, best reflection rms %.6g\n", r.icp.best_proper_rms,
                  r.icp.best_improper_rms);
      if (r.icp.mirror_suspected && !nearest.icp.allow_reflection)
        std::fprintf(stderr, "warning: a reflection fits the target much better than any rotation; "
                             "the source may be mirrored (try --allow-reflection)\n");
    }
  } else if (select_guidance && init.method == InitMethod::kSpectral) {
    const SpectralSelection sel =
        SelectSpectralInitialMaps(source, target, landmarks, DefaultGuidanceCandidates(spectral));
    static const char* kNames[] = {"off", "moderate", "strong"};
    for (size_t c = 0; c < sel.round_trips.size(); ++c)
      std::printf("guidance %s: round trip %.6g%s\n", kNames[c], sel.round_trips[c],
                  static_cast<int>(c) == sel.chosen ? " (chosen)" : "");
    maps = sel.maps;
  } else if (init.method == InitMethod::kHotOrSpectral) {
    const HotOrSpectralSelection sel = SelectHotOrSpectral(source, target, landmarks, init);
    std::printf("hot: round trip %.6g%s\nspectral: round trip %.6g%s\n", sel.hot_round_trip,
                sel.chose_hot ? " (chosen)" : "", sel.spectral_round_trip, sel.chose_hot ? "" : " (chosen)");
    if (!sel.hot_refusal.empty()) std::printf("hot refused: %s\n", sel.hot_refusal.c_str());
    maps = sel.maps;
  } else {
    maps = ComputeInitialMaps(source, target, landmarks, init);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WriteSurfaceMap(output, maps.forward, target.num_vertices(), target.num_faces());
  if (!reverse_output.empty())
    WriteSurfaceMap(reverse_output, maps.backward, source.num_vertices(), source.num_faces());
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
  }
}

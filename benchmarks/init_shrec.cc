// Landmark-guided spectral initial maps on SHREC'07 (and a FAUST_r check): geodesic error of the
// initial maps, both directions, for several settings of the landmark guidance, as Markdown.
//   bench_init_shrec [--data DIR] [--faust] [--no-shrec] [--exact] [--class NAME ...] [--variant
//   W:PIN[:NORM[:POS]] ...] [--choose]
// W = SpectralInitOptions::landmark_distance_weight, PIN = 0|1 (pin_landmarks), optionally
// W:PIN:NORM[:POS] with NORM = 0|1 (normalize_landmark_distances) and POS =
// landmark_position_weight; default variants
// 0:0 (the plain spectral initializer) and 1:1. SHREC'07: the per-class split of
// configs/manifests/shrec07.yaml (the first N landmark lines feed the initializer, the others
// measure the error; N = 5, 5, 9, 4 for glasses, airplane, teddy, plier); error = mean geodesic
// distance / √(target area) over the held-out landmarks (CGAL heat method with exact local patches
// below 0.1, or --exact). FAUST_r (--faust): 000→010, 000→001, 000→004, 7 landmarks (lines 1,
// 801, …, 4801), error over all 5000 ground-truth pairs, heat method, forward map only.
// Spectra are computed once per mesh and shared by all variants (times exclude them).
// --choose: also the variant `select` would keep among those given (ChooseMapPair: mirrored
// candidates refused, the rest ranked by round trip x (1 + 4 x flipped fraction)), per pair and
// as a class mean; on FAUST_r the backward maps are then computed too (for the round trip).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "libmatch/eval/geodesic_error.h"
#include "libmatch/eval/ground_truth.h"
#include "libmatch/eval/reversibility.h"
#include "libmatch/init/map_pair_choice.h"
#include "libmatch/init/rigid_alignment.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"

using namespace libmatch;

namespace {

struct Variant {
  double weight = 0.0;
  bool pin = false;
  bool normalize = false;
  double position_weight = 0.0;
  std::string Name() const {
    char s[96];
    std::snprintf(s, sizeof s, "dist %g%s, pos %g%s", weight, normalize ? " normalised" : "",
                  position_weight, pin ? ", pin" : "");
    return s;
  }
  SpectralInitOptions Options() const {
    SpectralInitOptions o;
    o.landmark_distance_weight = weight;
    o.pin_landmarks = pin;
    o.normalize_landmark_distances = normalize;
    o.landmark_position_weight = position_weight;
    return o;
  }
};

struct Shape {
  TriangleMesh mesh;
  SpectralShape spectral;
};

bool g_exact = false;
bool g_print_rms = false;

double GeodesicError(const TriangleMesh& target, const SurfaceMap& P, const std::vector<int>& src,
                     const std::vector<int>& tgt) {
  const GroundTruth gt = GroundTruthFromVertexPairs(
      Eigen::Map<const Eigen::VectorXi>(src.data(), static_cast<Eigen::Index>(src.size())),
      Eigen::Map<const Eigen::VectorXi>(tgt.data(), static_cast<Eigen::Index>(tgt.size())),
      target.F());
  GeodesicErrorOptions o;
  o.method = g_exact ? GeodesicMethod::kExact : GeodesicMethod::kHeat;
  o.deviation_samples = 0;
  o.threads = 1;
  return ComputeGeodesicError(target, P, gt, o).stats.mean;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = LIBMATCH_SOURCE_DIR "/../shared/data";
  bool faust = false, shrec = true, choose = false;
  std::vector<Variant> variants;
  std::vector<std::string> only_classes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--faust")
      faust = true;
    else if (a == "--no-shrec")
      shrec = false;
    else if (a == "--exact")
      g_exact = true;
    else if (a == "--rms")
      g_print_rms = true;
    else if (a == "--choose")
      choose = true;
    else if (a == "--class" && i + 1 < argc)
      only_classes.push_back(argv[++i]);
    else if (a == "--variant" && i + 1 < argc) {
      const std::string v = argv[++i];
      const size_t colon = v.find(':');
      Variant x;
      x.weight = std::atof(v.substr(0, colon).c_str());
      // W:P or W:P:N (N = 1: normalised distances)
      const std::string rest = colon == std::string::npos ? "" : v.substr(colon + 1);
      x.pin = !rest.empty() && rest[0] == '1';
      x.normalize = rest.size() >= 3 && rest[2] == '1';
      if (rest.size() > 4) x.position_weight = std::atof(rest.substr(4).c_str());
      variants.push_back(x);
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  if (variants.empty()) variants = {Variant{0.0, false}, Variant{1.0, true}};
  if (!std::ifstream(data + "/README.md")) {
    std::printf("no benchmark data at %s\n", data.c_str());
    return 0;
  }
  std::printf(
      "| pair | variant | error fwd | error bwd | time [s] (both maps) | round trips |\n"
      "|---|---|---|---|---|---|\n");
  const SpectralInitOptions base;
  if (shrec) {
    const std::string dir = data + "/shrec07";
    struct Class {
      std::string name;
      std::vector<int> ids;
      int num_init;
    };
    const std::vector<Class> classes = {{"glasses", {41, 42, 43}, 5},
                                        {"airplane", {61, 62, 63}, 5},
                                        {"teddy", {161, 162, 163}, 9},
                                        {"plier", {201, 202, 203}, 4}};
    std::map<std::string, std::vector<double>> overall;
    for (const Class& c : classes) {
      if (!only_classes.empty() &&
          std::find(only_classes.begin(), only_classes.end(), c.name) == only_classes.end())
        continue;
      std::vector<std::unique_ptr<Shape>> shapes;
      std::vector<std::vector<int>> lms;
      for (int id : c.ids) {
        auto s = std::make_unique<Shape>(
            Shape{LoadMesh(dir + "/meshes/" + std::to_string(id) + ".off").mesh, {}});
        s->spectral = PrepareSpectralShape(s->mesh, base);
        lms.push_back(ReadShrecLandmarks(dir + "/landmarks/" + std::to_string(id) + ".vts",
                                         s->mesh.num_vertices()));
        shapes.push_back(std::move(s));
      }
      std::vector<double> sums(variants.size(), 0.0);
      double chosen_sum = 0.0;
      int count = 0;
      for (size_t i = 0; i < shapes.size(); ++i)
        for (size_t j = 0; j < shapes.size(); ++j) {
          if (i == j) continue;
          const Shape& S = *shapes[i];
          const Shape& T = *shapes[j];
          LandmarkPairs lm_TS;  // (target vertex, source vertex) for the forward map
          std::vector<int> eval_S, eval_T;
          for (size_t k = 0; k < lms[i].size(); ++k) {
            if (static_cast<int>(k) < c.num_init)
              lm_TS.pairs.emplace_back(lms[j][k], lms[i][k]);
            else
              eval_S.push_back(lms[i][k]), eval_T.push_back(lms[j][k]);
          }
          const std::string label =
              c.name + " " + std::to_string(c.ids[i]) + "→" + std::to_string(c.ids[j]);
          if (g_print_rms)
            std::printf("| %s | landmark Kabsch rms %.4f (unit area) |\n", label.c_str(),
                        AlignByLandmarks(T.spectral.V, S.spectral.V, lm_TS).rms_error);
          std::vector<MapPairScore> scores;
          std::vector<std::pair<double, double>> errors;
          for (size_t v = 0; v < variants.size(); ++v) {
            const auto t0 = std::chrono::steady_clock::now();
            const SpectralInitOptions o = variants[v].Options();
            const SurfaceMap P = SpectralMapBA(T.spectral, S.spectral, lm_TS, o);
            const SurfaceMap Q = SpectralMapBA(S.spectral, T.spectral, lm_TS.Reversed(), o);
            const double t = Seconds(t0);
            const double fwd = GeodesicError(T.mesh, P, eval_S, eval_T);
            const double bwd = GeodesicError(S.mesh, Q, eval_T, eval_S);
            const Reversibility rev = ComputeReversibility(S.mesh, T.mesh, P, Q);
            std::printf("| %s | %s | %.4f | %.4f | %.2f | %.4f |\n", label.c_str(),
                        variants[v].Name().c_str(), fwd, bwd, t,
                        rev.source_round_trip + rev.target_round_trip);
            std::fflush(stdout);
            sums[v] += fwd + bwd;
            overall[variants[v].Name()].push_back(fwd);
            overall[variants[v].Name()].push_back(bwd);
            if (choose) scores.push_back(ScoreMapPair(S.mesh, T.mesh, P, Q));
            errors.emplace_back(fwd, bwd);
          }
          if (choose) {
            const int k = ChooseMapPair(scores);
            std::printf("| %s | **chosen: %s** (flipped", label.c_str(),
                        variants[k].Name().c_str());
            for (const MapPairScore& sc : scores) std::printf(" %.3f", sc.flipped_fraction);
            std::printf(") | %.4f | %.4f | | %.4f |\n", errors[k].first, errors[k].second,
                        scores[k].round_trip);
            std::fflush(stdout);
            chosen_sum += errors[k].first + errors[k].second;
            overall["chosen"].push_back(errors[k].first);
            overall["chosen"].push_back(errors[k].second);
          }
          count += 2;
        }
      for (size_t v = 0; v < variants.size(); ++v)
        std::printf("| **%s mean** (12 maps) | %s | %.4f | | |\n", c.name.c_str(),
                    variants[v].Name().c_str(), sums[v] / count);
      if (choose)
        std::printf("| **%s mean** (12 maps) | chosen | %.4f | | |\n", c.name.c_str(),
                    chosen_sum / count);
      std::fflush(stdout);
    }
    std::vector<std::string> names;
    for (const Variant& v : variants) names.push_back(v.Name());
    if (choose) names.push_back("chosen");
    for (const std::string& name : names) {
      double s = 0;
      for (double e : overall[name]) s += e;
      std::printf("| **all classes mean** | %s | %.4f | | |\n", name.c_str(),
                  s / overall[name].size());
    }
  }
  if (faust) {
    const std::string dir = data + "/faust_r";
    const TriangleMesh src = LoadMesh(dir + "/off/tr_reg_000.off").mesh;
    const SpectralShape S = PrepareSpectralShape(src, base);
    const auto gs = ReadFaustVts(dir + "/corres/tr_reg_000.vts", src.num_vertices());
    for (const std::string b : {"010", "001", "004"}) {
      const TriangleMesh tgt = LoadMesh(dir + "/off/tr_reg_" + b + ".off").mesh;
      const SpectralShape T = PrepareSpectralShape(tgt, base);
      const auto gt = ReadFaustVts(dir + "/corres/tr_reg_" + b + ".vts", tgt.num_vertices());
      LandmarkPairs lm_TS;
      for (int line = 0; line < 5000; line += 800) lm_TS.pairs.emplace_back(gt[line], gs[line]);
      std::vector<MapPairScore> scores;
      for (const Variant& v : variants) {
        const auto t0 = std::chrono::steady_clock::now();
        const SurfaceMap P = SpectralMapBA(T, S, lm_TS, v.Options());
        const double t = Seconds(t0);
        std::printf("| FAUST 000→%s | %s | %.4f | – | %.2f (one map) |\n", b.c_str(),
                    v.Name().c_str(), GeodesicError(tgt, P, gs, gt), t);
        std::fflush(stdout);
        if (choose) {
          const SurfaceMap Q = SpectralMapBA(S, T, lm_TS.Reversed(), v.Options());
          scores.push_back(ScoreMapPair(src, tgt, P, Q));
        }
      }
      if (choose) {
        const int k = ChooseMapPair(scores);
        std::printf("| FAUST 000→%s | **chosen: %s** (flipped", b.c_str(),
                    variants[k].Name().c_str());
        for (const MapPairScore& sc : scores) std::printf(" %.3f", sc.flipped_fraction);
        std::printf(") | | | | %.4f |\n", scores[k].round_trip);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}

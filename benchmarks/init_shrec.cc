// Landmark-guided spectral initial maps on SHREC'07 (and a FAUST_r check): geodesic error of the
// initial maps, both directions, for several settings of the landmark guidance, as Markdown.
//   bench_init_shrec [--data DIR] [--faust] [--no-shrec] [--exact] [--class NAME ...] [--variant
//   W:PIN[:NORM[:POS]][/oW][/nz] | select[/oW] ...] [--tosca] [--only TEXT ...] [--choose]
// W = SpectralInitOptions::landmark_distance_weight, PIN = 0|1 (pin_landmarks), optionally
// W:PIN:NORM[:POS] with NORM = 0|1 (normalize_landmark_distances) and POS =
// landmark_position_weight; default variants
// 0:0 (the plain spectral initializer) and 1:1. SHREC'07: the per-class split of
// configs/manifests/shrec07.yaml (the first N landmark lines feed the initializer, the others
// measure the error; N = 5, 5, 9, 4 for glasses, airplane, teddy, plier); error = mean geodesic
// distance / √(target area) over the held-out landmarks (CGAL heat method with exact local patches
// below 0.1, or --exact). FAUST_r (--faust): 000→010, 000→001, 000→004, 7 landmarks (lines 1,
// 801, …, 4801), error over all 5000 ground-truth pairs, heat method, forward map only.
// /oW: orientation-preserving term of weight W; /nz: no ZoomOut; --only: just the pairs whose label
// ("teddy 161→162", "TOSCA 8_man_02→…") contains one of the texts; select: the three guidance
// candidates chosen as init-map --select-guidance does. --tosca: the six TOSCA man <-> woman
// pairs (landmarks .vts lines 0, 128, …, 768; error over all 900 lines). Flipped: large flipped
// mapped triangles over the source's faces (CheckOrientation).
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

#include "libmatch/eval/distortion.h"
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
  double orientation_weight = 0.0;  // /oW: FunctionalMapOptions::orientation_weight
  bool no_zoomout = false;          // /nz: the fitted 35×35 map converted directly
  bool select = false;              // select[/oW]: DefaultGuidanceCandidates + ChooseMapPair
  std::string Name() const {
    char s[160];
    if (select)
      std::snprintf(s, sizeof s, "select");
    else
      std::snprintf(s, sizeof s, "dist %g%s, pos %g%s", weight, normalize ? " normalised" : "",
                    position_weight, pin ? ", pin" : "");
    std::string out = s;
    if (orientation_weight > 0) {
      std::snprintf(s, sizeof s, ", orient %g", orientation_weight);
      out += s;
    }
    if (no_zoomout) out += ", no ZoomOut";
    return out;
  }
  SpectralInitOptions Options() const {
    SpectralInitOptions o;
    o.landmark_distance_weight = weight;
    o.pin_landmarks = pin;
    o.normalize_landmark_distances = normalize;
    o.landmark_position_weight = position_weight;
    o.fmap.orientation_weight = orientation_weight;
    o.zoomout = !no_zoomout;
    return o;
  }
};

// Both maps of one variant on prepared shapes (P: S → T, a point of T per vertex of S), the
// chosen candidate for select variants.
struct VariantMaps {
  SurfaceMap P, Q;
  int chosen = -1;
};
VariantMaps RunVariant(const Variant& v, const TriangleMesh& Sm, const TriangleMesh& Tm,
                       const SpectralShape& S, const SpectralShape& T, const LandmarkPairs& lm_TS) {
  VariantMaps out;
  if (!v.select) {
    out.P = SpectralMapBA(T, S, lm_TS, v.Options());
    out.Q = SpectralMapBA(S, T, lm_TS.Reversed(), v.Options());
    return out;
  }
  const std::vector<SpectralInitOptions> candidates = DefaultGuidanceCandidates(v.Options());
  std::vector<MapPairScore> scores;
  std::vector<VariantMaps> maps(candidates.size());
  for (size_t c = 0; c < candidates.size(); ++c) {
    maps[c].P = SpectralMapBA(T, S, lm_TS, candidates[c]);
    maps[c].Q = SpectralMapBA(S, T, lm_TS.Reversed(), candidates[c]);
    scores.push_back(ScoreMapPair(Sm, Tm, maps[c].P, maps[c].Q));
  }
  const int chosen = ChooseMapPair(scores);
  out = std::move(maps[chosen]);
  out.chosen = chosen;
  return out;
}

// Large flipped mapped triangles of P (source → target) over the source's faces.
double FlippedFraction(const TriangleMesh& source, const TriangleMesh& target,
                       const SurfaceMap& P) {
  return static_cast<double>(CheckOrientation(source, target, P).num_flipped_large) /
         std::max(1, source.num_faces());
}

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

// MapPairScore::flipped_fraction from the two maps' fractions (each over its source's faces).
double PairFlipped(const TriangleMesh& S, const TriangleMesh& T, double flip_fwd, double flip_bwd) {
  return (flip_fwd * S.num_faces() + flip_bwd * T.num_faces()) / (S.num_faces() + T.num_faces());
}

const char* ChosenText(int chosen) {
  static const char* names[] = {" → none", " → moderate", " → strong"};
  return chosen >= 0 && chosen < 3 ? names[chosen] : "";
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = LIBMATCH_SOURCE_DIR "/../shared/data";
  bool faust = false, shrec = true, tosca = false, choose = false;
  std::vector<Variant> variants;
  std::vector<std::string> only_classes, only_pairs;  // --only: pairs whose label contains it
  const auto skip_pair = [&only_pairs](const std::string& label) {
    if (only_pairs.empty()) return false;
    for (const std::string& p : only_pairs)
      if (label.find(p) != std::string::npos) return false;
    return true;
  };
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
    else if (a == "--tosca")
      tosca = true;
    else if (a == "--only" && i + 1 < argc)
      only_pairs.push_back(argv[++i]);
    else if (a == "--variant" && i + 1 < argc) {
      std::string v = argv[++i];
      Variant x;
      // suffixes: /oW orientation weight, /nz no ZoomOut
      for (size_t slash; (slash = v.rfind('/')) != std::string::npos; v = v.substr(0, slash)) {
        const std::string suffix = v.substr(slash + 1);
        if (suffix == "nz")
          x.no_zoomout = true;
        else if (!suffix.empty() && suffix[0] == 'o')
          x.orientation_weight = std::atof(suffix.c_str() + 1);
        else {
          std::fprintf(stderr, "unknown variant suffix /%s\n", suffix.c_str());
          return 2;
        }
      }
      if (v == "select") {
        x.select = true;
        variants.push_back(x);
        continue;
      }
      const size_t colon = v.find(':');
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
      "| pair | variant | error fwd | error bwd | flipped fwd | flipped bwd | time [s] (both "
      "maps) | round trips | flipped (select's) |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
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
    std::map<std::string, double> overall_flips;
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
      std::vector<double> sums(variants.size(), 0.0), flips(variants.size(), 0.0);
      double chosen_sum = 0.0, chosen_flips = 0.0;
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
          if (skip_pair(label)) continue;
          if (g_print_rms)
            std::printf("| %s | landmark Kabsch rms %.4f (unit area) |\n", label.c_str(),
                        AlignByLandmarks(T.spectral.V, S.spectral.V, lm_TS).rms_error);
          std::vector<MapPairScore> scores;
          std::vector<std::pair<double, double>> errors;
          std::vector<double> pair_flips;
          for (size_t v = 0; v < variants.size(); ++v) {
            const auto t0 = std::chrono::steady_clock::now();
            const VariantMaps m =
                RunVariant(variants[v], S.mesh, T.mesh, S.spectral, T.spectral, lm_TS);
            const double t = Seconds(t0);
            const double fwd = GeodesicError(T.mesh, m.P, eval_S, eval_T);
            const double bwd = GeodesicError(S.mesh, m.Q, eval_T, eval_S);
            const double flip_fwd = FlippedFraction(S.mesh, T.mesh, m.P);
            const double flip_bwd = FlippedFraction(T.mesh, S.mesh, m.Q);
            const Reversibility rev = ComputeReversibility(S.mesh, T.mesh, m.P, m.Q);
            std::printf("| %s | %s%s | %.4f | %.4f | %.4f | %.4f | %.2f | %.4f | %.4f |\n",
                        label.c_str(), variants[v].Name().c_str(), ChosenText(m.chosen), fwd, bwd,
                        flip_fwd, flip_bwd, t, rev.source_round_trip + rev.target_round_trip,
                        PairFlipped(S.mesh, T.mesh, flip_fwd, flip_bwd));
            std::fflush(stdout);
            sums[v] += fwd + bwd;
            flips[v] += flip_fwd + flip_bwd;
            overall[variants[v].Name()].push_back(fwd);
            overall[variants[v].Name()].push_back(bwd);
            overall_flips[variants[v].Name()] += flip_fwd + flip_bwd;
            if (choose) scores.push_back(ScoreMapPair(S.mesh, T.mesh, m.P, m.Q));
            errors.emplace_back(fwd, bwd);
            pair_flips.push_back(flip_fwd + flip_bwd);
          }
          if (choose) {
            const int k = ChooseMapPair(scores);
            std::printf("| %s | **chosen: %s** (flipped", label.c_str(),
                        variants[k].Name().c_str());
            for (const MapPairScore& sc : scores) std::printf(" %.3f", sc.flipped_fraction);
            std::printf(") | %.4f | %.4f | | | | %.4f | |\n", errors[k].first, errors[k].second,
                        scores[k].round_trip);
            std::fflush(stdout);
            chosen_sum += errors[k].first + errors[k].second;
            chosen_flips += pair_flips[k];
            overall["chosen"].push_back(errors[k].first);
            overall["chosen"].push_back(errors[k].second);
            overall_flips["chosen"] += pair_flips[k];
          }
          count += 2;
        }
      for (size_t v = 0; v < variants.size() && count > 0; ++v)
        std::printf("| **%s mean** (%d maps) | %s | %.4f | | %.4f | | | |\n", c.name.c_str(), count,
                    variants[v].Name().c_str(), sums[v] / count, flips[v] / count);
      if (choose && count > 0)
        std::printf("| **%s mean** (%d maps) | chosen | %.4f | | %.4f | | | |\n", c.name.c_str(),
                    count, chosen_sum / count, chosen_flips / count);
      std::fflush(stdout);
    }
    std::vector<std::string> names;
    for (const Variant& v : variants) names.push_back(v.Name());
    if (choose) names.push_back("chosen");
    for (const std::string& name : names) {
      double s = 0;
      for (double e : overall[name]) s += e;
      std::printf("| **all classes mean** | %s | %.4f | | %.4f | | | |\n", name.c_str(),
                  s / overall[name].size(), overall_flips[name] / overall[name].size());
    }
  }
  if (tosca) {
    // The six man <-> woman pairs of benchmarks/noniso_pairs.sh: landmarks = .vts lines 0, 128,
    // …, 768; error over all lines (dense ground truth), both maps.
    const std::string dir = data + "/tosca_noniso";
    std::ifstream list(dir + "/test_pairs.txt");
    std::map<std::string, std::vector<double>> sum;
    std::map<std::string, double> sum_flips;
    for (std::string a, b; list >> a >> b;) {
      if (skip_pair("TOSCA " + a + "→" + b)) continue;
      const TriangleMesh Sm = LoadMesh(dir + "/off/" + a + ".off").mesh;
      const TriangleMesh Tm = LoadMesh(dir + "/off/" + b + ".off").mesh;
      const SpectralShape S = PrepareSpectralShape(Sm, base);
      const SpectralShape T = PrepareSpectralShape(Tm, base);
      const auto gs = ReadFaustVts(dir + "/corres/" + a + ".vts", Sm.num_vertices());
      const auto gt = ReadFaustVts(dir + "/corres/" + b + ".vts", Tm.num_vertices());
      LandmarkPairs lm_TS;
      for (size_t line = 0; line <= 768 && line < gs.size(); line += 128)
        lm_TS.pairs.emplace_back(gt[line], gs[line]);
      for (const Variant& v : variants) {
        const auto t0 = std::chrono::steady_clock::now();
        const VariantMaps m = RunVariant(v, Sm, Tm, S, T, lm_TS);
        const double t = Seconds(t0);
        const double fwd = GeodesicError(Tm, m.P, gs, gt);
        const double bwd = GeodesicError(Sm, m.Q, gt, gs);
        const double flip_fwd = FlippedFraction(Sm, Tm, m.P);
        const double flip_bwd = FlippedFraction(Tm, Sm, m.Q);
        const Reversibility rev = ComputeReversibility(Sm, Tm, m.P, m.Q);
        std::printf("| TOSCA %s→%s | %s%s | %.4f | %.4f | %.4f | %.4f | %.2f | %.4f | %.4f |\n",
                    a.c_str(), b.c_str(), v.Name().c_str(), ChosenText(m.chosen), fwd, bwd,
                    flip_fwd, flip_bwd, t, rev.source_round_trip + rev.target_round_trip,
                    PairFlipped(Sm, Tm, flip_fwd, flip_bwd));
        std::fflush(stdout);
        sum[v.Name()].push_back(fwd + bwd);
        sum_flips[v.Name()] += flip_fwd + flip_bwd;
      }
    }
    for (const Variant& v : variants) {
      double s = 0;
      for (double e : sum[v.Name()]) s += e;
      const double n = 2.0 * std::max<size_t>(1, sum[v.Name()].size());
      std::printf("| **TOSCA mean** | %s | %.4f | | %.4f | | | |\n", v.Name().c_str(), s / n,
                  sum_flips[v.Name()] / n);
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

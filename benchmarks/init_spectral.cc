// Initial maps on the benchmark data: accuracy and time of each initializer, printed as Markdown.
//   bench_init_spectral [--data DIR] [--repeat N] [--faust-only | --shrec-only] [--spectral-only]
//                       [PAIR ...]
// PAIR = 000-010 (FAUST_r ids); default: the ten intra pairs of test_pairs.txt restricted to the
// meshes present, the nine inter pairs 000-010 … 080-090, and all pairs within each SHREC'07 class.
// FAUST_r landmarks: 7 ground-truth pairs (lines 1, 801, …, 4801 of the .vts files); error: mean
// over the 5000 ground-truth pairs. SHREC'07: odd landmark lines constrain, even lines measure.
// Error = Euclidean distance from the mapped point to the true vertex / √(target area): a lower
// bound of the geodesic error used by the paper (geodesics were not available to this module).
// "mirrored" = the same error against the left/right-swapped ground truth (FAUST_r .sym.vts).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "libmatch/eval/euclidean_error.h"
#include "libmatch/init/nearest_init.h"
#include "libmatch/init/orbifold_tutte.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

using namespace libmatch;

namespace {

struct Method {
  std::string name;
  std::function<InitialMaps(const TriangleMesh&, const TriangleMesh&, const LandmarkPairs&)> run;
};

bool g_spectral_only = false;

std::vector<Method> Methods() {
  std::vector<Method> m;
  m.push_back({"spectral FM 35", [](auto& s, auto& t, auto& lm) {
                 SpectralInitOptions o;
                 o.zoomout = false;
                 return SpectralInitialMaps(s, t, lm, o);
               }});
  m.push_back({"spectral FM 35 + ZoomOut 20→100", [](auto& s, auto& t, auto& lm) {
                 return SpectralInitialMaps(s, t, lm, SpectralInitOptions{});
               }});
  if (g_spectral_only) return m;
  m.push_back({"orbifold (4,4,2), first 3 landmarks",
               [](auto& s, auto& t, auto& lm) { return OrbifoldInitialMaps(s, t, lm); }});
  m.push_back({"orbifold (2,2,2,2), first 4 landmarks", [](auto& s, auto& t, auto& lm) {
                 return OrbifoldInitialMaps(s, t, lm, OrbifoldType::k2222);
               }});
  m.push_back({"nearest, ICP", [](auto& s, auto& t, auto& lm) {
                 return NearestInitialMaps(s, t, lm, NearestInitOptions{}).maps;
               }});
  m.push_back({"nearest, landmarks+ICP", [](auto& s, auto& t, auto& lm) {
                 NearestInitOptions o;
                 o.alignment = RigidAlignmentMethod::kLandmarksThenIcp;
                 return NearestInitialMaps(s, t, lm, o).maps;
               }});
  return m;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Runs every method on one pair and prints a row each; errors use (src_eval, tgt_eval) and the
// optional mirrored target ids.
void RunPair(const std::string& label, const TriangleMesh& src, const TriangleMesh& tgt,
             const LandmarkPairs& lm, const std::vector<int>& src_eval,
             const std::vector<int>& tgt_eval, const std::vector<int>* tgt_eval_mirrored,
             int repeat, std::vector<std::vector<double>>* errors) {
  const std::vector<Method> methods = Methods();
  for (size_t m = 0; m < methods.size(); ++m) {
    std::vector<double> times;
    InitialMaps maps;
    try {
      for (int r = 0; r < repeat; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        maps = methods[m].run(src, tgt, lm);
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
    } catch (const InputError& e) {
      std::printf("| %s | %s | refused: %s | | | |\n", label.c_str(), methods[m].name.c_str(),
                  e.what());
      continue;
    }
    const double fwd = MeanEuclideanError(maps.forward, tgt, src_eval, tgt_eval);
    const double bwd = MeanEuclideanError(maps.backward, src, tgt_eval, src_eval);
    char mirrored[32] = "–";
    if (tgt_eval_mirrored)
      std::snprintf(mirrored, sizeof mirrored, "%.4f",
                    MeanEuclideanError(maps.forward, tgt, src_eval, *tgt_eval_mirrored));
    std::printf("| %s | %s | %.4f | %s | %.4f | %.2f |\n", label.c_str(), methods[m].name.c_str(),
                fwd, mirrored, bwd, Median(times));
    std::fflush(stdout);
    (*errors)[m].push_back(fwd);
  }
}

void PrintMeans(const std::string& group, const std::vector<std::vector<double>>& errors) {
  const std::vector<Method> methods = Methods();
  for (size_t m = 0; m < methods.size(); ++m) {
    if (errors[m].empty()) continue;
    double s = 0.0;
    for (double e : errors[m]) s += e;
    std::printf("| **%s mean** | %s | %.4f | | | |\n", group.c_str(), methods[m].name.c_str(),
                s / errors[m].size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = LIBMATCH_SOURCE_DIR "/../shared/data";
  int repeat = 1;
  bool faust = true, shrec = true;
  std::vector<std::string> pairs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
      data = argv[++i];
    else if (a == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--faust-only")
      shrec = false;
    else if (a == "--spectral-only")
      g_spectral_only = true;
    else if (a == "--shrec-only")
      faust = false;
    else
      pairs.push_back(a), shrec = false;
  }
  if (!std::ifstream(data + "/README.md")) {
    std::printf("no benchmark data at %s\n", data.c_str());
    return 0;
  }
  std::printf("| pair | method | error fwd | error fwd vs mirrored GT | error bwd | time [s] |\n");
  std::printf("|---|---|---|---|---|---|\n");
  if (faust) {
    const std::string dir = data + "/faust_r";
    std::vector<std::pair<std::string, std::string>> list;
    if (!pairs.empty()) {
      for (const auto& p : pairs) list.emplace_back(p.substr(0, 3), p.substr(4, 3));
    } else {
      std::ifstream in(dir + "/test_pairs.txt");
      std::string a, b;
      while (in >> a >> b) {
        a = a.substr(7), b = b.substr(7);
        if (std::ifstream(dir + "/off/tr_reg_" + a + ".off") &&
            std::ifstream(dir + "/off/tr_reg_" + b + ".off"))
          list.emplace_back(a, b);
      }
      for (int s = 0; s < 9; ++s) {
        char x[4], y[4];
        std::snprintf(x, 4, "%03d", 10 * s), std::snprintf(y, 4, "%03d", 10 * (s + 1));
        list.emplace_back(x, y);
      }
    }
    std::vector<std::vector<double>> intra(Methods().size()), inter(Methods().size());
    for (const auto& [a, b] : list) {
      const TriangleMesh src = LoadMesh(dir + "/off/tr_reg_" + a + ".off").mesh;
      const TriangleMesh tgt = LoadMesh(dir + "/off/tr_reg_" + b + ".off").mesh;
      const auto gs = ReadFaustVts(dir + "/corres/tr_reg_" + a + ".vts", src.num_vertices());
      const auto gt = ReadFaustVts(dir + "/corres/tr_reg_" + b + ".vts", tgt.num_vertices());
      const auto gt_sym =
          ReadFaustVts(dir + "/corres/tr_reg_" + b + ".sym.vts", tgt.num_vertices());
      LandmarkPairs lm;
      for (int line = 0; line < 5000; line += 800) lm.pairs.emplace_back(gs[line], gt[line]);
      const bool same_subject = a.substr(0, 2) == b.substr(0, 2);
      RunPair("FAUST " + a + "→" + b, src, tgt, lm, gs, gt, &gt_sym, repeat,
              same_subject ? &intra : &inter);
    }
    PrintMeans("FAUST intra", intra);
    PrintMeans("FAUST inter", inter);
  }
  if (shrec) {
    const std::string dir = data + "/shrec07";
    const std::vector<std::pair<std::string, std::vector<int>>> classes = {
        {"glasses", {41, 42, 43}},
        {"airplane", {61, 62, 63}},
        {"teddy", {161, 162, 163}},
        {"plier", {201, 202, 203}}};
    for (const auto& [name, ids] : classes) {
      std::vector<std::vector<double>> errors(Methods().size());
      for (size_t i = 0; i < ids.size(); ++i)
        for (size_t j = i + 1; j < ids.size(); ++j) {
          const std::string a = std::to_string(ids[i]), b = std::to_string(ids[j]);
          const TriangleMesh src = LoadMesh(dir + "/meshes/" + a + ".off").mesh;
          const TriangleMesh tgt = LoadMesh(dir + "/meshes/" + b + ".off").mesh;
          const auto ls = ReadShrecLandmarks(dir + "/landmarks/" + a + ".vts", src.num_vertices());
          const auto lt = ReadShrecLandmarks(dir + "/landmarks/" + b + ".vts", tgt.num_vertices());
          LandmarkPairs lm;
          std::vector<int> es, et;
          for (size_t k = 0; k < std::min(ls.size(), lt.size()); ++k) {
            if (k % 2 == 0)
              lm.pairs.emplace_back(ls[k], lt[k]);
            else
              es.push_back(ls[k]), et.push_back(lt[k]);
          }
          RunPair("SHREC " + name + " " + a + "→" + b, src, tgt, lm, es, et, nullptr, repeat,
                  &errors);
        }
      PrintMeans("SHREC " + name, errors);
    }
  }
  return 0;
}

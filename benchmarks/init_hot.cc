// Time of the HOT initial maps (both directions) on a 5K × 5K pair: median over repeats of the
// two embeddings, the two compositions and the total (file reading excluded), as Markdown.
//   bench_init_hot [--repeat N] [SOURCE.off TARGET.off SOURCE.vts TARGET.vts LINES]
// Default: FAUST_r 000→010 with the 7 landmark lines 1, 801, …, 4801 (1-based .vts lines) from
// ../shared/data next to the source tree.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  int repeat = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      files.push_back(argv[i]);
  }
  const std::string d = std::string(LIBMATCH_SOURCE_DIR) + "/../shared/data/faust_r/";
  if (files.empty())
    files = {d + "off/tr_reg_000.off", d + "off/tr_reg_010.off", d + "corres/tr_reg_000.vts",
             d + "corres/tr_reg_010.vts", "1,801,1601,2401,3201,4001,4801"};
  if (files.size() != 5) {
    std::fprintf(
        stderr,
        "usage: bench_init_hot [--repeat N] [SOURCE.off TARGET.off SOURCE.vts TARGET.vts LINES]\n");
    return kExitBadInput;
  }
  try {
    const TriangleMesh source = LoadMesh(files[0]).mesh, target = LoadMesh(files[1]).mesh;
    const std::vector<int> a = ReadVts(files[2], source.num_vertices()),
                           b = ReadVts(files[3], target.num_vertices());
    LandmarkPairs landmarks;
    std::stringstream lines(files[4]);
    for (std::string item; std::getline(lines, item, ',');) {
      const int k = std::stoi(item) - 1;
      if (k < 0 || k >= static_cast<int>(std::min(a.size(), b.size())))
        throw InputError("line " + item + " outside the .vts files");
      landmarks.pairs.emplace_back(a[k], b[k]);
    }
    std::vector<int> cs, ct;
    for (int k : ConeCutOrder(source, [&] {
           std::vector<int> c;
           for (const auto& p : landmarks.pairs) c.push_back(p.first);
           return c;
         }()))
      cs.push_back(landmarks.pairs[k].first), ct.push_back(landmarks.pairs[k].second);
    std::vector<double> embed_s, embed_t, compose, total;
    int iterations_s = 0, iterations_t = 0;
    for (int r = 0; r < repeat; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      const HyperbolicEmbedding es = HyperbolicTutteEmbedding(source, cs);
      embed_s.push_back(Seconds(t0));
      auto t1 = std::chrono::steady_clock::now();
      const HyperbolicEmbedding et = HyperbolicTutteEmbedding(target, ct);
      embed_t.push_back(Seconds(t1));
      auto t2 = std::chrono::steady_clock::now();
      const SurfaceMap P = ComposeHyperbolicEmbeddings(es, et, source.num_vertices());
      const SurfaceMap Q = ComposeHyperbolicEmbeddings(et, es, target.num_vertices());
      compose.push_back(Seconds(t2));
      auto t3 = std::chrono::steady_clock::now();
      const InitialMaps maps =
          HotInitialMaps(source, target, landmarks);  // the library entry point
      total.push_back(Seconds(t3));
      iterations_s = es.iterations, iterations_t = et.iterations;
    }
    std::printf(
        "| pair | #V | cones | Newton steps | embed source [s] | embed target [s] | compose both "
        "[s] | HotInitialMaps [s] |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    std::printf("| %s → %s | %d / %d | %d | %d / %d | %.2f | %.2f | %.2f | %.2f |\n",
                files[0].c_str(), files[1].c_str(), source.num_vertices(), target.num_vertices(),
                landmarks.size(), iterations_s, iterations_t, Median(embed_s), Median(embed_t),
                Median(compose), Median(total));
    std::printf("(medians of %d runs)\n", repeat);
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_init_hot: %s\n", e.what());
    return kExitBadInput;
  } catch (const SolveError& e) {
    std::fprintf(stderr, "bench_init_hot: %s\n", e.what());
    return kExitSolveFailed;
  }
  return kExitOk;
}

// Spectral initial maps on FAUST_r pairs: accuracy and time, printed as a table.
//   bench_init_spectral [DATA_DIR] [PAIR ...]     PAIR = 000-010 (default: the three pairs)
// Landmarks: 7 ground-truth pairs (lines 1, 801, ..., 4801 of the .vts files). Error: Euclidean
// distance between the mapped point and the ground-truth vertex over √(target area), mean over the
// 5000 ground-truth pairs (a stand-in for the geodesic error: Euclidean ≤ geodesic).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/triangle_mesh.h"

using namespace libmatch;

namespace {

TriangleMesh ReadOff(const std::string& path) {
  std::ifstream in(path);
  std::string magic;
  int nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  if (!in || magic != "OFF") throw std::runtime_error("cannot read OFF " + path);
  Vertices V(nv, 3);
  for (int i = 0; i < nv; ++i) in >> V(i, 0) >> V(i, 1) >> V(i, 2);
  Faces F(nf, 3);
  for (int f = 0; f < nf; ++f) {
    int n = 0;
    in >> n >> F(f, 0) >> F(f, 1) >> F(f, 2);
  }
  return TriangleMesh(V, F);
}

std::vector<int> ReadVts(const std::string& path) {  // 1-based ids → 0-based
  std::ifstream in(path);
  std::vector<int> ids;
  int v;
  while (in >> v) ids.push_back(v - 1);
  return ids;
}

double MeanError(const SurfaceMap& P, const TriangleMesh& target, const std::vector<int>& src,
                 const std::vector<int>& tgt) {
  double sum = 0.0;
  for (size_t k = 0; k < src.size(); ++k)
    sum += (P[src[k]].Evaluate(target.V(), target.F()) - target.V().row(tgt[k])).norm();
  return sum / src.size() / std::sqrt(target.total_area());
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = LIBMATCH_SOURCE_DIR "/../shared/data";
  std::vector<std::string> pairs;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.find('-') == 3 && a.size() == 7) pairs.push_back(a);
    else data = a;
  }
  if (pairs.empty()) pairs = {"000-010", "000-001", "000-004"};
  const std::string faust = data + "/faust_r";
  std::printf("| pair | method | fwd err | fwd err (mirrored GT) | bwd err | time [s] |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const std::string& pair : pairs) {
    const std::string a = pair.substr(0, 3), b = pair.substr(4, 3);
    const TriangleMesh src = ReadOff(faust + "/off/tr_reg_" + a + ".off");
    const TriangleMesh tgt = ReadOff(faust + "/off/tr_reg_" + b + ".off");
    const auto gt_s = ReadVts(faust + "/corres/tr_reg_" + a + ".vts");
    const auto gt_t = ReadVts(faust + "/corres/tr_reg_" + b + ".vts");
    const auto gt_t_sym = ReadVts(faust + "/corres/tr_reg_" + b + ".sym.vts");
    const auto gt_s_sym = ReadVts(faust + "/corres/tr_reg_" + a + ".sym.vts");
    LandmarkPairs lm;
    for (int line = 0; line < 5000; line += 800) lm.pairs.emplace_back(gt_s[line], gt_t[line]);
    for (int zoom = 0; zoom <= 1; ++zoom) {
      SpectralInitOptions opt;
      opt.zoomout = zoom == 1;
      const auto t0 = std::chrono::steady_clock::now();
      const InitialMaps maps = SpectralInitialMaps(src, tgt, lm, opt);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("| %s | %s | %.4f | %.4f | %.4f | %.2f |\n", pair.c_str(),
                  zoom ? "FM 35 + ZoomOut 20→100" : "FM 35", MeanError(maps.forward, tgt, gt_s, gt_t),
                  MeanError(maps.forward, tgt, gt_s, gt_t_sym), MeanError(maps.backward, src, gt_t, gt_s),
                  secs);
      (void)gt_s_sym;
    }
  }
  return 0;
}

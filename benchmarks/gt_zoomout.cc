// A near-ideal map for judging error measures (not an initializer: it reads the ground truth).
// The functional map of the ground-truth correspondence (least squares over every stride-th
// ground-truth pair, k0×k0) is refined by the spectral initializer's ZoomOut (k0 → 150, step 2,
// surface-point refinement) — what ZoomOut gives when the global layout is exactly right. Evaluate
// it on the pairs not used in the fit (lines ≢ 0 mod stride) to see the floor of a measure.
// --anchor W: ZoomOut also matches W·(target position of the nearest fitted pair's true image), as
// hot_zoomout matches HOT's image — hot_zoomout with a perfect global layout. --nearest: no
// ZoomOut, every source vertex goes to the true image of its nearest fitted pair (edge-path
// distance): a map of uniform, bounded error.
//   bench_gt_zoomout SOURCE.off TARGET.off SOURCE.vts TARGET.vts OUT.map [--k0 K] [--stride S]
//                    [--anchor W | --nearest]
// (.vts: 1-based vertex ids, line k ↔ line k; defaults K = 20, S = 2, W = 0.)
#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/edge_path_distances.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

int main(int argc, char** argv) {
  using namespace libmatch;
  int k0 = 20, stride = 2;
  double anchor = 0.0;
  bool nearest = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--k0") && i + 1 < argc)
      k0 = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--stride") && i + 1 < argc)
      stride = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--anchor") && i + 1 < argc)
      anchor = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--nearest"))
      nearest = true;
    else
      files.push_back(argv[i]);
  }
  if (files.size() != 5 || k0 < 1 || stride < 1) {
    std::fprintf(stderr,
                 "usage: bench_gt_zoomout SOURCE.off TARGET.off SOURCE.vts TARGET.vts OUT.map "
                 "[--k0 K] [--stride S] [--anchor W | --nearest]\n");
    return kExitBadInput;
  }
  try {
    const TriangleMesh source = LoadMesh(files[0]).mesh, target = LoadMesh(files[1]).mesh;
    const std::vector<int> a = ReadVts(files[2], source.num_vertices()),
                           b = ReadVts(files[3], target.num_vertices());
    if (a.size() != b.size()) throw InputError("the .vts files have different lengths");
    SpectralInitOptions o;
    const SpectralShape S = PrepareSpectralShape(source, o), T = PrepareSpectralShape(target, o);
    // P is the map "B → A" with A = target, B = source; ZoomOut matches rows of Φ_A C_ABᵀ against
    // Φ_B, so the fit asks Φ_T(t_k) C_ABᵀ ≈ Φ_S(s_k) over the used pairs.
    std::vector<int> used;
    for (size_t k = 0; k < a.size(); k += stride) used.push_back(static_cast<int>(k));
    Eigen::MatrixXd PhiT(used.size(), k0), PhiS(used.size(), k0);
    for (size_t r = 0; r < used.size(); ++r) {
      PhiT.row(r) = T.spectrum.eigenvectors.row(b[used[r]]).head(k0);
      PhiS.row(r) = S.spectrum.eigenvectors.row(a[used[r]]).head(k0);
    }
    // The true image (target vertex) of each source vertex's nearest fitted pair.
    std::vector<int> fitted_sources;
    for (int k : used) fitted_sources.push_back(a[k]);
    const Eigen::MatrixXd d = EdgePathDistances(source.V(), source.F(), fitted_sources);
    Eigen::VectorXi nearest_image(source.num_vertices());
    for (int v = 0; v < source.num_vertices(); ++v) {
      Eigen::Index k;
      d.row(v).minCoeff(&k);
      nearest_image(v) = b[used[k]];
    }
    const Eigen::MatrixXd Ct = PhiT.colPivHouseholderQr().solve(PhiS);
    ZoomOutGuidance guide;
    if (anchor > 0.0) {
      guide.features_A = anchor * T.V;
      guide.features_B.resize(source.num_vertices(), 3);
      for (int v = 0; v < source.num_vertices(); ++v)
        guide.features_B.row(v) = anchor * T.V.row(nearest_image(v));
    }
    const SurfaceMap P = nearest ? SurfaceMap::FromVertexMap(nearest_image, target.F())
                                 : ZoomOutMapBA(T, S, Ct.transpose(), LandmarkPairs(), o, &guide);
    WriteSurfaceMap(files[4], P, target.num_vertices(), target.num_faces());
    std::printf("fitted on %zu of %zu ground-truth pairs, k0 = %d; wrote %s\n", used.size(),
                a.size(), k0, files[4].c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_gt_zoomout: %s\n", e.what());
    return kExitBadInput;
  } catch (const SolveError& e) {
    std::fprintf(stderr, "bench_gt_zoomout: %s\n", e.what());
    return kExitSolveFailed;
  }
  return kExitOk;
}

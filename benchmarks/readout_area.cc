// Where a curvature-channel read-out pays its area distortion and where it gains curvature
// alignment (issue 14, branch areaguard). Compares two maps of one pair, A (the plain read-out)
// and B (a read-out with the channel): per-triangle |log a/â| (eval/distortion.h AreaDistortion)
// and per-vertex curvature error m_i (H̃(P_i) − H_i)² (eval/curvature.h, unit area); then
// simulates an area guard on B: the corners of triangles whose area distortion exceeds A's by
// more than a tolerance are reset to A's rows, until none is left (all three corners, as
// the guard of branch areaguard; or only the corner whose row moved farthest, or the one with the
// least curvature gain). With MAP_B a comma-separated list of read-outs in decreasing channel
// scale, also a stepped guard: each round moves such corners one read-out down, the last step to A.
// Mapped triangles below 1e-12 of their rest area count as distortion 10 in the means
// (AreaDistortion: infinite; the evaluation's mean leaves them out). No output files;
// docs/nonisometric.md, "Area guard of the read-out".
//   bench_readout_area SOURCE TARGET MAP_A MAP_B[,MAP_B2,...] [TOL ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/vertex_faces.h"

using namespace libmatch;

namespace {

Eigen::VectorXd Area(const TriangleMesh& s, const TriangleMesh& t, const SurfaceMap& P) {
  return AreaDistortion(s.V(), P.Apply(t.V(), t.F()), s.F(), s.total_area(), t.total_area());
}

double Finite(double x) { return std::isfinite(x) ? x : 10.0; }

double Mean(const Eigen::VectorXd& d) {
  double sum = 0;
  for (int i = 0; i < d.size(); ++i) sum += Finite(d(i));
  return sum / d.size();
}

// Share of the positive part of `delta` held by the top `frac` entries.
double TopShare(std::vector<double> delta, double frac) {
  std::sort(delta.begin(), delta.end(), std::greater<double>());
  double total = 0, top = 0;
  const int n = static_cast<int>(frac * delta.size());
  for (size_t i = 0; i < delta.size(); ++i) {
    if (delta[i] <= 0) break;
    total += delta[i];
    if (static_cast<int>(i) < n) top += delta[i];
  }
  return total > 0 ? top / total : 0;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min<size_t>(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s SOURCE TARGET MAP_A MAP_B [TOL ...]\n", argv[0]);
    return 2;
  }
  const MeshData sd = ReadMesh(argv[1]), td = ReadMesh(argv[2]);
  const TriangleMesh s(sd.V, sd.F), t(td.V, td.F);
  const SurfaceMap A = ReadSurfaceMap(argv[3], s.num_vertices(), t.num_vertices(), t.num_faces());
  // MAP_B may list several maps, comma-separated, in decreasing channel scale: the guard then moves
  // the corners of a triangle over the tolerance one map down (the last one: A) per round.
  std::vector<SurfaceMap> levels;
  {
    std::string list = argv[4];
    for (size_t start = 0;;) {
      const size_t comma = list.find(',', start);
      levels.push_back(ReadSurfaceMap(list.substr(start, comma - start), s.num_vertices(),
                                      t.num_vertices(), t.num_faces()));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  const SurfaceMap B = levels.front();
  const UnitAreaCurvatures H =
      ComputeUnitAreaCurvatures(s, t, false, CurvatureEstimator::kCotangent);
  const Eigen::VectorXd mass = s.vertex_mass() / s.total_area();
  auto err = [&](const SurfaceMap& P) {
    const Eigen::VectorXd pulled = P.Apply(H.target, t.F()).col(0);
    return Eigen::VectorXd(mass.array() * (pulled - H.source).array().square());
  };
  const Eigen::VectorXd dA = Area(s, t, A), dB = Area(s, t, B);
  const Eigen::VectorXd eA = err(A), eB = err(B);
  const int nf = s.num_faces(), nv = s.num_vertices();
  std::printf("curvature error A %.4f B %.4f (B/A %.3f); area mean A %.4f B %.4f\n",
              std::sqrt(eA.sum()), std::sqrt(eB.sum()), std::sqrt(eB.sum() / eA.sum()), Mean(dA),
              Mean(dB));

  // Area cost per triangle and its concentration.
  std::vector<double> dd(nf);
  double pos = 0, net = 0;
  for (int f = 0; f < nf; ++f) {
    dd[f] = Finite(dB(f)) - Finite(dA(f));
    net += dd[f];
    pos += std::max(0.0, dd[f]);
  }
  std::printf(
      "area cost: net %.4f per triangle, positive part %.4f; share of the positive part in "
      "the top 1%% %.2f, 5%% %.2f, 10%% %.2f, 20%% %.2f of the triangles\n",
      net / nf, pos / nf, TopShare(dd, 0.01), TopShare(dd, 0.05), TopShare(dd, 0.1),
      TopShare(dd, 0.2));
  // Curvature gain per vertex (squared error, mass-weighted) and its concentration.
  std::vector<double> gain(nv);
  double gnet = 0, gpos = 0;
  for (int i = 0; i < nv; ++i) {
    gain[i] = eA(i) - eB(i);
    gnet += gain[i];
    gpos += std::max(0.0, gain[i]);
  }
  std::printf(
      "curvature gain (Σ m e²): net %.4f of A's %.4f, positive part %.4f; share in the top "
      "1%% %.2f, 5%% %.2f, 10%% %.2f, 20%% %.2f of the vertices\n",
      gnet, eA.sum(), gpos, TopShare(gain, 0.01), TopShare(gain, 0.05), TopShare(gain, 0.1),
      TopShare(gain, 0.2));

  // Co-location: the corners of the costliest triangles (top 5 % of dd) against the rest.
  const Vertices XA = A.Apply(t.V(), t.F()), XB = B.Apply(t.V(), t.F());
  const double unit = 1.0 / std::sqrt(t.total_area());
  std::vector<double> moveAll, absHAll;
  for (int i = 0; i < nv; ++i) {
    moveAll.push_back((XA.row(i) - XB.row(i)).norm() * unit);
    absHAll.push_back(std::abs(H.source(i)));
  }
  std::vector<double> sorted = dd;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  for (double frac : {0.01, 0.05}) {
    const double cut = std::max(1e-12, sorted[static_cast<int>(frac * nf)]);
    std::vector<char> costly(nv, 0);
    for (int f = 0; f < nf; ++f)
      if (dd[f] >= cut)
        for (int c = 0; c < 3; ++c) costly[s.F()(f, c)] = 1;
    std::vector<double> move, absH;
    double g = 0;
    int n = 0;
    for (int i = 0; i < nv; ++i)
      if (costly[i]) {
        ++n;
        g += gain[i];
        move.push_back(moveAll[i]);
        absH.push_back(absHAll[i]);
      }
    std::printf(
        "corners of the top %.0f%% costly triangles: %d vertices (%.1f%%), net gain there "
        "%.4f (%.0f%% of net); |H| median %.2f (all %.2f), move median %.4f p90 %.4f (all "
        "%.4f, %.4f)\n",
        frac * 100, n, 100.0 * n / nv, g, 100 * g / gnet, Quantile(absH, 0.5),
        Quantile(absHAll, 0.5), Quantile(move, 0.5), Quantile(move, 0.9), Quantile(moveAll, 0.5),
        Quantile(moveAll, 0.9));
  }
  // Incoherence: a row's move (B − A) against its 1-ring's mean move.
  {
    std::vector<std::vector<int>> nb(nv);
    for (int e = 0; e < s.num_edges(); ++e) {
      nb[s.edges()(e, 0)].push_back(s.edges()(e, 1));
      nb[s.edges()(e, 1)].push_back(s.edges()(e, 0));
    }
    std::vector<double> inc(nv);
    for (int i = 0; i < nv; ++i) {
      Eigen::RowVector3d m = Eigen::RowVector3d::Zero();
      for (int j : nb[i]) m += XB.row(j) - XA.row(j);
      if (!nb[i].empty()) m /= nb[i].size();
      inc[i] = ((XB.row(i) - XA.row(i)) - m).norm() * unit;
    }
    // gain of the rows by incoherence tercile
    std::vector<int> order(nv);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return inc[a] < inc[b]; });
    std::vector<double> vcost(nv, 0);  // area cost attributed to corners (1/3 each)
    for (int f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) vcost[s.F()(f, c)] += dd[f] / 3;
    std::printf("rows by incoherence of their move (|move − 1-ring mean move|), quintiles:");
    for (int q = 0; q < 5; ++q) {
      double g = 0, c = 0;
      for (int k = q * nv / 5; k < (q + 1) * nv / 5; ++k) {
        g += gain[order[k]];
        c += vcost[order[k]];
      }
      std::printf(" [%d: gain %.0f%% cost %.0f%%]", q, 100 * g / gnet, 100 * c / net);
    }
    std::printf("\n");
  }

  // Simulated guard.
  const VertexFaces vf(s);
  for (int a = 5; a < argc; ++a)
    for (int mode = 0; mode < 3; ++mode) {
      const double tol = std::stod(argv[a]);
      SurfaceMap M = B;
      std::vector<char> reset(nv, 0);
      int rounds = 0, nreset = 0;
      for (;;) {
        const Eigen::VectorXd dM = Area(s, t, M);
        std::vector<int> add;
        for (int f = 0; f < nf; ++f)
          if (Finite(dM(f)) > Finite(dA(f)) + tol) {
            if (mode == 0) {
              for (int c = 0; c < 3; ++c)
                if (!reset[s.F()(f, c)]) {
                  reset[s.F()(f, c)] = 1;
                  add.push_back(s.F()(f, c));
                }
            } else {  // only the corner not yet reset whose row moved farthest
              int best = -1;
              for (int c = 0; c < 3; ++c) {
                const int v = s.F()(f, c);
                if (reset[v]) continue;
                const bool better = mode == 1 ? moveAll[best < 0 ? v : best] <= moveAll[v]
                                              : gain[best < 0 ? v : best] >= gain[v];
                if (best < 0 || better) best = v;
              }
              if (best >= 0) {
                reset[best] = 1;
                add.push_back(best);
              }
            }
          }
        if (add.empty()) break;
        ++rounds;
        for (int v : add) M[v] = A[v];
        nreset += add.size();
      }
      const Eigen::VectorXd eM = err(M), dM = Area(s, t, M);
      std::printf(
          "guard %s tol %.3f: %d rows reset (%.1f%%) in %d rounds; curvature %.4f (B/A %.3f, "
          "M/A %.3f, gain kept %.0f%%), area mean %.4f (A %.4f, B %.4f)\n",
          mode == 2 ? "least-gain corner"
          : mode    ? "farthest corner"
                    : "all corners",
          tol, nreset, 100.0 * nreset / nv, rounds, std::sqrt(eM.sum()),
          std::sqrt(eB.sum() / eA.sum()), std::sqrt(eM.sum() / eA.sum()),
          100 * (std::sqrt(eA.sum()) - std::sqrt(eM.sum())) /
              (std::sqrt(eA.sum()) - std::sqrt(eB.sum())),
          Mean(dM), Mean(dA), Mean(dB));
    }
  if (levels.size() > 1) {
    levels.push_back(A);
    const int last = static_cast<int>(levels.size()) - 1;
    for (int a = 5; a < argc; ++a) {
      const double tol = std::stod(argv[a]);
      SurfaceMap M = B;
      std::vector<int> level(nv, 0);
      int rounds = 0;
      for (;;) {
        const Eigen::VectorXd dM = Area(s, t, M);
        std::vector<char> down(nv, 0);
        bool any = false;
        for (int f = 0; f < nf; ++f)
          if (Finite(dM(f)) > Finite(dA(f)) + tol)
            for (int c = 0; c < 3; ++c) {
              const int v = s.F()(f, c);
              if (level[v] < last) down[v] = 1, any = true;
            }
        if (!any) break;
        ++rounds;
        for (int v = 0; v < nv; ++v)
          if (down[v]) M[v] = levels[++level[v]][v];
      }
      const Eigen::VectorXd eM = err(M);
      std::vector<int> count(levels.size(), 0);
      for (int v = 0; v < nv; ++v) ++count[level[v]];
      std::printf(
          "stepped guard tol %.3f: %d rounds; curvature M/A %.3f, area mean %.4f; rows per "
          "level:",
          tol, rounds, std::sqrt(eM.sum() / eA.sum()), Mean(Area(s, t, M)));
      for (int c : count) std::printf(" %d", c);
      std::printf("\n");
    }
  }
  return 0;
}

#include "libmatch/init/hyperbolic_orbifold.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include "libmatch/init/cone_cut.h"
#include "libmatch/init/cotangent_laplacian.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

const Eigen::Matrix3d kMinkowski = Eigen::Vector3d(-1, 1, 1).asDiagonal();

// Reflection in the geodesic through hyperboloid points a, b: X ↦ X − 2⟨X, m⟩ m with m the
// unit spacelike normal of the plane spanned by a and b.
Eigen::Matrix3d ReflectionThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Vector3d m = kMinkowski * a.cross(b);  // ⟨m, a⟩ = ⟨m, b⟩ = 0
  m /= std::sqrt(MinkowskiDot(m, m));
  return Eigen::Matrix3d::Identity() - 2.0 * m * (kMinkowski * m).transpose();
}

// The inverse of a Lorentz matrix: J Λᵀ J.
Eigen::Matrix3d LorentzInverse(const Eigen::Matrix3d& L) {
  return kMinkowski * L.transpose() * kMinkowski;
}

// The boost taking the origin (1, 0, 0) to hyperboloid point q (a chart centred at q).
Eigen::Matrix3d BoostTo(const Eigen::Vector3d& q) {
  const double a = 1.0 / (1.0 + q(0));
  Eigen::Matrix3d T;
  T << q(0), q(1), q(2), q(1), 1.0 + a * q(1) * q(1), a * q(1) * q(2), q(2), a * q(1) * q(2),
      1.0 + a * q(2) * q(2);
  return T;
}

// A Lorentz matrix that fixes the origin up to round-off is a rotation: made exactly one, so that
// points within 1e-13 of a chart's centre keep their relative precision when moved.
Eigen::Matrix3d Cleaned(Eigen::Matrix3d M) {
  if (std::abs(M(1, 0)) + std::abs(M(2, 0)) > 1e-8) return M;
  const double angle = std::atan2(M(2, 1) - M(1, 2), M(1, 1) + M(2, 2));
  M << 1, 0, 0, 0, std::cos(angle), -std::sin(angle), 0, std::sin(angle), std::cos(angle);
  return M;
}

// X0 from the spatial part, so that a point near a chart's centre is exactly on the hyperboloid
// and its tiny spatial coordinates are kept as they are.
Eigen::Vector3d Lifted(Eigen::Vector3d x) {
  x(0) = std::sqrt(1.0 + x(1) * x(1) + x(2) * x(2));
  return x;
}

// Hyperbolic distance without cancellation: ⟨a − b, a − b⟩ = 4 sinh²(d/2), with a0 − b0 written
// through the spatial parts (a0² − b0² = |a_s|² − |b_s|² on the hyperboloid).
double CloseDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double d1 = a(1) - b(1), d2 = a(2) - b(2);
  const double d0 = ((a(1) + b(1)) * d1 + (a(2) + b(2)) * d2) / (a(0) + b(0));
  return 2.0 * std::asinh(0.5 * std::sqrt(std::max(0.0, d1 * d1 + d2 * d2 - d0 * d0)));
}

// Charts: 0 is the model itself, 1 + c the boost centred at corner c of Π. A part squeezed towards
// a cone (the exponential crush of a long protrusion ends at its cone) lives at ~1e-13 of the
// corner, where coordinates of the model keep 3 digits; in the corner's chart they keep 16.
struct Charts {
  std::vector<Eigen::Matrix3d> frame, inverse;  // chart → model, model → chart
  explicit Charts(const HyperbolicOrbifold& o) {
    frame.push_back(Eigen::Matrix3d::Identity());
    for (const Eigen::Vector3d& c : o.corners) frame.push_back(BoostTo(c));
    for (const Eigen::Matrix3d& T : frame) inverse.push_back(LorentzInverse(T));
  }
  int size() const { return static_cast<int>(frame.size()); }
  // The chart of model point x: the nearest corner within kRadius, else the model.
  int ChartOf(const Eigen::Vector3d& x) const {
    int best = 0;
    double best_distance = kRadius;
    for (int c = 1; c < size(); ++c) {
      const double d = HyperbolicDistance(x, frame[c].col(0));
      if (d < best_distance) best_distance = d, best = c;
    }
    return best;
  }
  // Coordinates in chart `to` of a point given in chart `from` after the isometry g.
  Eigen::Matrix3d Map(int from, const Eigen::Matrix3d& g, int to) const {
    return Cleaned(inverse[to] * g * frame[from]);
  }
  static constexpr double kRadius = 0.5;
};

int ConeOrderFor(int n) {
  int p = 2;
  while (n * (1.0 - 1.0 / p) <= 2.0 + 1e-12) ++p;  // hyperbolic: Σ (1 − 1/p) > 2
  return p;
}

// w(f, k): the share of face f in the weight of its edge (F(f,k), F(f,k+1)); the shares of the
// two faces at an edge sum to the (symmetric, positive) edge weight.
Eigen::MatrixX3d FaceEdgeWeights(const TriangleMesh& mesh, const HyperbolicTutteOptions& options) {
  const Faces& F = mesh.F();
  const Vertices& V = mesh.V();
  Eigen::MatrixX3d w(F.rows(), 3);
  if (options.weights == TutteWeights::kUniform) {
    w.setConstant(0.5);
  } else if (options.weights == TutteWeights::kCotangent) {
    const Eigen::SparseMatrix<double> L = CotangentLaplacian(V, F);
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        w(f, k) = 0.5 * std::max(-L.coeff(F(f, k), F(f, (k + 1) % 3)), options.min_weight);
  } else {
    // Mean value: corner i of the face adds tan(θ_i/2)/|x_i − x_j| to w_ij; symmetrised.
    for (int f = 0; f < F.rows(); ++f) {
      Eigen::Vector3d half_tan;
      for (int k = 0; k < 3; ++k) {
        const Eigen::RowVector3d a = V.row(F(f, (k + 1) % 3)) - V.row(F(f, k)),
                                 b = V.row(F(f, (k + 2) % 3)) - V.row(F(f, k));
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        half_tan(k) = std::max(std::tan(0.5 * angle), 1e-12);
      }
      for (int k = 0; k < 3; ++k) {
        const double len = std::max((V.row(F(f, (k + 1) % 3)) - V.row(F(f, k))).norm(), 1e-300);
        w(f, k) = 0.5 * (half_tan(k) + half_tan((k + 1) % 3)) / len;
      }
    }
  }
  return w;
}

// Starting positions (the reference's "pseudo-Tutte"): the cut's sides pinned on the straight
// Klein-model segments between their corners of Π (spaced by edge length along the path), the
// copies at the gluing's images, the rest by Tutte's equations in Klein coordinates, where
// geodesics are straight, so the start is an embedding. w: per-face half edge weights.
Eigen::MatrixX3d InitialEmbedding(const ConeCut& cut, const std::vector<int>& cones,
                                  const HyperbolicOrbifold& orbifold, const Eigen::MatrixX3d& w,
                                  const Vertices& V) {
  const int N = cut.num_cut_vertices();
  const int m = static_cast<int>(cones.size());
  Eigen::MatrixX3d X(N, 3);
  std::vector<char> fixed(N, 0);
  auto klein = [](const Eigen::Vector3d& x) { return Eigen::Vector2d(x(1) / x(0), x(2) / x(0)); };
  auto lift = [](const Eigen::Vector2d& k) -> Eigen::Vector3d {
    return Eigen::Vector3d(1.0, k(0), k(1)) / std::sqrt(std::max(1e-300, 1.0 - k.squaredNorm()));
  };
  for (int s = 0; s + 1 < m; ++s) {
    const int begin = cut.cone_path_index[s], end = cut.cone_path_index[s + 1];
    std::vector<double> length = {0.0};
    for (int i = begin + 1; i <= end; ++i)
      length.push_back(length.back() + (V.row(cut.path[i]) - V.row(cut.path[i - 1])).norm());
    const Eigen::Vector2d a = klein(orbifold.cone(s)), b = klein(orbifold.cone(s + 1));
    for (int i = begin; i <= end; ++i) {
      const int v = cut.path[i];
      const double t = length[i - begin] / length.back();
      X.row(v) = lift((1 - t) * a + t * b).transpose();
      fixed[v] = 1;
      if (cut.copy_of[v] >= 0) {
        Eigen::Vector3d image = orbifold.gluings[s] * X.row(v).transpose();
        if (i == begin) image = orbifold.cone_copy(s);  // an interior cone's copy is pinned
        if (i == end) image = orbifold.cone_copy(s + 1);
        X.row(cut.copy_of[v]) = image.transpose();
        fixed[cut.copy_of[v]] = 1;
      }
    }
  }
  for (int s = 0; s < m; ++s) X.row(cones[s]) = orbifold.cone(s).transpose();
  std::vector<int> unknown(N, -1);
  int num_unknowns = 0;
  for (int a = 0; a < N; ++a)
    if (!fixed[a]) unknown[a] = num_unknowns++;
  std::vector<Eigen::Triplet<double>> T;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(num_unknowns, 2);
  const Faces& CF = cut.cut_faces;
  for (int f = 0; f < CF.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int I = CF(f, k), J = CF(f, (k + 1) % 3);
      for (const auto& [a, b] : {std::pair<int, int>{I, J}, std::pair<int, int>{J, I}}) {
        if (unknown[a] < 0) continue;
        T.emplace_back(unknown[a], unknown[a], w(f, k));
        if (unknown[b] >= 0)
          T.emplace_back(unknown[a], unknown[b], -w(f, k));
        else
          rhs.row(unknown[a]) += w(f, k) * klein(X.row(b).transpose()).transpose();
      }
    }
  Eigen::SparseMatrix<double> A(num_unknowns, num_unknowns);
  A.setFromTriplets(T.begin(), T.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success)
    throw SolveError("hot: factorisation of the starting Tutte system failed");
  const Eigen::MatrixX2d k = ldlt.solve(rhs);
  if (!k.allFinite()) throw SolveError("hot: the starting Tutte system has no finite solution");
  for (int a = 0; a < N; ++a)
    if (unknown[a] >= 0) X.row(a) = lift(k.row(unknown[a]).transpose()).transpose();
  return X;
}

// D(i, j): length of the shortest edge path from cones[i] to cones[j] through no other cone (a
// path through cone k is not a leg the cut can take, and counting it makes tours tie exactly:
// i → k → j and i → j → k… cost the same when the shortest i → j passes through k).
Eigen::MatrixXd ConeToConeDistances(const TriangleMesh& mesh, const std::vector<int>& cones) {
  const int n = static_cast<int>(cones.size()), nv = mesh.num_vertices();
  std::vector<std::vector<int>> nbrs(nv);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    nbrs[mesh.edges()(e, 0)].push_back(mesh.edges()(e, 1));
    nbrs[mesh.edges()(e, 1)].push_back(mesh.edges()(e, 0));
  }
  std::vector<char> is_cone(nv, 0);
  for (int c : cones) is_cone[c] = 1;
  Eigen::MatrixXd D(n, n);
  std::vector<double> dist(nv);
  using Item = std::pair<double, int>;
  for (int i = 0; i < n; ++i) {
    std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    dist[cones[i]] = 0.0;
    queue.emplace(0.0, cones[i]);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[v] || (is_cone[v] && v != cones[i])) continue;  // other cones end paths
      for (int w : nbrs[v]) {
        const double nd = d + (mesh.V().row(v) - mesh.V().row(w)).norm();
        if (nd < dist[w]) dist[w] = nd, queue.emplace(nd, w);
      }
    }
    for (int j = 0; j < n; ++j) D(i, j) = dist[cones[j]];
  }
  return 0.5 * (D + D.transpose());  // exactly symmetric
}

}  // namespace

double MinkowskiDot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return -a(0) * b(0) + a(1) * b(1) + a(2) * b(2);
}

double HyperbolicDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acosh(std::max(1.0, -MinkowskiDot(a, b)));
}

HyperbolicOrbifold MakeHyperbolicOrbifold(int n) {
  if (n < 3)
    throw InputError("hot: a hyperbolic orbifold of the sphere needs at least 3 cones, got " +
                     std::to_string(n));
  HyperbolicOrbifold o;
  o.num_cones = n;
  o.cone_order = ConeOrderFor(n);
  const double half_angle = 0.5 * M_PI / o.cone_order;  // half the interior angle π/p of the n-gon
  // Regular n-gon about the origin: circumradius R and apothem a from the right triangle
  // (centre, mid-side, corner) with angles π/n, π/2, π/(2p).
  const double R = std::acosh(1.0 / (std::tan(M_PI / n) * std::tan(half_angle)));
  const double a = std::acosh(std::cos(half_angle) / std::sin(M_PI / n));
  // Corners at angles π/n + 2πk/n, so side vn v1 is centred on the +x axis; a boost by −a moves
  // its midpoint to the origin, the side onto the vertical diameter, the n-gon to x < 0 and σ
  // becomes X1 ↦ −X1.
  Eigen::Matrix3d boost;
  boost << std::cosh(a), -std::sinh(a), 0, -std::sinh(a), std::cosh(a), 0, 0, 0, 1;
  const Eigen::Matrix3d sigma = Eigen::Vector3d(1, -1, 1).asDiagonal();
  std::vector<Eigen::Vector3d> polygon;
  for (int k = 0; k < n; ++k) {
    const double theta = M_PI / n + 2.0 * M_PI * k / n;
    polygon.push_back(boost * Eigen::Vector3d(std::cosh(R), std::sinh(R) * std::cos(theta),
                                              std::sinh(R) * std::sin(theta)));
  }
  o.corners = polygon;
  for (int k = n - 2; k >= 1; --k) o.corners.push_back(sigma * polygon[k]);
  for (int s = 0; s + 1 < n; ++s)
    o.gluings.push_back(sigma * ReflectionThrough(polygon[s], polygon[s + 1]));
  return o;
}

std::vector<Eigen::Matrix3d> NeighbourTiles(const HyperbolicOrbifold& o) {
  std::vector<Eigen::Matrix3d> generators;
  for (const Eigen::Matrix3d& g : o.gluings)
    generators.push_back(g), generators.push_back(LorentzInverse(g));
  auto touches = [&](const Eigen::Matrix3d& h) {
    for (const Eigen::Vector3d& c : o.corners)
      for (const Eigen::Vector3d& d : o.corners)
        if (-MinkowskiDot(h * c, d) < 1.0 + 1e-9) return true;
    return false;
  };
  std::vector<Eigen::Matrix3d> tiles = {Eigen::Matrix3d::Identity()};
  for (size_t i = 0; i < tiles.size() && tiles.size() < 4096; ++i)
    for (const Eigen::Matrix3d& g : generators) {
      const Eigen::Matrix3d h = tiles[i] * g;  // the neighbour of tile h(Π) across one of its sides
      if (!touches(h)) continue;
      bool known = false;
      for (const Eigen::Matrix3d& t : tiles)
        if ((t - h).cwiseAbs().maxCoeff() < 1e-7 * h.cwiseAbs().maxCoeff()) known = true;
      if (!known) tiles.push_back(h);
    }
  return tiles;
}

Eigen::MatrixX2d HyperbolicEmbedding::Poincare() const {
  Eigen::MatrixX2d p(X.rows(), 2);
  for (int i = 0; i < X.rows(); ++i) p.row(i) = X.row(i).tail<2>() / (1.0 + X(i, 0));
  return p;
}

Eigen::MatrixX2d HyperbolicEmbedding::Klein() const {
  Eigen::MatrixX2d k(X.rows(), 2);
  for (int i = 0; i < X.rows(); ++i) k.row(i) = X.row(i).tail<2>() / X(i, 0);
  return k;
}

HyperbolicEmbedding HyperbolicTutteEmbedding(const TriangleMesh& mesh,
                                             const std::vector<int>& cones,
                                             const HyperbolicTutteOptions& options) {
  const int m = static_cast<int>(cones.size());
  if (m < 3) throw InputError("hot: needs at least 3 cones, got " + std::to_string(m));
  CheckClosedGenusZero(mesh, "hot");
  CheckCones(mesh, cones, /*forbid_adjacent=*/true, "hot");
  const HyperbolicOrbifold orbifold = MakeHyperbolicOrbifold(m);
  const ConeCut cut = CutThroughCones(mesh, cones, "hot");
  const int n = mesh.num_vertices();
  const int N = cut.num_cut_vertices();
  const Faces& F = mesh.F();
  const Faces& CF = cut.cut_faces;

  // Pinned positions: the cones and the copies of the interior cones, at the corners of Π.
  std::vector<int> pinned(N, -1);  // corner index or −1
  for (int s = 0; s < m; ++s) {
    pinned[cones[s]] = s;
    if (s > 0 && s + 1 < m) pinned[cut.copy_of[cones[s]]] = 2 * m - 2 - s;
  }
  const Eigen::MatrixX3d w = FaceEdgeWeights(mesh, options);
  // Gluing of each cut vertex: g_s for the copies on segment s, identity for the others.
  std::vector<Eigen::Matrix3d> gluing(N, Eigen::Matrix3d::Identity());
  for (int v = 0; v < n; ++v)
    if (cut.copy_of[v] >= 0 && cut.segment_of[v] >= 0)
      gluing[cut.copy_of[v]] = orbifold.gluings[cut.segment_of[v]];
  // Unknowns: a tangent step δ ∈ R² per free input vertex (its copy moves with it).
  std::vector<int> unknown(n, -1);
  int num_unknowns = 0;
  for (int v = 0; v < n; ++v)
    if (pinned[v] < 0) unknown[v] = num_unknowns++;

  // Newton-type steps on the centroid condition. With B_i a Minkowski-orthonormal basis of the
  // tangent plane at X_i and X_j + B_j δ_j the moved neighbours, the tangential part of
  // Σ_j w̃_ij X_j − c_i X_i = 0 (c_i = Σ_j w̃_ij cosh d_ij) is
  //   c_i δ_i − Σ_j w̃_ij (B_iᵀ J B_j) δ_j = B_iᵀ J Σ_j w̃_ij X_j,
  // a symmetric positive definite system (the Hessian of the hyperbolic Dirichlet energy up to
  // the O(d²) variation of the coefficients, so convergence is nearly quadratic). A copy's basis
  // is its original's moved by the gluing, so δ is shared across the seam.
  HyperbolicEmbedding out;
  out.cut_faces = CF;
  out.original_vertex = Eigen::Map<const Eigen::VectorXi>(cut.original.data(), N);
  out.cones = cones;
  out.cut_path = cut.path;
  const Charts charts(orbifold);
  const Eigen::MatrixX3d start = InitialEmbedding(cut, cones, orbifold, w, mesh.V());
  // Y: positions in each vertex's chart (the pinned ones exactly at their corner's centre).
  Eigen::MatrixX3d Y(N, 3);
  std::vector<int> chart(N, 0);
  auto model_position = [&](int I) -> Eigen::Vector3d {
    return charts.frame[chart[I]] * Y.row(I).transpose();
  };
  auto set_chart = [&](int I, const Eigen::Vector3d& x) {
    chart[I] = pinned[I] >= 0 ? 1 + pinned[I] : charts.ChartOf(x);
    const Eigen::Vector3d y = pinned[I] >= 0 ? Eigen::Vector3d(Eigen::Vector3d::UnitX())
                                             : Lifted(charts.inverse[chart[I]] * x);
    Y.row(I) = y.transpose();
  };
  for (int I = 0; I < N; ++I) set_chart(I, start.row(I).transpose());
  std::vector<Eigen::Matrix3d> copy_map(N, Eigen::Matrix3d::Identity());  // original → copy
  auto update_copies = [&] {
    for (int I = n; I < N; ++I) {
      const int v = cut.original[I];
      copy_map[I] = charts.Map(chart[v], gluing[I], chart[I]);
      if (pinned[I] < 0) Y.row(I) = Lifted(copy_map[I] * Y.row(v).transpose()).transpose();
    }
  };
  update_copies();
  std::vector<Eigen::Matrix3d> chart_map(charts.size() * charts.size());
  for (int a = 0; a < charts.size(); ++a)
    for (int b = 0; b < charts.size(); ++b)
      chart_map[a * charts.size() + b] = charts.Map(a, Eigen::Matrix3d::Identity(), b);
  std::vector<Eigen::Matrix<double, 3, 2>> B(N);
  std::vector<Eigen::Triplet<double>> T;
  Eigen::SparseMatrix<double> A(2 * num_unknowns, 2 * num_unknowns);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (int it = 0; it < options.max_iterations && num_unknowns > 0; ++it) {
    for (int v = 0; v < n; ++v) {
      const Eigen::Vector3d x = Y.row(v).transpose();
      Eigen::Vector3d b1 =
          Eigen::Vector3d::UnitY() + x(1) * x;  // projections of e1, e2 (⟨e, x⟩ = x_e)
      b1 /= std::sqrt(MinkowskiDot(b1, b1));
      Eigen::Vector3d b2 = Eigen::Vector3d::UnitZ() + x(2) * x;
      b2 -= MinkowskiDot(b2, b1) * b1;
      b2 /= std::sqrt(MinkowskiDot(b2, b2));
      B[v] << b1, b2;
    }
    for (int I = n; I < N; ++I) B[I] = copy_map[I] * B[cut.original[I]];
    T.clear();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * num_unknowns);
    for (int f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int I = CF(f, k);
        const int row = unknown[cut.original[I]];
        if (row < 0) continue;
        const int Js[2] = {CF(f, (k + 1) % 3), CF(f, (k + 2) % 3)};
        const double ws[2] = {w(f, k), w(f, (k + 2) % 3)};
        const Eigen::Vector3d xi = Y.row(I).transpose();
        const Eigen::Matrix<double, 2, 3> BtJ = B[I].transpose() * kMinkowski;
        for (int s = 0; s < 2; ++s) {
          const int J = Js[s];
          // Neighbour J and its tangent basis in I's chart.
          const bool same = chart[J] == chart[I];
          const Eigen::Matrix3d& M = chart_map[chart[J] * charts.size() + chart[I]];
          const Eigen::Vector3d xj =
              same ? Eigen::Vector3d(Y.row(J).transpose()) : Lifted(M * Y.row(J).transpose());
          const Eigen::Matrix<double, 3, 2> Bj =
              same ? B[J] : Eigen::Matrix<double, 3, 2>(M * B[J]);
          const double d = CloseDistance(xi, xj);
          const double wt = d > 1e-4 ? ws[s] * d / std::sinh(d) : ws[s] / (1.0 + d * d / 6.0);
          const double c = wt * std::cosh(d);
          rhs.segment<2>(2 * row) += wt * BtJ * xj;
          for (int r = 0; r < 2; ++r) T.emplace_back(2 * row + r, 2 * row + r, c);
          const int col = unknown[cut.original[J]];
          if (col < 0) continue;
          const Eigen::Matrix2d block = -wt * BtJ * Bj;
          for (int r = 0; r < 2; ++r)
            for (int q = 0; q < 2; ++q) T.emplace_back(2 * row + r, 2 * col + q, block(r, q));
        }
      }
    A.setFromTriplets(T.begin(), T.end());
    if (it == 0) ldlt.analyzePattern(A);
    ldlt.factorize(A);
    if (ldlt.info() != Eigen::Success)
      throw SolveError("hot: factorisation of the hyperbolic Tutte system failed");
    const Eigen::VectorXd delta = ldlt.solve(rhs);
    if (!delta.allFinite())
      throw SolveError("hot: the hyperbolic Tutte system has no finite solution");
    // Move along the geodesics: Y ← cosh|t| Y + sinh|t| t/|t|, t = B δ; then a vertex that came
    // near a corner (or left it) changes chart.
    out.last_step = 0.0;
    for (int v = 0; v < n; ++v) {
      if (unknown[v] < 0) continue;
      const Eigen::Vector2d dv = delta.segment<2>(2 * unknown[v]);
      const double len = dv.norm();
      out.last_step = std::max(out.last_step, len);
      if (len == 0.0) continue;
      const Eigen::Vector3d x =
          Lifted(std::cosh(len) * Y.row(v).transpose() + std::sinh(len) / len * (B[v] * dv));
      if (!x.allFinite())
        throw SolveError("hot: an iterate left the hyperboloid (vertex " + std::to_string(v) + ")");
      Y.row(v) = x.transpose();
      const Eigen::Vector3d model = model_position(v);
      if (charts.ChartOf(model) != chart[v]) set_chart(v, model);
    }
    for (int I = n; I < N; ++I)
      if (pinned[I] < 0) {
        const Eigen::Vector3d model = gluing[I] * model_position(cut.original[I]);
        if (charts.ChartOf(model) != chart[I]) chart[I] = charts.ChartOf(model);
      }
    update_copies();
    out.iterations = it + 1;
    if (out.last_step < options.tolerance) break;
  }
  out.X.resize(N, 3);
  for (int I = 0; I < N; ++I) out.X.row(I) = model_position(I).transpose();
  out.Y = Y;
  out.chart = Eigen::Map<const Eigen::VectorXi>(chart.data(), N);
  return out;
}

namespace {

// The chart shared by the three corners of cut face f, or 0 (the model).
int FaceChart(const HyperbolicEmbedding& e, int f) {
  const int c = e.chart(e.cut_faces(f, 0));
  return e.chart(e.cut_faces(f, 1)) == c && e.chart(e.cut_faces(f, 2)) == c ? c : 0;
}

// Position of cut vertex i in chart c (its own chart, or the model when c = 0).
Eigen::Vector3d PositionIn(const HyperbolicEmbedding& e, int i, int c) {
  return c == 0 ? Eigen::Vector3d(e.X.row(i).transpose()) : Eigen::Vector3d(e.Y.row(i).transpose());
}

}  // namespace

Eigen::VectorXd HyperbolicSignedAreas(const HyperbolicEmbedding& e) {
  Eigen::VectorXd areas(e.cut_faces.rows());
  for (int f = 0; f < e.cut_faces.rows(); ++f) {
    const int c = FaceChart(e, f);
    Eigen::Vector2d k[3];
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d x = PositionIn(e, e.cut_faces(f, j), c);
      k[j] = x.tail<2>() / x(0);  // Klein coordinates (isometries keep the orientation)
    }
    const Eigen::Vector2d u = k[1] - k[0], v = k[2] - k[0];
    areas(f) = 0.5 * (u(0) * v(1) - u(1) * v(0));
  }
  return areas;
}

SurfaceMap ComposeHyperbolicEmbeddings(const HyperbolicEmbedding& A, const HyperbolicEmbedding& B,
                                       int num_vertices_A, int* located_outside) {
  if (A.cones.size() != B.cones.size())
    throw InputError("hot: the two embeddings have different numbers of cones");
  const HyperbolicOrbifold orbifold = MakeHyperbolicOrbifold(static_cast<int>(A.cones.size()));
  const std::vector<Eigen::Matrix3d> tiles = NeighbourTiles(orbifold);
  const Charts charts(orbifold);
  const int nc = charts.size();
  const int nf = static_cast<int>(B.cut_faces.rows());
  // Each face of B lives in the chart its corners share (else the model); its cone matrix
  // β = M_f⁻¹ y writes y (in that chart) as a combination of the corners (Lorentz-invariant).
  std::vector<int> face_chart(nf);
  std::vector<Eigen::Matrix3d> inverse(nf);
  for (int f = 0; f < nf; ++f) {
    face_chart[f] = FaceChart(B, f);
    Eigen::Matrix3d M;
    for (int k = 0; k < 3; ++k) M.col(k) = PositionIn(B, B.cut_faces(f, k), face_chart[f]);
    inverse[f] = M.inverse();
  }
  // Per chart, a uniform grid over the Klein image of its faces (triangles are straight there).
  struct Grid {
    Eigen::Vector2d lo{1e300, 1e300}, hi{-1e300, -1e300}, cell_size;
    int g = 1;
    std::vector<std::vector<int>> cells;
    int Cell(double x, int axis) const {
      return std::clamp(static_cast<int>(std::floor((x - lo(axis)) / cell_size(axis))), 0, g - 1);
    }
  };
  std::vector<Grid> grids(nc);
  std::vector<std::vector<int>> faces_of(nc);
  for (int f = 0; f < nf; ++f) faces_of[face_chart[f]].push_back(f);
  auto klein = [](const Eigen::Vector3d& x) -> Eigen::Vector2d { return x.tail<2>() / x(0); };
  for (int c = 0; c < nc; ++c) {
    Grid& grid = grids[c];
    if (faces_of[c].empty()) continue;
    for (int f : faces_of[c])
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d q = klein(PositionIn(B, B.cut_faces(f, k), c));
        grid.lo = grid.lo.cwiseMin(q), grid.hi = grid.hi.cwiseMax(q);
      }
    grid.g =
        std::max(1, static_cast<int>(std::sqrt(static_cast<double>(faces_of[c].size())) / 1.5));
    grid.cell_size = ((grid.hi - grid.lo) / grid.g).cwiseMax(1e-300);
    grid.cells.assign(grid.g * grid.g, {});
    for (int f : faces_of[c]) {
      Eigen::Vector2d flo(1e300, 1e300), fhi(-1e300, -1e300);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d q = klein(PositionIn(B, B.cut_faces(f, k), c));
        flo = flo.cwiseMin(q), fhi = fhi.cwiseMax(q);
      }
      for (int i = grid.Cell(flo(0), 0); i <= grid.Cell(fhi(0), 0); ++i)
        for (int j = grid.Cell(flo(1), 1); j <= grid.Cell(fhi(1), 1); ++j)
          grid.cells[i * grid.g + j].push_back(f);
    }
  }
  // Best triangle of B's chart c for point y (in that chart): the largest smallest Klein
  // barycentric (≥ 0 inside).
  auto locate = [&](int c, const Eigen::Vector3d& y, double* best, SurfacePoint* point) {
    const Grid& grid = grids[c];
    if (grid.cells.empty()) return;
    const Eigen::Vector2d q = klein(y);
    const Eigen::Vector2d margin = 1e-9 * (grid.hi - grid.lo).cwiseMax(1e-300);
    if ((q.array() < (grid.lo - margin).array()).any() ||
        (q.array() > (grid.hi + margin).array()).any())
      return;
    for (int f : grid.cells[grid.Cell(q(0), 0) * grid.g + grid.Cell(q(1), 1)]) {
      const Eigen::Vector3d beta = inverse[f] * y;
      Eigen::Vector3d bary;  // Klein barycentrics β_k X_k0 / y0 (they sum to 1)
      for (int k = 0; k < 3; ++k) bary(k) = beta(k) * PositionIn(B, B.cut_faces(f, k), c)(0) / y(0);
      if (bary.minCoeff() > *best) {
        *best = bary.minCoeff();
        point->face = f;
        // β can be all ≤ 0 (or overflow) for a point far outside f: fall back to the Klein
        // barycentrics, then to the centroid, so that no NaN reaches the map.
        Eigen::Vector3d w = beta.cwiseMax(0.0);
        if (!w.allFinite() || !(w.sum() > 0.0)) w = bary.cwiseMax(0.0);
        if (!w.allFinite() || !(w.sum() > 0.0)) w.setOnes();
        point->bary = w / w.sum();
      }
    }
  };
  // Tile h moves A's chart a into B's chart c by charts.Map(a, h, c) (a rotation, kept exact,
  // when h takes corner a to corner c). Computed once per (a, h, c).
  std::vector<Eigen::Matrix3d> moves(static_cast<size_t>(nc) * tiles.size() * nc);
  for (int a = 0; a < nc; ++a)
    for (size_t h = 0; h < tiles.size(); ++h)
      for (int c = 0; c < nc; ++c)
        moves[(a * tiles.size() + h) * nc + c] = charts.Map(a, tiles[h], c);
  std::vector<SurfacePoint> points(num_vertices_A);
  int outside = 0;
  for (int v = 0; v < num_vertices_A; ++v) {
    const int a = A.chart(v);
    const Eigen::Vector3d x = A.Y.row(v).transpose();
    double best = -std::numeric_limits<double>::infinity();
    for (size_t h = 0; h < tiles.size() && best < -1e-12; ++h)
      for (int c = 0; c < nc; ++c) {
        const Eigen::Matrix3d& M = moves[(a * tiles.size() + h) * nc + c];
        locate(c, Lifted(M * x), &best, &points[v]);
      }
    if (points[v].face < 0) throw SolveError("hot: could not locate vertex " + std::to_string(v));
    if (best < -1e-9) ++outside;
  }
  // The cones map exactly onto their partners.
  for (size_t c = 0; c < A.cones.size(); ++c) {
    const int target_vertex = B.cones[c];
    for (int f = 0; f < nf; ++f) {
      int corner = -1;
      for (int k = 0; k < 3; ++k)
        if (B.original_vertex(B.cut_faces(f, k)) == target_vertex) corner = k;
      if (corner < 0) continue;
      points[A.cones[c]].face = f;
      points[A.cones[c]].bary = Eigen::Vector3d::Unit(corner);
      break;
    }
  }
  if (located_outside) *located_outside = outside;
  return SurfaceMap(std::move(points));
}

std::vector<int> ConeCutOrder(const TriangleMesh& mesh, const std::vector<int>& cones) {
  const int n = static_cast<int>(cones.size());
  const Eigen::MatrixXd D = ConeToConeDistances(mesh, cones);
  // Near-equal tours (a symmetric shape) are decided by the enumeration order, never by round-off:
  // a different tour is a different orbifold and a different map.
  const double tie = 1e-9 * D.maxCoeff();
  std::vector<int> tour;
  if (n <= 12) {
    // Held–Karp over subsets containing cone 0.
    const int full = 1 << n;
    std::vector<double> cost(static_cast<size_t>(full) * n,
                             std::numeric_limits<double>::infinity());
    std::vector<int> parent(static_cast<size_t>(full) * n, -1);
    cost[1 * n + 0] = 0.0;
    for (int set = 1; set < full; set += 2)
      for (int last = 0; last < n; ++last) {
        const double c = cost[static_cast<size_t>(set) * n + last];
        if (!(set >> last & 1) || c == std::numeric_limits<double>::infinity()) continue;
        for (int next = 1; next < n; ++next) {
          if (set >> next & 1) continue;
          const size_t key = static_cast<size_t>(set | 1 << next) * n + next;
          if (c + D(last, next) < cost[key] - tie)
            cost[key] = c + D(last, next), parent[key] = last;
        }
      }
    int last = 1, set = full - 1;
    for (int k = 1; k < n; ++k)
      if (cost[static_cast<size_t>(set) * n + k] + D(k, 0) <
          cost[static_cast<size_t>(set) * n + last] + D(last, 0) - tie)
        last = k;
    while (last >= 0) {
      tour.push_back(last);
      const int prev = parent[static_cast<size_t>(set) * n + last];
      set &= ~(1 << last);
      last = prev;
    }
    std::reverse(tour.begin(), tour.end());
  } else {
    tour.resize(n);
    std::iota(tour.begin(), tour.end(), 0);
    for (bool improved = true; improved;) {  // 2-opt
      improved = false;
      for (int i = 0; i + 1 < n; ++i)
        for (int j = i + 2; j < n; ++j) {
          const int a = tour[i], b = tour[i + 1], c = tour[j], d = tour[(j + 1) % n];
          if (a == d) continue;
          if (D(a, c) + D(b, d) < D(a, b) + D(c, d) - tie) {
            std::reverse(tour.begin() + i + 1, tour.begin() + j + 1);
            improved = true;
          }
        }
    }
  }
  // Open the tour at its longest leg.
  int longest = 0;
  for (int k = 0; k < n; ++k)
    if (D(tour[k], tour[(k + 1) % n]) > D(tour[longest], tour[(longest + 1) % n]) + tie)
      longest = k;
  std::rotate(tour.begin(), tour.begin() + (longest + 1) % n, tour.end());
  return tour;
}

InitialMaps HotInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                           const LandmarkPairs& landmarks, const HotInitOptions& options,
                           HotInitReport* report, const InitialMaps* spectral_guide) {
  if (landmarks.size() < 3)
    throw InputError("hot: needs at least 3 landmark pairs (the cones), got " +
                     std::to_string(landmarks.size()));
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  CheckClosedGenusZero(source, "hot: " + options.source_name);
  CheckClosedGenusZero(target, "hot: " + options.target_name);
  std::vector<int> cs, ct;
  for (const auto& [a, b] : landmarks.pairs) cs.push_back(a), ct.push_back(b);
  CheckCones(source, cs, /*forbid_adjacent=*/true,
             "hot: " + options.source_name + " landmarks (cone k = landmark pair k)");
  CheckCones(target, ct, /*forbid_adjacent=*/true,
             "hot: " + options.target_name + " landmarks (cone k = landmark pair k)");
  const auto make_guide = [&] {
    const auto vertex_maps = [&](const InitialMaps& g) {
      return ProtrusionGuide{g.forward.ToVertexMap(target), g.backward.ToVertexMap(source)};
    };
    if (spectral_guide) return vertex_maps(*spectral_guide);
    return vertex_maps(
        SelectSpectralInitialMaps(source, target, landmarks, DefaultGuidanceCandidates()).maps);
  };
  const ProtrusionMatch extra =
      options.protrusion_cones.spectral_guide
          ? MatchGuidedProtrusionTips(source, target, landmarks, make_guide,
                                      options.protrusion_cones)
          : MatchProtrusionTips(source, target, landmarks, options.protrusion_cones);
  for (const auto& [a, b] : extra.pairs) cs.push_back(a), ct.push_back(b);
  if (report) report->protrusions = extra, report->num_cones = static_cast<int>(cs.size());
  const std::vector<int> order = ConeCutOrder(source, cs);
  std::vector<int> os, ot;
  for (int k : order) os.push_back(cs[k]), ot.push_back(ct[k]);
  const HyperbolicEmbedding es = HyperbolicTutteEmbedding(source, os, options.tutte);
  const HyperbolicEmbedding et = HyperbolicTutteEmbedding(target, ot, options.tutte);
  InitialMaps maps;
  maps.forward = ComposeHyperbolicEmbeddings(es, et, source.num_vertices());
  maps.backward = ComposeHyperbolicEmbeddings(et, es, target.num_vertices());
  return maps;
}

}  // namespace libmatch

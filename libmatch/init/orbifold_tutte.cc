#include "libmatch/init/orbifold_tutte.h"

#include <Eigen/Geometry>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <string>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Fundamental domain of the (4,4,2) orbifold and the gluing of each cut segment: the copy of a
// seam point u is pivot + R(u − pivot). Segment 0 = c1–c3 (quarter turn about c1, +90°),
// segment 1 = c3–c2 (quarter turn about c2, −90°).
struct OrbifoldGluing {
  Eigen::Vector2d c1{0, 0}, c3{1, 0}, c2{1, 1}, c3_copy{0, 1};
  Eigen::Matrix2d R[2];
  Eigen::Vector2d pivot[2];
  OrbifoldGluing() {
    R[0] << 0, -1, 1, 0;  // +90°
    R[1] << 0, 1, -1, 0;  // −90°
    pivot[0] = c1;
    pivot[1] = c2;
  }
};

// Shortest edge path from `from` to `to` avoiding `blocked` vertices (Dijkstra on edge lengths).
std::vector<int> ShortestPath(const TriangleMesh& mesh, const std::vector<std::vector<int>>& nbrs,
                              int from, int to, const std::vector<char>& blocked) {
  const int n = mesh.num_vertices();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[from] = 0.0;
  queue.emplace(0.0, from);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    if (v == to) break;
    for (int w : nbrs[v]) {
      if (blocked[w] && w != to) continue;
      const double nd = d + (mesh.V().row(v) - mesh.V().row(w)).norm();
      if (nd < dist[w]) dist[w] = nd, prev[w] = v, queue.emplace(nd, w);
    }
  }
  if (prev[to] < 0 && to != from)
    throw InputError("orbifold: no cut path between cone vertices " + std::to_string(from) + " and " +
                     std::to_string(to));
  std::vector<int> path;
  for (int v = to; v != -1; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

OrbifoldEmbedding OrbifoldTutteEmbedding(const TriangleMesh& mesh, const std::array<int, 3>& cones) {
  const int n = mesh.num_vertices();
  if (mesh.num_components() != 1 || !mesh.boundary_loops().empty() || mesh.genus() != 0)
    throw InputError("orbifold: needs a closed, connected genus-0 mesh (this one has " +
                     std::to_string(mesh.num_components()) + " component(s), genus " +
                     std::to_string(mesh.genus()) + ", " +
                     std::to_string(mesh.boundary_loops().size()) + " boundary loop(s))");
  for (int k = 0; k < 3; ++k)
    if (cones[k] < 0 || cones[k] >= n)
      throw InputError("orbifold: cone vertex " + std::to_string(cones[k]) + " outside the mesh");
  if (cones[0] == cones[1] || cones[0] == cones[2] || cones[1] == cones[2])
    throw InputError("orbifold: the three cones must be distinct vertices");
  const Faces& F = mesh.F();
  const Vertices& X = mesh.V();
  const int c1 = cones[0], c2 = cones[1], c3 = cones[2];

  std::vector<std::vector<int>> nbrs(n);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    nbrs[mesh.edges()(e, 0)].push_back(mesh.edges()(e, 1));
    nbrs[mesh.edges()(e, 1)].push_back(mesh.edges()(e, 0));
  }
  // Cut tree: c1 → c3 (not through c2), then c3 → c2 (not through the first path).
  std::vector<char> blocked(n, 0);
  blocked[c2] = 1;
  const std::vector<int> path1 = ShortestPath(mesh, nbrs, c1, c3, blocked);
  std::fill(blocked.begin(), blocked.end(), 0);
  for (int v : path1) blocked[v] = 1;
  const std::vector<int> path2 = ShortestPath(mesh, nbrs, c3, c2, blocked);
  std::vector<int> path = path1;
  path.insert(path.end(), path2.begin() + 1, path2.end());
  // Segment of each interior path vertex (0: c1–c3, 1: c3–c2; c3 itself is a corner).
  const int i3 = static_cast<int>(path1.size()) - 1;

  // Directed edge (v, a) → face with v followed by a (counter-clockwise).
  std::map<std::pair<int, int>, int> face_of_edge;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) face_of_edge[{F(f, k), F(f, (k + 1) % 3)}] = f;
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == v) return k;
    return -1;
  };

  OrbifoldEmbedding out;
  out.cones = cones;
  out.cut_path = path;
  out.cut_faces = F;
  // Copies for the interior path vertices (c3 included); faces right of the path use them.
  std::vector<int> copy_of(n, -1);
  std::vector<int> segment_of(n, -1);
  std::vector<int> original(n);
  for (int v = 0; v < n; ++v) original[v] = v;
  std::vector<std::vector<int>> right_faces(n);  // per path vertex, the faces right of the cut
  for (int idx = 1; idx + 1 < static_cast<int>(path.size()); ++idx) {
    const int v = path[idx], p = path[idx - 1], nx = path[idx + 1];
    copy_of[v] = static_cast<int>(original.size());
    original.push_back(v);
    segment_of[v] = idx < i3 ? 0 : (idx == i3 ? -1 : 1);
    // Faces around v counter-clockwise from edge (v, next) up to edge (v, prev) lie left of the
    // path p → v → next and keep v; the fan from (v, prev) round to (v, next) lies right and
    // gets the copy. (A closed manifold has a complete fan around every vertex.)
    auto start = face_of_edge.find({v, p});
    if (start == face_of_edge.end()) throw InputError("orbifold: cut path edge without a face");
    int f = start->second;
    for (int guard = 0; guard <= static_cast<int>(F.rows()); ++guard) {
      const int k = corner(f, v);
      const int a = F(f, (k + 1) % 3), b = F(f, (k + 2) % 3);
      if (a == nx) break;
      right_faces[v].push_back(f);
      const auto next = face_of_edge.find({v, b});
      if (next == face_of_edge.end()) throw InputError("orbifold: open one-ring at a path vertex");
      f = next->second;
    }
    for (int rf : right_faces[v]) out.cut_faces(rf, corner(rf, v)) = copy_of[v];
  }
  const int N = static_cast<int>(original.size());
  out.original_vertex = Eigen::Map<const Eigen::VectorXi>(original.data(), N);

  // Mean-value weights per face corner: the corner at i of face (i, j, k) adds
  // tan(θ_i/2)/|x_i − x_j| to w_ij and tan(θ_i/2)/|x_i − x_k| to w_ik (always positive).
  Eigen::MatrixX3d wnext(F.rows(), 3), wprev(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::RowVector3d xi = X.row(F(f, k)), xj = X.row(F(f, (k + 1) % 3)),
                               xk = X.row(F(f, (k + 2) % 3));
      const Eigen::RowVector3d a = xj - xi, b = xk - xi;
      const double la = std::max(a.norm(), 1e-300), lb = std::max(b.norm(), 1e-300);
      const double cosang = std::clamp(a.dot(b) / (la * lb), -1.0, 1.0);
      const double half_tan = std::sqrt(std::max(0.0, (1 - cosang) / (1 + cosang + 1e-300)));
      const double t = std::min(half_tan, 1e6);
      wnext(f, k) = std::max(t, 1e-12) / la;
      wprev(f, k) = std::max(t, 1e-12) / lb;
    }

  const OrbifoldGluing glue;
  std::vector<Eigen::Triplet<double>> T;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * N);
  // Fixed corners.
  std::vector<int> fixed_row(N, -1);
  auto fix = [&](int a, const Eigen::Vector2d& pos) {
    fixed_row[a] = 1;
    T.emplace_back(2 * a, 2 * a, 1.0);
    T.emplace_back(2 * a + 1, 2 * a + 1, 1.0);
    rhs(2 * a) = pos(0);
    rhs(2 * a + 1) = pos(1);
  };
  fix(c1, glue.c1);
  fix(c2, glue.c2);
  fix(c3, glue.c3);
  fix(copy_of[c3], glue.c3_copy);
  // Laplacian rows, assembled per face: row of cut vertex I gets w (u_J − u_I), transformed by
  // Rᵀ when I is a copy (its equation is written in the original side's frame and added there).
  std::vector<char> is_copy(N, 0);
  for (int v = 0; v < n; ++v)
    if (copy_of[v] >= 0) is_copy[copy_of[v]] = 1;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int I = out.cut_faces(f, k);
      const int v = original[I];
      if (fixed_row[I] > 0 || (copy_of[v] >= 0 && fixed_row[copy_of[v]] > 0)) continue;
      const int row_vertex = v;  // balance equations live on the original's rows
      Eigen::Matrix2d M = Eigen::Matrix2d::Identity();
      if (is_copy[I]) M = glue.R[segment_of[v]].transpose();
      const int Js[2] = {out.cut_faces(f, (k + 1) % 3), out.cut_faces(f, (k + 2) % 3)};
      const double ws[2] = {wnext(f, k), wprev(f, k)};
      for (int s = 0; s < 2; ++s)
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c) {
            if (M(r, c) == 0.0) continue;
            T.emplace_back(2 * row_vertex + r, 2 * Js[s] + c, ws[s] * M(r, c));
            T.emplace_back(2 * row_vertex + r, 2 * I + c, -ws[s] * M(r, c));
          }
    }
  // Gluing rows for the copies: u_copy − R u_orig = (I − R) pivot.
  for (int v = 0; v < n; ++v) {
    const int C = copy_of[v];
    if (C < 0 || fixed_row[C] > 0) continue;
    const Eigen::Matrix2d& R = glue.R[segment_of[v]];
    const Eigen::Vector2d b = (Eigen::Matrix2d::Identity() - R) * glue.pivot[segment_of[v]];
    for (int r = 0; r < 2; ++r) {
      T.emplace_back(2 * C + r, 2 * C + r, 1.0);
      for (int c = 0; c < 2; ++c)
        if (R(r, c) != 0.0) T.emplace_back(2 * C + r, 2 * v + c, -R(r, c));
      rhs(2 * C + r) = b(r);
    }
  }
  Eigen::SparseMatrix<double> A(2 * N, 2 * N);
  A.setFromTriplets(T.begin(), T.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) throw SolveError("orbifold: factorisation of the Tutte system failed");
  const Eigen::VectorXd u = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !u.allFinite())
    throw SolveError("orbifold: the Tutte system has no finite solution");
  out.uv.resize(N, 2);
  for (int a = 0; a < N; ++a) out.uv.row(a) << u(2 * a), u(2 * a + 1);
  return out;
}

Eigen::VectorXd EmbeddedSignedAreas(const OrbifoldEmbedding& e) {
  Eigen::VectorXd areas(e.cut_faces.rows());
  for (int f = 0; f < e.cut_faces.rows(); ++f) {
    const Eigen::RowVector2d a = e.uv.row(e.cut_faces(f, 0)), b = e.uv.row(e.cut_faces(f, 1)),
                             c = e.uv.row(e.cut_faces(f, 2));
    areas(f) = 0.5 * ((b - a)(0) * (c - a)(1) - (b - a)(1) * (c - a)(0));
  }
  return areas;
}

std::vector<PlaneIsometry> OrbifoldGroupElements(int max_length) {
  const OrbifoldGluing glue;
  std::vector<PlaneIsometry> generators;
  for (int s = 0; s < 2; ++s) {
    PlaneIsometry g;
    g.R = glue.R[s];
    g.t = (Eigen::Matrix2d::Identity() - glue.R[s]) * glue.pivot[s];
    generators.push_back(g);
    PlaneIsometry inv;
    inv.R = g.R.transpose();
    inv.t = -g.R.transpose() * g.t;
    generators.push_back(inv);
  }
  std::vector<PlaneIsometry> out(1);  // identity
  auto known = [&](const PlaneIsometry& h) {
    for (const auto& e : out)
      if ((e.R - h.R).cwiseAbs().maxCoeff() < 1e-9 && (e.t - h.t).cwiseAbs().maxCoeff() < 1e-9) return true;
    return false;
  };
  size_t begin = 0;
  for (int length = 1; length <= max_length; ++length) {
    const size_t end = out.size();
    for (size_t i = begin; i < end; ++i)
      for (const auto& g : generators) {
        PlaneIsometry h;
        h.R = g.R * out[i].R;
        h.t = g.R * out[i].t + g.t;
        if (!known(h)) out.push_back(h);
      }
    begin = end;
  }
  return out;
}

SurfaceMap ComposeOrbifoldEmbeddings(const OrbifoldEmbedding& A, const OrbifoldEmbedding& B,
                                     int num_vertices_A) {
  // Uniform grid over the square; each cell lists the B-triangles whose boxes touch it.
  const int nf = static_cast<int>(B.cut_faces.rows());
  const int g = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(nf)) / 2));
  std::vector<std::vector<int>> cells(g * g);
  auto cell = [g](double x) { return std::clamp(static_cast<int>(std::floor(x * g)), 0, g - 1); };
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(B.uv.row(B.cut_faces(f, k)).transpose());
      hi = hi.cwiseMax(B.uv.row(B.cut_faces(f, k)).transpose());
    }
    for (int i = cell(lo(0)); i <= cell(hi(0)); ++i)
      for (int j = cell(lo(1)); j <= cell(hi(1)); ++j) cells[i * g + j].push_back(f);
  }
  auto bary = [&](int f, const Eigen::Vector2d& q) {
    const Eigen::Vector2d a = B.uv.row(B.cut_faces(f, 0)), b = B.uv.row(B.cut_faces(f, 1)),
                          c = B.uv.row(B.cut_faces(f, 2));
    const double det = (b - a)(0) * (c - a)(1) - (b - a)(1) * (c - a)(0);
    const Eigen::Vector2d r = q - a;
    const double s = (r(0) * (c - a)(1) - r(1) * (c - a)(0)) / det;
    const double t = ((b - a)(0) * r(1) - (b - a)(1) * r(0)) / det;
    return Eigen::Vector3d(1 - s - t, s, t);
  };
  // The best containing triangle of q among the grid cells around it (max of the smallest
  // barycentric weight; ≥ 0 means inside).
  auto locate = [&](const Eigen::Vector2d& q, SurfacePoint* point) {
    double best = -std::numeric_limits<double>::infinity();
    if (q(0) < -0.5 || q(0) > 1.5 || q(1) < -0.5 || q(1) > 1.5) return best;  // far from the tile
    for (int radius = 0; radius <= 1 && best < -1e-12; ++radius)
      for (int i = std::max(0, cell(q(0)) - radius); i <= std::min(g - 1, cell(q(0)) + radius); ++i)
        for (int j = std::max(0, cell(q(1)) - radius); j <= std::min(g - 1, cell(q(1)) + radius); ++j)
          for (int f : cells[i * g + j]) {
            const Eigen::Vector3d w = bary(f, q);
            if (w.allFinite() && w.minCoeff() > best) {
              best = w.minCoeff();
              point->face = f;
              point->bary = w;
            }
          }
    return best;
  };
  const std::vector<PlaneIsometry> group = OrbifoldGroupElements(3);
  std::vector<SurfacePoint> points(num_vertices_A);
  for (int v = 0; v < num_vertices_A; ++v) {
    const Eigen::Vector2d q = A.uv.row(v).transpose();
    double best = -std::numeric_limits<double>::infinity();
    for (const PlaneIsometry& h : group) {
      SurfacePoint candidate;
      const double score = locate(h(q), &candidate);
      if (score > best) best = score, points[v] = candidate;
      if (best >= -1e-12) break;  // inside a triangle: done
    }
    if (points[v].face < 0) throw SolveError("orbifold: could not locate vertex " + std::to_string(v));
    // Clamp round-off outside the found triangle back onto it.
    const Eigen::Vector3d w = points[v].bary.cwiseMax(0.0);
    points[v].bary = w / w.sum();
  }
  return SurfaceMap(std::move(points));
}

InitialMaps OrbifoldInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks) {
  if (landmarks.size() < 3)
    throw InputError("orbifold: needs 3 landmark pairs as cones, got " + std::to_string(landmarks.size()));
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  const std::array<int, 3> cs = {landmarks.pairs[0].first, landmarks.pairs[1].first,
                                 landmarks.pairs[2].first};
  const std::array<int, 3> ct = {landmarks.pairs[0].second, landmarks.pairs[1].second,
                                 landmarks.pairs[2].second};
  const OrbifoldEmbedding es = OrbifoldTutteEmbedding(source, cs);
  const OrbifoldEmbedding et = OrbifoldTutteEmbedding(target, ct);
  InitialMaps maps;
  maps.forward = ComposeOrbifoldEmbeddings(es, et, source.num_vertices());
  maps.backward = ComposeOrbifoldEmbeddings(et, es, target.num_vertices());
  return maps;
}

}  // namespace libmatch

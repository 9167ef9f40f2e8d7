#include "libmatch/init/orbifold_tutte.h"

#include <Eigen/Geometry>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "libmatch/init/cone_cut.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Layout of one Euclidean orbifold: the order in which the cut visits the cones, the pinned plane
// position of each cone (and of the copy of each interior cone), and the isometry u ↦ R u + t
// that takes a point of the left side of cut segment s (between cut[s] and cut[s+1]) to its twin
// on the right side. The tile has area 1 in both layouts.
struct OrbifoldGluing {
  std::vector<int> cut;                   // cone indices in cut order
  std::vector<Eigen::Vector2d> position;  // per cut position: the cone (left side)
  std::vector<Eigen::Vector2d> copy;      // per interior cut position: the cone's copy
  std::vector<Eigen::Matrix2d> R;         // per segment
  std::vector<Eigen::Vector2d> t;         // per segment
  explicit OrbifoldGluing(OrbifoldType type) {
    const Eigen::Matrix2d quarter = (Eigen::Matrix2d() << 0, -1, 1, 0).finished();  // +90°
    auto about = [this](const Eigen::Matrix2d& rotation, const Eigen::Vector2d& pivot) {
      R.push_back(rotation);
      t.push_back((Eigen::Matrix2d::Identity() - rotation) * pivot);
    };
    if (type == OrbifoldType::k442) {
      // Square c1 (0,0) → c3 (1,0) → c2 (1,1) → c3' (0,1); quarter turns about c1 and c2.
      cut = {0, 2, 1};
      position = {{0, 0}, {1, 0}, {1, 1}};
      copy = {{0, 0}, {0, 1}, {0, 0}};
      about(quarter, position[0]);
      about(quarter.transpose(), position[2]);
    } else {
      // Square with c1, c4 at the middles of the bottom and top sides and c2, c3 at the right
      // corners (copies at the left ones): half turns about c1 and c4, a translation between.
      cut = {0, 1, 2, 3};
      position = {{0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}};
      copy = {{0, 0}, {0, 0}, {0, 1}, {0, 0}};
      about(-Eigen::Matrix2d::Identity(), position[0]);
      R.push_back(Eigen::Matrix2d::Identity());
      t.push_back(Eigen::Vector2d(-1, 0));
      about(-Eigen::Matrix2d::Identity(), position[3]);
    }
  }
};

}  // namespace

OrbifoldEmbedding OrbifoldTutteEmbedding(const TriangleMesh& mesh, const std::vector<int>& cones,
                                         OrbifoldType type) {
  const int n = mesh.num_vertices();
  const OrbifoldGluing glue(type);
  const int m = static_cast<int>(glue.cut.size());
  if (static_cast<int>(cones.size()) != m)
    throw InputError("orbifold: type " +
                     std::string(type == OrbifoldType::k442 ? "(4,4,2)" : "(2,2,2,2)") + " needs " +
                     std::to_string(m) + " cones, got " + std::to_string(cones.size()));
  CheckClosedGenusZero(mesh, "orbifold");
  CheckCones(mesh, cones, /*forbid_adjacent=*/false, "orbifold");
  const Faces& F = mesh.F();
  const Vertices& X = mesh.V();

  std::vector<int> cut_order;
  for (int s = 0; s < m; ++s) cut_order.push_back(cones[glue.cut[s]]);
  const ConeCut cut = CutThroughCones(mesh, cut_order, "orbifold");
  const std::vector<int>& copy_of = cut.copy_of;
  const std::vector<int>& segment_of = cut.segment_of;
  const std::vector<int>& original = cut.original;

  OrbifoldEmbedding out;
  out.cones = cones;
  out.type = type;
  out.cut_path = cut.path;
  out.cut_faces = cut.cut_faces;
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
  for (int s = 0; s < m; ++s) {
    const int v = cones[glue.cut[s]];
    fix(v, glue.position[s]);
    if (s > 0 && s + 1 < m) fix(copy_of[v], glue.copy[s]);
  }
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
    const Eigen::Vector2d& b = glue.t[segment_of[v]];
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
  if (lu.info() != Eigen::Success)
    throw SolveError("orbifold: factorisation of the Tutte system failed");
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

std::vector<PlaneIsometry> OrbifoldGroupElements(OrbifoldType type, int max_length) {
  const OrbifoldGluing glue(type);
  std::vector<PlaneIsometry> generators;
  for (size_t s = 0; s < glue.R.size(); ++s) {
    PlaneIsometry g;
    g.R = glue.R[s];
    g.t = glue.t[s];
    generators.push_back(g);
    PlaneIsometry inv;
    inv.R = g.R.transpose();
    inv.t = -g.R.transpose() * g.t;
    generators.push_back(inv);
  }
  std::vector<PlaneIsometry> out(1);  // identity
  auto known = [&](const PlaneIsometry& h) {
    for (const auto& e : out)
      if ((e.R - h.R).cwiseAbs().maxCoeff() < 1e-9 && (e.t - h.t).cwiseAbs().maxCoeff() < 1e-9)
        return true;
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
        for (int j = std::max(0, cell(q(1)) - radius); j <= std::min(g - 1, cell(q(1)) + radius);
             ++j)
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
  if (A.type != B.type) throw InputError("orbifold: the two embeddings use different orbifolds");
  const std::vector<PlaneIsometry> group = OrbifoldGroupElements(A.type, 3);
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
    if (points[v].face < 0)
      throw SolveError("orbifold: could not locate vertex " + std::to_string(v));
    // Clamp round-off outside the found triangle back onto it.
    const Eigen::Vector3d w = points[v].bary.cwiseMax(0.0);
    points[v].bary = w / w.sum();
  }
  return SurfaceMap(std::move(points));
}

InitialMaps OrbifoldInitialMaps(const TriangleMesh& source, const TriangleMesh& target,
                                const LandmarkPairs& landmarks, OrbifoldType type) {
  const int m = type == OrbifoldType::k442 ? 3 : 4;
  if (landmarks.size() < m)
    throw InputError("orbifold: needs " + std::to_string(m) + " landmark pairs as cones, got " +
                     std::to_string(landmarks.size()));
  CheckLandmarks(landmarks, source.num_vertices(), target.num_vertices());
  std::vector<int> cs, ct;
  for (int k = 0; k < m; ++k)
    cs.push_back(landmarks.pairs[k].first), ct.push_back(landmarks.pairs[k].second);
  const OrbifoldEmbedding es = OrbifoldTutteEmbedding(source, cs, type);
  const OrbifoldEmbedding et = OrbifoldTutteEmbedding(target, ct, type);
  InitialMaps maps;
  maps.forward = ComposeOrbifoldEmbeddings(es, et, source.num_vertices());
  maps.backward = ComposeOrbifoldEmbeddings(et, es, target.num_vertices());
  return maps;
}

}  // namespace libmatch

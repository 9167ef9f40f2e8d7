// The projection's optional feature channel (+ kappa·|b·h_t − s_i|², projector.h FeatureTerm):
// exact against the brute-force oracle, independent of warm start and thread count, and with
// kappa = 0 the plain projection bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::Bend;
using testing::Noisy;

// A per-vertex feature with structure (a stand-in for mean curvature): smooth part plus noise.
Eigen::VectorXd VertexFeature(const Vertices& V, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 0.3);
  Eigen::VectorXd h(V.rows());
  for (int i = 0; i < V.rows(); ++i) h(i) = 2.0 * std::sin(4.0 * V(i, 0)) * V(i, 2) + n(rng);
  return h;
}

// Rows near random points of the mesh, at distances cycling through near, mid and far, with
// feature values near (and sometimes far from) the feature there.
void RowsAround(const Vertices& V, const Faces& F, const Eigen::VectorXd& h, int rows,
                std::mt19937& rng, Vertices* p, Eigen::VectorXd* s) {
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  p->resize(rows, 3);
  s->resize(rows);
  const double sigmas[] = {1e-3, 0.05, 0.5, 3.0};
  for (int i = 0; i < rows; ++i) {
    SurfacePoint x;
    x.face = face(rng);
    x.bary << u(rng), u(rng), u(rng);
    x.bary /= x.bary.sum();
    const double sigma = sigmas[i % 4];
    p->row(i) = x.Evaluate(V, F) + sigma * Eigen::RowVector3d(n(rng), n(rng), n(rng));
    double value = 0.0;
    for (int k = 0; k < 3; ++k) value += x.bary(k) * h(F(x.face, k));
    (*s)(i) = value + sigmas[(i / 4) % 4] * n(rng);
  }
}

// The row's objective, evaluated independently of the library.
double Objective(const SurfacePoint& x, const Faces& F, const Vertices& A, const Vertices* B,
                 const Eigen::VectorXd& h, const Vertices& p, const Vertices* q,
                 const Eigen::VectorXd& s, double beta, double gamma, double kappa, int i) {
  double d2 = beta * (x.Evaluate(A, F) - p.row(i)).squaredNorm();
  if (gamma > 0) d2 += gamma * (x.Evaluate(*B, F) - q->row(i)).squaredNorm();
  double value = 0.0;
  for (int k = 0; k < 3; ++k) value += x.bary(k) * h(F(x.face, k));
  return d2 + kappa * (value - s(i)) * (value - s(i));
}

// Two random maps a, b (rows on faces of F, random barycentrics) and the midpoints of their
// images in A, B and h: p, q (#rows×3) and s (#rows), the points ProjectMidpoints projects.
struct Midpoints {
  SurfaceMap a, b;
  Vertices p, q;
  Eigen::VectorXd s;
};

Midpoints RandomMidpoints(const Faces& F, const Vertices& A, const Vertices& B,
                          const Eigen::VectorXd& h, int rows, std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SurfacePoint> ra(rows), rb(rows);
  for (auto* points : {&ra, &rb})
    for (SurfacePoint& x : *points) {
      x.face = face(rng);
      x.bary << u(rng), u(rng), u(rng);
      x.bary /= x.bary.sum();
    }
  Midpoints m{SurfaceMap(ra), SurfaceMap(rb), {}, {}, {}};
  const Eigen::MatrixXd hm = h;
  m.p = 0.5 * (m.a.Apply(A, F) + m.b.Apply(A, F));
  m.q = 0.5 * (m.a.Apply(B, F) + m.b.Apply(B, F));
  m.s = 0.5 * (m.a.Apply(hm, F) + m.b.Apply(hm, F)).col(0);
  return m;
}

struct FeatureWeights {
  double beta, gamma, kappa;
};

class FeatureProjection : public ::testing::TestWithParam<FeatureWeights> {};

TEST_P(FeatureProjection, MatchesBruteForceColdWarmAndAnyThreadCount) {
  const FeatureWeights w = GetParam();
  std::mt19937 rng(static_cast<unsigned>(7 + 100 * std::log10(w.kappa + 1) + w.gamma));
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.02, rng);
  const Vertices B = Noisy(Bend(A), 0.02, rng);
  const Eigen::VectorXd h = VertexFeature(A, rng);
  Vertices p, q;
  Eigen::VectorXd s, s_b;
  RowsAround(A, F, h, 300, rng, &p, &s);
  RowsAround(B, F, h, 300, rng, &q, &s_b);

  Projector projector(F, A);
  projector.SetSecondary(B);
  projector.SetFeature(h);
  const FeatureTerm feature{&s, w.kappa};
  const Vertices* qp = w.gamma > 0 ? &q : nullptr;
  const SurfaceMap oracle = ProjectBruteForce(F, A, &B, p, qp, w.beta, w.gamma, &h, feature);

  ProjectionStats cold_stats;
  const SurfaceMap cold =
      projector.Project(p, qp, w.beta, w.gamma, nullptr, 1, &cold_stats, feature);
  ASSERT_EQ(cold.size(), 300);
  cold.Check(static_cast<int>(F.rows()), 1e-12);
  int other_face = 0;
  for (int i = 0; i < cold.size(); ++i) {
    const double got = Objective(cold[i], F, A, &B, h, p, qp, s, w.beta, w.gamma, w.kappa, i);
    const double best = Objective(oracle[i], F, A, &B, h, p, qp, s, w.beta, w.gamma, w.kappa, i);
    EXPECT_NEAR(got, best, 1e-12 * best + 1e-300) << "row " << i;
    other_face += cold[i].face != oracle[i].face;
  }
  EXPECT_LE(other_face, 3) << "rows off the oracle's face (exact ties only)";
  EXPECT_LT(cold_stats.candidates_tested, 300L * F.rows() / 4) << "pruning does not prune";

  // Warm from unrelated faces, any thread count: the very same rows.
  std::vector<SurfacePoint> random_rows(300);
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  for (SurfacePoint& x : random_rows) x.face = face(rng);
  const SurfaceMap random_faces(std::move(random_rows));
  for (int threads : {1, 2, 3}) {
    const SurfaceMap warm =
        projector.Project(p, qp, w.beta, w.gamma, &random_faces, threads, nullptr, feature);
    for (int i = 0; i < warm.size(); ++i) {
      ASSERT_EQ(warm[i].face, cold[i].face) << "row " << i << ", " << threads << " threads";
      ASSERT_EQ(warm[i].bary, cold[i].bary) << "row " << i << ", " << threads << " threads";
    }
  }

  // The channel acts: against the plain projection its own term is lower and some rows move.
  const SurfaceMap plain = projector.Project(p, qp, w.beta, w.gamma, nullptr, 1);
  double feature_with = 0, feature_without = 0;
  int moved = 0;
  for (int i = 0; i < plain.size(); ++i) {
    feature_with += Objective(cold[i], F, A, &B, h, p, qp, s, 0, 0, 1, i);
    feature_without += Objective(plain[i], F, A, &B, h, p, qp, s, 0, 0, 1, i);
    moved += plain[i].face != cold[i].face;
  }
  EXPECT_LT(feature_with, feature_without);
  EXPECT_GT(moved, 10);
}

INSTANTIATE_TEST_SUITE_P(
    Weights, FeatureProjection,
    ::testing::Values(FeatureWeights{1e3, 2e4, 1e3}, FeatureWeights{2e5, 2e4, 2e3},
                      FeatureWeights{1.0, 1.0, 0.05}, FeatureWeights{1.0, 0.0, 0.1},
                      FeatureWeights{1.0, 0.0, 10.0}, FeatureWeights{0.0, 1.0, 0.1}));

// A feature with strong smooth variation over the unit sphere (values in about ±13), like the
// clamped, smoothed mean curvature of a mesh with creases.
Eigen::VectorXd RidgeFeature(const Vertices& V) {
  Eigen::VectorXd h(V.rows());
  for (int i = 0; i < V.rows(); ++i)
    h(i) = 10.0 * std::sin(6.0 * V(i, 0)) * std::cos(5.0 * V(i, 1)) + 3.0 * V(i, 2);
  return h;
}

// Rows near surface points x (p on A, q on B, noise sigma); s the feature at x for even rows and
// at an unrelated surface point for odd rows: there the feature term dominates the row's
// objective, the case that only the feature ranges can prune.
void MismatchedRows(const Vertices& A, const Vertices& B, const Faces& F, const Eigen::VectorXd& h,
                    int rows, double sigma, std::mt19937& rng, Vertices* p, Vertices* q,
                    Eigen::VectorXd* s) {
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, sigma);
  const auto random_point = [&] {
    SurfacePoint x;
    x.face = face(rng);
    x.bary << u(rng), u(rng), u(rng);
    x.bary /= x.bary.sum();
    return x;
  };
  const auto feature_at = [&](const SurfacePoint& x) {
    double value = 0.0;
    for (int k = 0; k < 3; ++k) value += x.bary(k) * h(F(x.face, k));
    return value;
  };
  p->resize(rows, 3);
  q->resize(rows, 3);
  s->resize(rows);
  for (int i = 0; i < rows; ++i) {
    const SurfacePoint x = random_point();
    p->row(i) = x.Evaluate(A, F) + Eigen::RowVector3d(n(rng), n(rng), n(rng));
    q->row(i) = x.Evaluate(B, F) + Eigen::RowVector3d(n(rng), n(rng), n(rng));
    (*s)(i) = i % 2 == 0 ? feature_at(x) : feature_at(random_point());
  }
}

// Every row of `got` has the oracle's objective (up to rounding), and its face except for exact
// ties (at most max_other_faces rows).
void ExpectOracleRows(const SurfaceMap& got, const SurfaceMap& oracle, const Faces& F,
                      const Vertices& A, const Vertices& B, const Eigen::VectorXd& h,
                      const Vertices& p, const Vertices* q, const Eigen::VectorXd& s,
                      const FeatureWeights& w, int max_other_faces) {
  ASSERT_EQ(got.size(), oracle.size());
  int other_face = 0;
  for (int i = 0; i < got.size(); ++i) {
    const double g = Objective(got[i], F, A, &B, h, p, q, s, w.beta, w.gamma, w.kappa, i);
    const double o = Objective(oracle[i], F, A, &B, h, p, q, s, w.beta, w.gamma, w.kappa, i);
    EXPECT_NEAR(g, o, 1e-12 * o + 1e-300) << "row " << i;
    other_face += got[i].face != oracle[i].face;
  }
  EXPECT_LE(other_face, max_other_faces) << "rows off the oracle's face (exact ties only)";
}

class FeaturePruning : public ::testing::TestWithParam<FeatureWeights> {};

// The dominant-feature case: exact against the oracle cold, warm from the answer itself, warm from
// unrelated faces and on any thread count, and the feature ranges prune: cold, 6–12 exact tests
// per row of 5,120 faces here; with the position bounds alone 33–102 for kappa ≥ 3 (7 at 0.3).
TEST_P(FeaturePruning, DominantFeatureMatchesBruteForceAndPrunes) {
  const FeatureWeights w = GetParam();
  std::mt19937 rng(static_cast<unsigned>(11 + w.kappa + w.gamma));
  const TriangleMesh sphere = MakeIcosphere(4);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.005, rng);
  const Vertices B = Noisy(Bend(A), 0.005, rng);
  const Eigen::VectorXd h = RidgeFeature(A);
  constexpr int kRows = 400;
  Vertices p, q;
  Eigen::VectorXd s;
  MismatchedRows(A, B, F, h, kRows, 0.01, rng, &p, &q, &s);
  const Vertices* qp = w.gamma > 0 ? &q : nullptr;
  const FeatureTerm feature{&s, w.kappa};
  const SurfaceMap oracle = ProjectBruteForce(F, A, &B, p, qp, w.beta, w.gamma, &h, feature);

  Projector projector(F, A);
  projector.SetSecondary(B);
  projector.SetFeature(h);
  ProjectionStats cold_stats;
  const SurfaceMap cold =
      projector.Project(p, qp, w.beta, w.gamma, nullptr, 1, &cold_stats, feature);
  ExpectOracleRows(cold, oracle, F, A, B, h, p, qp, s, w, 3);
  const double tests_per_row = double(cold_stats.candidates_tested) / kRows;
  EXPECT_LT(tests_per_row, 20) << "the feature ranges do not prune (" << F.rows() << " faces)";

  std::vector<SurfacePoint> random_rows(kRows);
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  for (SurfacePoint& x : random_rows) x.face = face(rng);
  const SurfaceMap random_faces(std::move(random_rows));
  for (const SurfaceMap* previous : {&oracle, &cold, &random_faces})
    for (int threads : {1, 2}) {
      const SurfaceMap warm =
          projector.Project(p, qp, w.beta, w.gamma, previous, threads, nullptr, feature);
      for (int i = 0; i < warm.size(); ++i) {
        ASSERT_EQ(warm[i].face, cold[i].face) << "row " << i << ", " << threads << " threads";
        ASSERT_EQ(warm[i].bary, cold[i].bary) << "row " << i << ", " << threads << " threads";
      }
    }
}

// kappa from a term comparable to the positions' (0.3) to one that dominates them (3e3 against
// beta = 1e3: a feature mismatch of 1 weighs as a distance of 1.7); lead tree A, lead tree B
// (gamma > beta), one set only (gamma = 0 and beta = 0).
INSTANTIATE_TEST_SUITE_P(
    Weights, FeaturePruning,
    ::testing::Values(FeatureWeights{1e3, 2e4, 0.3}, FeatureWeights{1e3, 2e4, 30.0},
                      FeatureWeights{2e5, 2e4, 3e3}, FeatureWeights{1e3, 2e4, 3e3},
                      FeatureWeights{1e3, 0.0, 3.0}, FeatureWeights{1e3, 0.0, 3e3},
                      FeatureWeights{0.0, 1e3, 30.0}));

// The trees' feature ranges follow the latest SetFeature and SetSecondary in either order: a
// projector that saw another feature and other secondary positions first gives the oracle's rows
// for the current ones, whichever tree leads the walk.
TEST(ProjectorFeature, RangesFollowSetFeatureAndSetSecondaryInAnyOrder) {
  std::mt19937 rng(21);
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.01, rng);
  const Vertices B = Noisy(Bend(A), 0.01, rng);
  const Vertices B_old = Noisy(A, 0.05, rng);
  const Eigen::VectorXd h = RidgeFeature(A);
  const Eigen::VectorXd h_old = -h;
  Vertices p, q;
  Eigen::VectorXd s;
  MismatchedRows(A, B, F, h, 200, 0.01, rng, &p, &q, &s);
  Projector feature_first(F, A), secondary_first(F, A);
  feature_first.SetFeature(h_old);
  feature_first.SetSecondary(B_old);
  feature_first.SetFeature(h);
  feature_first.SetSecondary(B);
  secondary_first.SetSecondary(B_old);
  secondary_first.SetFeature(h_old);
  secondary_first.SetSecondary(B);
  secondary_first.SetFeature(h);
  for (const FeatureWeights w : {FeatureWeights{2e4, 1e3, 3e2}, FeatureWeights{1e3, 2e4, 3e2}}) {
    const FeatureTerm feature{&s, w.kappa};
    const SurfaceMap oracle = ProjectBruteForce(F, A, &B, p, &q, w.beta, w.gamma, &h, feature);
    for (const Projector* projector : {&feature_first, &secondary_first}) {
      const SurfaceMap got =
          projector->Project(p, &q, w.beta, w.gamma, nullptr, 1, nullptr, feature);
      ExpectOracleRows(got, oracle, F, A, B, h, p, &q, s, w, 2);
    }
  }
}

// ProjectMidpoints with the dominant feature, with and without the secondary set: the oracle's
// rows for the midpoints (seeded by b, as the projection guard calls it).
TEST(ProjectorFeature, MidpointsWithADominantFeatureMatchBruteForce) {
  std::mt19937 rng(23);
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.01, rng);
  const Vertices B = Bend(A);
  const Eigen::VectorXd h = RidgeFeature(A);
  Projector projector(F, A);
  projector.SetSecondary(B);
  projector.SetFeature(h);
  const Midpoints m = RandomMidpoints(F, A, B, h, 200, rng);
  const SurfaceMap &a = m.a, &b = m.b;
  const Vertices &p = m.p, &q = m.q;
  const Eigen::VectorXd& s = m.s;
  for (const FeatureWeights w : {FeatureWeights{1e3, 2e4, 3e3}, FeatureWeights{1e3, 0.0, 3e2}}) {
    const Vertices* qp = w.gamma > 0 ? &q : nullptr;
    const SurfaceMap got = projector.ProjectMidpoints(a, b, w.beta, w.gamma, 1, w.kappa);
    const SurfaceMap oracle =
        ProjectBruteForce(F, A, &B, p, qp, w.beta, w.gamma, &h, {&s, w.kappa});
    ExpectOracleRows(got, oracle, F, A, B, h, p, qp, s, w, 2);
  }
}

TEST(ProjectorFeature, ZeroWeightIsThePlainProjectionBitForBit) {
  std::mt19937 rng(5);
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.02, rng);
  const Vertices B = Bend(A);
  const Eigen::VectorXd h = VertexFeature(A, rng);
  Vertices p, q;
  Eigen::VectorXd s, unused;
  RowsAround(A, F, h, 200, rng, &p, &s);
  RowsAround(B, F, h, 200, rng, &q, &unused);
  Projector plain(F, A), with(F, A);
  plain.SetSecondary(B);
  with.SetSecondary(B);
  with.SetFeature(h);
  ProjectionStats a, b;
  const SurfaceMap x = plain.Project(p, &q, 1e3, 2e4, nullptr, 2, &a);
  const SurfaceMap y = with.Project(p, &q, 1e3, 2e4, nullptr, 2, &b, FeatureTerm{&s, 0.0});
  for (int i = 0; i < x.size(); ++i) {
    ASSERT_EQ(x[i].face, y[i].face) << i;
    ASSERT_EQ(x[i].bary, y[i].bary) << i;
  }
  EXPECT_EQ(a.candidates_tested, b.candidates_tested);
}

TEST(ProjectorFeature, MidpointsIncludeTheFeature) {
  std::mt19937 rng(9);
  const TriangleMesh sphere = MakeIcosphere(2);
  const Faces& F = sphere.F();
  const Vertices A = sphere.V();
  const Vertices B = Bend(A);
  const Eigen::VectorXd h = VertexFeature(A, rng);
  Projector projector(F, A);
  projector.SetSecondary(B);
  projector.SetFeature(h);
  const Midpoints m = RandomMidpoints(F, A, B, h, 150, rng);
  const SurfaceMap &a = m.a, &b = m.b;
  const Vertices &p = m.p, &q = m.q;
  const Eigen::VectorXd& s = m.s;
  const double kappa = 5e3;
  const SurfaceMap got = projector.ProjectMidpoints(a, b, 1e3, 2e4, 1, kappa);
  const SurfaceMap oracle = ProjectBruteForce(F, A, &B, p, &q, 1e3, 2e4, &h, {&s, kappa});
  for (int i = 0; i < got.size(); ++i) {
    const double g = Objective(got[i], F, A, &B, h, p, &q, s, 1e3, 2e4, kappa, i);
    const double o = Objective(oracle[i], F, A, &B, h, p, &q, s, 1e3, 2e4, kappa, i);
    EXPECT_NEAR(g, o, 1e-12 * o + 1e-300) << i;
  }
  Projector no_feature(F, A);
  no_feature.SetSecondary(B);
  EXPECT_THROW(no_feature.ProjectMidpoints(a, b, 1e3, 2e4, 1, kappa), InputError);
}

TEST(ProjectorFeature, ClearErrorsForBadInput) {
  const TriangleMesh sphere = MakeIcosphere(1);
  const Faces& F = sphere.F();
  const Vertices& A = sphere.V();
  const Eigen::VectorXd h = Eigen::VectorXd::Ones(A.rows());
  const Vertices p = A;
  const Eigen::VectorXd s = Eigen::VectorXd::Zero(p.rows());
  Projector projector(F, A);
  EXPECT_THROW(projector.Project(p, nullptr, 1, 0, nullptr, 1, nullptr, {&s, 1.0}), InputError)
      << "no SetFeature";
  EXPECT_THROW(projector.SetFeature(Eigen::VectorXd::Ones(A.rows() - 1)), InputError);
  Eigen::VectorXd bad = h;
  bad(3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(projector.SetFeature(bad), InputError);
  projector.SetFeature(h);
  const Eigen::VectorXd short_s = Eigen::VectorXd::Zero(p.rows() - 1);
  EXPECT_THROW(projector.Project(p, nullptr, 1, 0, nullptr, 1, nullptr, {&short_s, 1.0}),
               InputError);
  EXPECT_THROW(projector.Project(p, nullptr, 1, 0, nullptr, 1, nullptr, {&s, -1.0}), InputError);
  EXPECT_THROW(projector.Project(p, nullptr, 1, 0, nullptr, 1, nullptr, {&s, std::nan("")}),
               InputError);
  Eigen::VectorXd nan_s = s;
  nan_s(0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(projector.Project(p, nullptr, 1, 0, nullptr, 1, nullptr, {&nan_s, 1.0}), InputError);
  EXPECT_THROW(ProjectBruteForce(F, A, nullptr, p, nullptr, 1, 0, nullptr, {&s, 1.0}), InputError);
}

}  // namespace
}  // namespace libmatch

#include "libmatch/projection/projector.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::Bend;
using testing::Noisy;

// Rows: random points on the mesh (random face, random barycentric) moved by noise of a size
// that cycles through near, mid and far.
Vertices PointsAround(const Vertices& V, const Faces& F, int rows, std::mt19937& rng,
                      SurfaceMap* sampled = nullptr) {
  std::uniform_int_distribution<int> face(0, static_cast<int>(F.rows()) - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  Vertices P(rows, 3);
  std::vector<SurfacePoint> points(rows);
  const double sigmas[] = {1e-3, 0.05, 0.5, 3.0};
  for (int i = 0; i < rows; ++i) {
    SurfacePoint s;
    s.face = face(rng);
    s.bary << u(rng), u(rng), u(rng);
    s.bary /= s.bary.sum();
    points[i] = s;
    const double sigma = sigmas[i % 4];
    P.row(i) = s.Evaluate(V, F) + sigma * Eigen::RowVector3d(n(rng), n(rng), n(rng));
  }
  if (sampled) *sampled = SurfaceMap(std::move(points));
  return P;
}

// The joint squared distance of map row i, evaluated independently of the library's routine.
double JointDistance(const SurfacePoint& s, const Faces& F, const Vertices& A, const Vertices* B,
                     const Vertices& p, const Vertices* q, double beta, double gamma, int i) {
  double d2 = beta * (s.Evaluate(A, F) - p.row(i)).squaredNorm();
  if (gamma > 0) d2 += gamma * (s.Evaluate(*B, F) - q->row(i)).squaredNorm();
  return d2;
}

void ExpectSameAsOracle(const SurfaceMap& got, const SurfaceMap& oracle, const Faces& F,
                        const Vertices& A, const Vertices* B, const Vertices& p, const Vertices* q,
                        double beta, double gamma) {
  ASSERT_EQ(got.size(), oracle.size());
  got.Check(static_cast<int>(F.rows()), 1e-12);
  int ties = 0;
  for (int i = 0; i < got.size(); ++i) {
    const double d_got = JointDistance(got[i], F, A, B, p, q, beta, gamma, i);
    const double d_oracle = JointDistance(oracle[i], F, A, B, p, q, beta, gamma, i);
    EXPECT_NEAR(d_got, d_oracle, 1e-12 * d_oracle + 1e-300) << "row " << i;
    if (got[i].face != oracle[i].face) {
      ++ties;
      EXPECT_NEAR(d_got, d_oracle, 1e-14 * d_oracle)
          << "row " << i << ": face " << got[i].face << " vs oracle " << oracle[i].face;
    }
  }
  EXPECT_LE(ties, got.size() / 100) << "too many rows on another face";
}

struct Weights {
  double beta, gamma;
};

class JointProjection : public ::testing::TestWithParam<Weights> {};

TEST_P(JointProjection, MatchesBruteForceColdWarmAndAnyThreadCount) {
  const Weights w = GetParam();
  std::mt19937 rng(static_cast<unsigned>(1000 * std::log10(w.beta + 1) + std::log10(w.gamma + 1)));
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.02, rng);
  const Vertices B = Noisy(Bend(A), 0.02, rng);
  const Vertices p = PointsAround(A, F, 300, rng);
  const Vertices q = PointsAround(B, F, 300, rng);

  Projector projector(F, A);
  projector.SetSecondary(B);
  const SurfaceMap oracle = ProjectBruteForce(F, A, &B, p, &q, w.beta, w.gamma);

  ProjectionStats cold_stats;
  const SurfaceMap cold = projector.Project(p, &q, w.beta, w.gamma, nullptr, 1, &cold_stats);
  ExpectSameAsOracle(cold, oracle, F, A, &B, p, &q, w.beta, w.gamma);
  EXPECT_EQ(cold_stats.rows, 300);
  EXPECT_EQ(cold_stats.rows_changed_face, 300);
  EXPECT_LT(cold_stats.candidates_tested, 300L * F.rows() / 4) << "pruning does not prune";

  // Warm start from an unrelated map (random faces): the same answer.
  SurfaceMap random_faces;
  PointsAround(A, F, 300, rng, &random_faces);
  for (int threads : {1, 2, 3}) {
    ProjectionStats stats;
    const SurfaceMap warm =
        projector.Project(p, &q, w.beta, w.gamma, &random_faces, threads, &stats);
    ExpectSameAsOracle(warm, oracle, F, A, &B, p, &q, w.beta, w.gamma);
    for (int i = 0; i < warm.size(); ++i) {
      ASSERT_EQ(warm[i].face, cold[i].face) << "row " << i << ", " << threads << " threads";
      ASSERT_EQ(warm[i].bary, cold[i].bary) << "row " << i << ", " << threads << " threads";
    }
  }
  // Warm start from the answer itself: nothing changes and little work is done.
  ProjectionStats again;
  const SurfaceMap same = projector.Project(p, &q, w.beta, w.gamma, &cold, 2, &again);
  EXPECT_EQ(again.rows_changed_face, 0);
  EXPECT_LE(again.candidates_tested, cold_stats.candidates_tested + 300);
  for (int i = 0; i < same.size(); ++i) EXPECT_EQ(same[i].face, cold[i].face);
}

INSTANTIATE_TEST_SUITE_P(Weights, JointProjection,
                         ::testing::Values(Weights{1e3, 2e4}, Weights{2e5, 2e4}, Weights{1.0, 1.0},
                                           Weights{1e6, 1e-2}, Weights{1e-2, 1e6},
                                           Weights{1.0, 0.0}, Weights{0.0, 1.0}),
                         [](const ::testing::TestParamInfo<Weights>& info) {
                           const auto name = [](double w) {
                             char text[32];
                             std::snprintf(text, sizeof text, "%g", w);
                             std::string s(text);
                             for (char& c : s)
                               if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return s;
                           };
                           return "beta" + name(info.param.beta) + "_gamma" +
                                  name(info.param.gamma);
                         });

TEST(Projector, DegenerateFacesInTheMesh) {
  std::mt19937 rng(11);
  const TriangleMesh sphere = MakeIcosphere(2);
  const Faces& F = sphere.F();
  Vertices A = Noisy(sphere.V(), 0.01, rng);
  // Collapse a few edges geometrically (zero-area faces) and flatten a fan into needles.
  for (int f = 0; f < F.rows(); f += 37) A.row(F(f, 1)) = A.row(F(f, 0));
  for (int f = 5; f < F.rows(); f += 41)
    A.row(F(f, 2)) = A.row(F(f, 0)) + 1e-9 * (A.row(F(f, 1)) - A.row(F(f, 0)));
  const Vertices B = Bend(A);
  const Vertices p = PointsAround(A, F, 200, rng);
  const Vertices q = PointsAround(B, F, 200, rng);
  Projector projector(F, A);
  projector.SetSecondary(B);
  for (const Weights w : {Weights{1.0, 0.0}, Weights{1e3, 2e4}, Weights{2e5, 2e4}}) {
    const SurfaceMap got = projector.Project(p, &q, w.beta, w.gamma, nullptr, 2);
    ExpectSameAsOracle(got, ProjectBruteForce(F, A, &B, p, &q, w.beta, w.gamma), F, A, &B, p, &q,
                       w.beta, w.gamma);
  }
}

TEST(Projector, ConcurrentCallsOnOneProjectorAgree) {
  std::mt19937 rng(12);
  const TriangleMesh sphere = MakeIcosphere(3);
  const Faces& F = sphere.F();
  const Vertices A = Noisy(sphere.V(), 0.02, rng);
  const Vertices B = Bend(A);
  const Vertices p = PointsAround(A, F, 500, rng);
  const Vertices q = PointsAround(B, F, 500, rng);
  Projector projector(F, A);
  projector.SetSecondary(B);
  const SurfaceMap reference = projector.Project(p, &q, 1e3, 2e4, nullptr, 1);
  std::vector<SurfaceMap> results(3);
  std::vector<std::thread> callers;
  for (int c = 0; c < 3; ++c)
    callers.emplace_back([&, c] { results[c] = projector.Project(p, &q, 1e3, 2e4, nullptr, 2); });
  for (std::thread& t : callers) t.join();
  for (const SurfaceMap& r : results)
    for (int i = 0; i < reference.size(); ++i) {
      ASSERT_EQ(r[i].face, reference[i].face);
      ASSERT_EQ(r[i].bary, reference[i].bary);
    }
}

TEST(Projector, RandomWeightsOnMeshesWithBoundaryAndHandles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> log_weight(-3.0, 6.0);
  const TriangleMesh meshes[] = {MakeTorus(24, 12), MakeGrid(20, 15, 2.0, 1.5)};
  for (const TriangleMesh& mesh : meshes) {
    const Faces& F = mesh.F();
    const Vertices A = Noisy(mesh.V(), 0.01, rng);
    const Vertices B = Noisy(Bend(mesh.V()), 0.01, rng);
    Projector projector(F, A);
    projector.SetSecondary(B);
    for (int trial = 0; trial < 4; ++trial) {
      const double beta = std::pow(10.0, log_weight(rng)), gamma = std::pow(10.0, log_weight(rng));
      const Vertices p = PointsAround(A, F, 150, rng);
      const Vertices q = PointsAround(B, F, 150, rng);
      const SurfaceMap got = projector.Project(p, &q, beta, gamma, nullptr, 2);
      ExpectSameAsOracle(got, ProjectBruteForce(F, A, &B, p, &q, beta, gamma), F, A, &B, p, &q,
                         beta, gamma);
    }
  }
}

TEST(Projector, OwnVerticesProjectExactlyOntoThemselves) {
  std::mt19937 rng(8);
  const TriangleMesh sphere = MakeIcosphere(3);
  const Vertices A = Noisy(sphere.V(), 0.05, rng);
  const SurfaceMap map = ProjectOnce(A, A, sphere.F(), 2);
  ASSERT_EQ(map.size(), A.rows());
  for (int i = 0; i < A.rows(); ++i) {
    EXPECT_EQ(map[i].Evaluate(A, sphere.F()), A.row(i)) << "vertex " << i;
    EXPECT_EQ(map[i].bary.maxCoeff(), 1.0) << "vertex " << i;
  }
  // And in R^6: (A, B) against its own vertices.
  const Vertices B = Bend(A);
  Projector projector(sphere.F(), A);
  projector.SetSecondary(B);
  const SurfaceMap joint = projector.Project(A, &B, 1e3, 2e4, nullptr, 2);
  for (int i = 0; i < A.rows(); ++i) {
    EXPECT_EQ(joint[i].Evaluate(A, sphere.F()), A.row(i)) << "vertex " << i;
    EXPECT_EQ(joint[i].Evaluate(B, sphere.F()), B.row(i)) << "vertex " << i;
  }
}

TEST(Projector, NewSecondaryPositionsAreUsed) {
  std::mt19937 rng(9);
  const TriangleMesh sphere = MakeIcosphere(2);
  const Faces& F = sphere.F();
  const Vertices A = sphere.V();
  const Vertices p = PointsAround(A, F, 100, rng);
  const Vertices q = PointsAround(Bend(A), F, 100, rng);
  Projector projector(F, A);
  Vertices B = Noisy(A, 0.1, rng);
  projector.SetSecondary(B);
  const SurfaceMap first = projector.Project(p, &q, 1.0, 50.0, nullptr, 1);
  B = Bend(A);
  projector.SetSecondary(B);
  const SurfaceMap second = projector.Project(p, &q, 1.0, 50.0, &first, 1);
  ExpectSameAsOracle(second, ProjectBruteForce(F, A, &B, p, &q, 1.0, 50.0), F, A, &B, p, &q, 1.0,
                     50.0);
}

// ProjectMidpoints (the projection guard's halving): the brute-force projection of the midpoint
// of the two rows' images in the step's space, (√β A, √γ B) in R^6 (R^3 with gamma = 0).
TEST(Projector, MidpointsAreProjectedInTheStepsOwnSpace) {
  std::mt19937 rng(21);
  const TriangleMesh sphere = MakeIcosphere(2);
  const Faces& F = sphere.F();
  const Vertices A = sphere.V();
  const Vertices B = Bend(A);
  Projector projector(F, A);
  projector.SetSecondary(B);
  SurfaceMap a, b;
  PointsAround(A, F, 200, rng, &a);
  PointsAround(A, F, 200, rng, &b);
  for (const Weights w : {Weights{1.0, 0.0}, Weights{1e3, 2e4}, Weights{2e5, 2e4}}) {
    const Vertices p = 0.5 * (a.Apply(A, F) + b.Apply(A, F));
    const Vertices q = 0.5 * (a.Apply(B, F) + b.Apply(B, F));
    const SurfaceMap got = projector.ProjectMidpoints(a, b, w.beta, w.gamma, 1);
    ExpectSameAsOracle(got, ProjectBruteForce(F, A, &B, p, &q, w.beta, w.gamma), F, A, &B, p, &q,
                       w.beta, w.gamma);
  }
  // Between a row and itself the midpoint is the row's own point.
  const SurfaceMap same = projector.ProjectMidpoints(a, a, 1e3, 2e4, 1);
  for (int i = 0; i < a.size(); ++i)
    EXPECT_LT((same[i].Evaluate(A, F) - a[i].Evaluate(A, F)).norm(), 1e-9) << i;
  const SurfaceMap shorter(std::vector<SurfacePoint>(a.points().begin(), a.points().end() - 1));
  EXPECT_THROW(projector.ProjectMidpoints(a, shorter, 1.0, 0.0, 1), InputError);
  Projector primary_only(F, A);
  EXPECT_THROW(primary_only.ProjectMidpoints(a, b, 1.0, 1.0, 1), InputError);  // no secondary
}

TEST(Projector, ClearErrorsForBadInput) {
  const TriangleMesh sphere = MakeIcosphere(1);
  const Faces& F = sphere.F();
  const Vertices& A = sphere.V();
  Faces bad = F;
  bad(3, 1) = static_cast<int>(A.rows());
  EXPECT_THROW(Projector(bad, A), InputError);
  EXPECT_THROW(Projector(Faces(0, 3), A), InputError);
  Vertices nan = A;
  nan(2, 0) = std::nan("");
  EXPECT_THROW(Projector(F, nan), InputError);

  Projector projector(F, A);
  EXPECT_THROW(projector.SetSecondary(Vertices(A.topRows(5))), InputError);
  const Vertices p = A.topRows(10);
  EXPECT_THROW(projector.Project(p, &p, 1.0, 1.0, nullptr, 1), InputError);  // no secondary
  projector.SetSecondary(A);
  EXPECT_THROW(projector.Project(p, nullptr, 1.0, 1.0, nullptr, 1), InputError);  // no q
  const Vertices q5 = A.topRows(5);
  EXPECT_THROW(projector.Project(p, &q5, 1.0, 1.0, nullptr, 1), InputError);
  EXPECT_THROW(projector.Project(p, &p, -1.0, 1.0, nullptr, 1), InputError);
  EXPECT_THROW(projector.Project(p, &p, 0.0, 0.0, nullptr, 1), InputError);
  EXPECT_THROW(projector.Project(p, &p, 1.0, INFINITY, nullptr, 1), InputError);
  EXPECT_THROW(projector.Project(nan.topRows(10), nullptr, 1.0, 0.0, nullptr, 1), InputError);
  const SurfaceMap short_map = SurfaceMap::FromVertexMap(Eigen::VectorXi::Zero(3), F);
  EXPECT_THROW(projector.Project(p, nullptr, 1.0, 0.0, &short_map, 1), InputError);
  SurfaceMap wrong_face = SurfaceMap::FromVertexMap(Eigen::VectorXi::Zero(10), F);
  wrong_face[4].face = static_cast<int>(F.rows());
  EXPECT_THROW(projector.Project(p, nullptr, 1.0, 0.0, &wrong_face, 1), InputError);
  // Nothing to project is not an error.
  EXPECT_EQ(projector.Project(Vertices(0, 3), nullptr, 1.0, 0.0, nullptr, 2).size(), 0);
}

TEST(Projector, FaustPairMatchesBruteForceOnSampledRows) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  const TriangleMesh source = LoadMesh(data + "/faust_r/off/tr_reg_000.off").mesh;
  const TriangleMesh target = LoadMesh(data + "/faust_r/off/tr_reg_010.off").mesh;
  const Faces& Ft = target.F();
  const Vertices X = UnitAreaSimilarity(source).Apply(source.V());
  const Vertices Xt = UnitAreaSimilarity(target).Apply(target.V());
  // Ỹ: the target moved towards the source (a crude stand-in), rows: every 17th source vertex.
  const Vertices Yt = Bend(Xt);
  const int rows = static_cast<int>((X.rows() + 16) / 17);
  Vertices p(rows, 3), q(rows, 3);
  for (int i = 0; i < rows; ++i) p.row(i) = q.row(i) = X.row(17 * i);
  Projector projector(Ft, Xt);
  projector.SetSecondary(Yt);
  for (const Weights w : {Weights{1e3, 2e4}, Weights{2e5, 2e4}}) {
    const SurfaceMap got = projector.Project(p, &q, w.beta, w.gamma, nullptr, 2);
    ExpectSameAsOracle(got, ProjectBruteForce(Ft, Xt, &Yt, p, &q, w.beta, w.gamma), Ft, Xt, &Yt, p,
                       &q, w.beta, w.gamma);
  }
}

}  // namespace
}  // namespace libmatch

// AddShellEnergy (the public Ceres entry point) and the element table it is built from.
#include "libmatch/energy/shell_elements.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <random>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

Vertices Jittered(const Vertices& V, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, amount);
  Vertices out = V;
  for (int i = 0; i < out.rows(); ++i)
    for (int k = 0; k < 3; ++k) out(i, k) += n(rng);
  return out;
}

TEST(ShellElements, OneEntryPerFaceAndHinge) {
  const TriangleMesh mesh = MakeIcosphere(1);
  const ShellElements elements(mesh);
  EXPECT_EQ(elements.num_vertices, mesh.num_vertices());
  EXPECT_EQ(elements.triangles.size(), static_cast<size_t>(mesh.num_faces()));
  EXPECT_EQ(elements.membrane.size(), elements.triangles.size());
  EXPECT_EQ(elements.hinges.size(), mesh.hinges().size());
  EXPECT_EQ(elements.bending.size(), elements.hinges.size());
}

// The residual blocks add up to the scalar-form energy W_def, for both bending models.
TEST(AddShellEnergy, CostEqualsDeformationEnergy) {
  const TriangleMesh rest =
      TriangleMesh(Jittered(MakeIcosphere(2).V(), 0.02, 1), MakeIcosphere(2).F());
  Vertices Y = Jittered(rest.V(), 0.05, 2);
  for (BendingModel model : {BendingModel::kCosine, BendingModel::kDiscreteShells}) {
    ElasticParams params;
    params.alpha = 3.0;
    params.eta = 0.5;
    params.bending = model;
    ceres::Problem problem;
    AddShellEnergy(&problem, rest, params, Y.data());
    EXPECT_EQ(problem.NumResidualBlocks(),
              rest.num_faces() + static_cast<int>(rest.hinges().size()));
    double cost = 0;
    ASSERT_TRUE(
        problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr));
    const double expected = DeformationEnergy(rest, Y, params).total;
    EXPECT_GT(expected, 0.0);
    EXPECT_NEAR(cost, expected, 1e-12 * expected);
  }
}

TEST(AddShellEnergy, ZeroWeightsAddNoBlocksAndAMaskMustMatchTheHinges) {
  const TriangleMesh rest = MakeIcosphere(1);
  Vertices Y = rest.V();
  ElasticParams params;
  params.eta = 0.0;
  ceres::Problem problem;
  AddShellEnergy(&problem, rest, params, Y.data());
  EXPECT_EQ(problem.NumResidualBlocks(), rest.num_faces());  // membrane only
  const ShellElements elements(rest);
  const std::vector<char> short_mask(elements.hinges.size() - 1, 1);
  EXPECT_THROW(AddShellEnergy(&problem, elements, ElasticParams(), Y.data(), &short_mask),
               InputError);
}

// A masked-out hinge contributes nothing; the mask is read at evaluation time.
TEST(AddShellEnergy, ReadsTheAdmissibleMaskAtEvaluation) {
  const TriangleMesh rest = MakeIcosphere(1);
  Vertices Y = Jittered(rest.V(), 0.05, 3);
  const ShellElements elements(rest);
  ElasticParams params;
  params.alpha = 0.0;  // bending only
  params.eta = 1.0;
  std::vector<char> mask = AdmissibleHinges(elements, Y.data());
  ASSERT_EQ(std::count(mask.begin(), mask.end(), 1), static_cast<long>(mask.size()));
  ceres::Problem problem;
  AddShellEnergy(&problem, elements, params, Y.data(), &mask);
  double all = 0, none = 0;
  ASSERT_TRUE(problem.Evaluate(ceres::Problem::EvaluateOptions(), &all, nullptr, nullptr, nullptr));
  std::fill(mask.begin(), mask.end(), 0);
  ASSERT_TRUE(
      problem.Evaluate(ceres::Problem::EvaluateOptions(), &none, nullptr, nullptr, nullptr));
  EXPECT_GT(all, 0.0);
  EXPECT_EQ(none, 0.0);
}

}  // namespace
}  // namespace libmatch

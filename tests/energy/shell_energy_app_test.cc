// The shell-energy program prints the library's energies, one `name value` line each, exactly.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "test_support.h"

namespace libmatch {
namespace {

// Runs the program with `args`, its output going to DIR/out.txt (DIR: a test's own directory).
std::map<std::string, double> RunShellEnergy(const std::string& dir, const std::string& args,
                                             int* exit_code) {
  const std::string program = std::string(LIBMATCH_BINARY_DIR) + "/bin/shell-energy";
  const std::string out = dir + "/out.txt";
  const int status = std::system((program + " " + args + " > " + out + " 2>&1").c_str());
  *exit_code = WEXITSTATUS(status);
  std::map<std::string, double> values;
  std::ifstream in(out);
  std::string name;
  double value;
  while (in >> name >> value) values[name] = value;
  return values;
}

TEST(ShellEnergyApp, PrintsTheLibraryEnergiesWithRoundTripPrecision) {
  const std::string program = std::string(LIBMATCH_BINARY_DIR) + "/bin/shell-energy";
  if (!std::filesystem::exists(program)) GTEST_SKIP() << program << " not built";
  const TriangleMesh rest = MakeTorus(12, 8);
  std::mt19937 rng(31);
  std::normal_distribution<double> n(0.0, 0.03);
  Vertices Y = rest.V();
  for (int i = 0; i < Y.rows(); ++i)
    for (int k = 0; k < 3; ++k) Y(i, k) += n(rng);
  const std::string dir = testing::MakeTempDir("shell_energy_meshes");
  WriteMesh(dir + "/rest.off", rest.V(), rest.F());
  WriteMesh(dir + "/deformed.off", Y, rest.F());
  int code = -1;
  const auto values = RunShellEnergy(
      dir, dir + "/rest.off " + dir + "/deformed.off --alpha 3 --eta 0.5 --mu 2", &code);
  ASSERT_EQ(code, 0);
  ElasticParams params;
  params.alpha = 3;
  params.eta = 0.5;
  params.mu = 2;
  const TriangleMesh reread(ReadMesh(dir + "/rest.off").V, rest.F());
  const Vertices y_reread = ReadMesh(dir + "/deformed.off").V;
  const DeformationEnergies cosine = DeformationEnergy(reread, y_reread, params);
  params.bending = BendingModel::kDiscreteShells;
  const DeformationEnergies ds = DeformationEnergy(reread, y_reread, params);
  ASSERT_EQ(values.count("W_mem"), 1u);
  EXPECT_EQ(values.at("W_mem"), cosine.membrane);
  EXPECT_EQ(values.at("W_bnd_cos"), cosine.bending);
  EXPECT_EQ(values.at("W_bnd_ds"), ds.bending);
  EXPECT_EQ(values.at("W_def"), cosine.total);
  EXPECT_EQ(values.at("interior_edges"), static_cast<double>(rest.hinges().size()));
}

TEST(ShellEnergyApp, RefusesDifferentConnectivityWithExitCode2) {
  const std::string program = std::string(LIBMATCH_BINARY_DIR) + "/bin/shell-energy";
  if (!std::filesystem::exists(program)) GTEST_SKIP() << program << " not built";
  const std::string dir = testing::MakeTempDir("shell_energy_mismatch");
  const TriangleMesh a = MakeIcosphere(1), b = MakeIcosphere(2);
  WriteMesh(dir + "/a.off", a.V(), a.F());
  WriteMesh(dir + "/b.off", b.V(), b.F());
  int code = -1;
  RunShellEnergy(dir, dir + "/a.off " + dir + "/b.off", &code);
  EXPECT_EQ(code, 2);
  RunShellEnergy(dir, dir + "/a.off " + dir + "/a.off --epsilon 0.9", &code);
  EXPECT_EQ(code, 2);
}

}  // namespace
}  // namespace libmatch

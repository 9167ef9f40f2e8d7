#include "test_support.h"

#include <sys/wait.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace libmatch::testing {

std::string SharedDataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("LIBMATCH_DATA"); env && fs::is_directory(env)) return env;
  const fs::path candidate = fs::path(LIBMATCH_SOURCE_DIR) / ".." / "shared" / "data";
  if (fs::is_directory(candidate)) return fs::canonical(candidate).string();
  return "";
}

std::string MakeTempDir(const std::string& tag) {
  namespace fs = std::filesystem;
  // One directory per tag and running test: ctest -j runs the tests of one fixture in parallel
  // processes, which must not share (and wipe) each other's files.
  fs::path dir = fs::path(LIBMATCH_BINARY_DIR) / "test-tmp" / tag;
  if (const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info())
    dir /= std::string(test->test_suite_name()) + "." + test->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

ProgramResult RunProgram(const std::string& program, const std::string& args) {
  const std::string cmd =
      std::string(LIBMATCH_BINARY_DIR) + "/bin/" + program + " " + args + " 2>&1";
  ProgramResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Vertices RandomRigidMotion(const Vertices& V, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::RowVector3d t(n(rng), n(rng), n(rng));
  return ((V * R.transpose()).rowwise() + t).eval();
}

}  // namespace libmatch::testing

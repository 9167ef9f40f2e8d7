#include "test_support.h"

#include <sys/wait.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>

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
  // One directory per test program, tag and running test: ctest -j runs the tests of one fixture
  // in parallel processes, and test_sanitized runs some of the same tests as test_fuzz at the same
  // time; none may share (and wipe) another's files.
  fs::path dir = fs::path(LIBMATCH_BINARY_DIR) / "test-tmp";
  std::error_code no_exe;
  if (const fs::path exe = fs::read_symlink("/proc/self/exe", no_exe); !no_exe)
    dir /= exe.filename();
  dir /= tag;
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

Vertices Noisy(const Vertices& V, double sigma, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, sigma);
  Vertices out = V;
  for (int i = 0; i < out.rows(); ++i)
    for (int k = 0; k < 3; ++k) out(i, k) += n(rng);
  return out;
}

Vertices Bend(const Vertices& V) {
  Vertices out(V.rows(), 3);
  for (int i = 0; i < V.rows(); ++i) {
    const double x = V(i, 0), y = V(i, 1), z = V(i, 2);
    out.row(i) << 1.3 * x + 0.2 * std::sin(3 * y), 0.8 * y + 0.1 * z * z, z + 0.3 * x * y;
  }
  return out;
}

Vertices RandomRigidMotion(const Vertices& V, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::RowVector3d t(n(rng), n(rng), n(rng));
  return ((V * R.transpose()).rowwise() + t).eval();
}

ShuffledMesh Shuffle(const TriangleMesh& mesh, std::mt19937& rng) {
  ShuffledMesh s;
  s.old_vertex.resize(mesh.num_vertices());
  std::iota(s.old_vertex.begin(), s.old_vertex.end(), 0);
  std::shuffle(s.old_vertex.begin(), s.old_vertex.end(), rng);
  s.old_face.resize(mesh.num_faces());
  std::iota(s.old_face.begin(), s.old_face.end(), 0);
  std::shuffle(s.old_face.begin(), s.old_face.end(), rng);
  std::vector<int> new_vertex(mesh.num_vertices());
  for (int i = 0; i < mesh.num_vertices(); ++i) new_vertex[s.old_vertex[i]] = i;
  std::uniform_int_distribution<int> corner(0, 2);
  Faces F(mesh.num_faces(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    s.rotation.push_back(corner(rng));
    for (int k = 0; k < 3; ++k)
      F(f, k) = new_vertex[mesh.F()(s.old_face[f], (k + s.rotation[f]) % 3)];
  }
  s.mesh = TriangleMesh(s.Rows(mesh.V()), F);
  return s;
}

Vertices ShuffledMesh::Rows(const Vertices& input) const {
  Vertices out(input.rows(), 3);
  for (int i = 0; i < input.rows(); ++i) out.row(i) = input.row(old_vertex[i]);
  return out;
}

SurfacePoint ShuffledMesh::Point(const SurfacePoint& on_input) const {
  SurfacePoint p;
  p.face = static_cast<int>(std::find(old_face.begin(), old_face.end(), on_input.face) -
                            old_face.begin());
  for (int k = 0; k < 3; ++k) p.bary(k) = on_input.bary((k + rotation[p.face]) % 3);
  return p;
}

SurfaceMap ShuffleMap(const SurfaceMap& map, const ShuffledMesh& rows, const ShuffledMesh& faces) {
  std::vector<SurfacePoint> points;
  for (int i = 0; i < map.size(); ++i) points.push_back(faces.Point(map[rows.old_vertex[i]]));
  return SurfaceMap(points);
}

double MeanMapDistance(const SurfaceMap& a, const SurfaceMap& b, const TriangleMesh& onto) {
  return (a.Apply(onto.V(), onto.F()) - b.Apply(onto.V(), onto.F())).rowwise().norm().mean();
}

int NearestVertex(const Vertices& V, const Eigen::RowVector3d& p) {
  int best = 0;
  for (int v = 1; v < V.rows(); ++v)
    if ((V.row(v) - p).norm() < (V.row(best) - p).norm()) best = v;
  return best;
}

}  // namespace libmatch::testing

// mesh-info FILE... : validate meshes and print their counts, topology, area and every problem.
// Exit code 0 only when all files are valid.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

namespace {

const char* kUsage =
    "usage: mesh-info [--triangulate] FILE...\n"
    "Validates each mesh (OFF, OBJ, PLY) and prints vertex/face/edge counts, connected "
    "components,\n"
    "genus, boundary loops, total area, degenerate faces and every problem found.\n"
    "  --triangulate  accept polygons by splitting them into triangle fans\n"
    "Exit code: 0 when every file is a valid manifold triangle mesh, 2 otherwise.\n";

bool Report(const std::string& path, bool triangulate) {
  using namespace libmatch;
  std::printf("%s\n", path.c_str());
  MeshData data;
  try {
    ReadOptions options;
    options.triangulate = triangulate;
    data = ReadMesh(path, options);
  } catch (const InputError& e) {
    std::printf("  error: %s\n", e.what());
    return false;
  }
  const MeshReport report = ValidateMesh(data.V, data.F);
  std::printf("  vertices %ld  faces %ld\n", static_cast<long>(data.V.rows()),
              static_cast<long>(data.F.rows()));
  for (const MeshProblem& p : report.problems)
    std::printf("  %s: %s\n", p.severity == MeshProblem::Severity::kError ? "error" : "warning",
                p.message.c_str());
  if (!report.ok()) {
    std::printf("  INVALID\n");
    return false;
  }
  const TriangleMesh mesh(data.V, data.F);
  std::printf("  edges %d  components %d  euler %d  genus %d  boundary_loops %zu\n",
              mesh.num_edges(), mesh.num_components(), mesh.euler_characteristic(), mesh.genus(),
              mesh.boundary_loops().size());
  std::printf("  total_area %.10g  bbox_diagonal %.10g  degenerate_faces %d\n", mesh.total_area(),
              mesh.bounding_box_diagonal(), report.zero_area_faces);
  std::printf("  valid\n");
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool triangulate = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!std::strcmp(argv[i], "--triangulate"))
      triangulate = true;
    else if (argv[i][0] == '-') {
      std::fprintf(stderr, "mesh-info: unknown option %s\n%s", argv[i], kUsage);
      return libmatch::kExitBadInput;
    } else
      files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fputs(kUsage, stderr);
    return libmatch::kExitBadInput;
  }
  bool all_valid = true;
  for (const std::string& f : files) all_valid = Report(f, triangulate) && all_valid;
  return all_valid ? libmatch::kExitOk : libmatch::kExitBadInput;
}

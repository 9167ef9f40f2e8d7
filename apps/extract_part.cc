// extract-part: cuts a patch out of a mesh for partial matching (paper §6.2, Fig. 15) and carries a
// ground truth over to it.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/mesh/submesh.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"

namespace {

const char* kUsage =
    "usage: extract-part --mesh M --center V --radius R --output PART [options]\n"
    "Writes the faces of M whose vertices lie within R of vertex V (0-based), measured along\n"
    "edges, as the mesh PART (the largest connected piece, made manifold).\n"
    "  --relative-radius     R is a fraction of sqrt(area of M) instead of mesh units\n"
    "  --index-output FILE   per part vertex, its 0-based vertex id in M: the dense ground truth\n"
    "                        (ground_truth.type v2v) of PART -> M\n"
    "  --map MAP --map-target T --map-output FILE\n"
    "                        restrict a surface map M -> T (e.g. make-example's ground_truth.txt)\n"
    "                        to the part: the ground truth of PART -> T\n"
    "  --rotate AXIS:DEG     rotate the part about its centroid (AXIS x, y or z), as the paper\n"
    "                        does to start partial matching from a distorted projection\n"
    "Exit codes: 0 ok, 2 bad input.\n";

int Run(int argc, char** argv) {
  using namespace libmatch;
  std::string mesh_path, output, index_output, map_path, map_target, map_output, rotate;
  int center = -1;
  double radius = -1;
  bool relative = false;
  for (CommandLine args(argc, argv); args.Next();) {
    const std::string arg = args.arg();
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return kExitOk;
    } else if (arg == "--mesh")
      mesh_path = args.Value();
    else if (arg == "--center")
      center = args.IntValue(0);
    else if (arg == "--radius")
      radius = args.NumberValue();
    else if (arg == "--relative-radius")
      relative = true;
    else if (arg == "--output")
      output = args.Value();
    else if (arg == "--index-output")
      index_output = args.Value();
    else if (arg == "--map")
      map_path = args.Value();
    else if (arg == "--map-output")
      map_output = args.Value();
    else if (arg == "--map-target")
      map_target = args.Value();
    else if (arg == "--rotate")
      rotate = args.Value();
    else
      throw InputError("unknown argument '" + arg + "' (see extract-part --help)");
  }
  if (mesh_path.empty() || output.empty() || center < 0 || !(radius > 0))
    throw InputError(
        "--mesh, --output, --center and a positive --radius are required (see --help)");
  if (map_path.empty() != map_output.empty() || map_path.empty() != map_target.empty())
    throw InputError("--map, --map-target and --map-output go together");

  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  if (!rotate.empty()) {
    const size_t colon = rotate.find(':');
    const std::string axis = rotate.substr(0, colon);
    if (colon == std::string::npos || (axis != "x" && axis != "y" && axis != "z"))
      throw InputError("--rotate expects AXIS:DEG with AXIS x, y or z, got '" + rotate + "'");
    const double degrees = ParseNumber(rotate.substr(colon + 1), "--rotate");
    const Eigen::Vector3d direction = axis == "x"   ? Eigen::Vector3d::UnitX()
                                      : axis == "y" ? Eigen::Vector3d::UnitY()
                                                    : Eigen::Vector3d::UnitZ();
    rotation = Eigen::AngleAxisd(degrees * M_PI / 180.0, direction).toRotationMatrix();
  }

  const TriangleMesh mesh = LoadMesh(mesh_path).mesh;
  if (center >= mesh.num_vertices())
    throw InputError(mesh_path + ": --center " + std::to_string(center) +
                     " is not a vertex (the mesh has " + std::to_string(mesh.num_vertices()) + ")");
  if (relative) radius *= std::sqrt(mesh.total_area());
  const std::vector<char> selected = FacesWithinRadius(mesh, center, radius);
  if (std::find(selected.begin(), selected.end(), 1) == selected.end())
    throw InputError(mesh_path + ": no face has its three vertices within " +
                     std::to_string(radius) + " of vertex " + std::to_string(center) +
                     " (along edges); use a larger --radius");
  const Submesh part = ExtractSubmesh(mesh, selected);
  // Rotated about its centroid on request; otherwise the positions stay bit-identical.
  const Eigen::RowVector3d centroid = part.mesh.V().colwise().mean();
  const Vertices V =
      rotate.empty()
          ? part.mesh.V()
          : Vertices(((part.mesh.V().rowwise() - centroid) * rotation.transpose()).rowwise() +
                     centroid);

  SurfaceMap restricted;
  TriangleMesh target;
  if (!map_path.empty()) {
    target = LoadMesh(map_target).mesh;
    restricted = RestrictMap(
        ReadSurfaceMap(map_path, mesh.num_vertices(), target.num_vertices(), target.num_faces()),
        part);
  }
  WriteMesh(output, V, part.mesh.F());
  if (!index_output.empty())
    WriteVertexMap(index_output, Eigen::Map<const Eigen::VectorXi>(
                                     part.original_vertex.data(),
                                     static_cast<Eigen::Index>(part.original_vertex.size())));
  if (!map_path.empty())
    WriteSurfaceMap(map_output, restricted, target.num_vertices(), target.num_faces());
  std::printf("%s: %d of %d vertices, %d faces, %zu boundary loop(s), area %.4g of %.4g\n",
              output.c_str(), part.mesh.num_vertices(), mesh.num_vertices(), part.mesh.num_faces(),
              part.mesh.boundary_loops().size(), part.mesh.total_area(), mesh.total_area());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const libmatch::InputError& e) {
    std::fprintf(stderr, "extract-part: error: %s\n", e.what());
    return libmatch::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "extract-part: error: %s\n", e.what());
    return libmatch::kExitBadInput;
  }
}

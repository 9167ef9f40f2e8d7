// transfer-mesh: carries a polygon mesh lying on the source (triangles, quads, mixed) through maps
// onto targets, keeping its faces (libmatch/transfer/mesh_transfer.h).
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/transfer/mesh_transfer.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"

namespace {

constexpr int kMaxThreads = 1024;

const char* kUsage =
    "usage: transfer-mesh --source S --mesh M --target T --map P --output OUT\n"
    "       transfer-mesh --source S --mesh M --target T1 --map P1 [--target T2 --map P2 ...]\n"
    "                     --output-dir DIR\n"
    "  M: a polygon mesh (OBJ, OFF, PLY; triangles, quads or mixed) whose vertices lie on S (they\n"
    "  are snapped to their closest points). Each vertex is carried through the map P (S -> T: a\n"
    "  libmatch surface map or a 0-based vertex map, e.g. a match's map.txt) onto T; the faces "
    "are\n"
    "  kept. OUT: .obj or .off. With several targets (one source, a collection: consistent\n"
    "  remeshing), DIR/<target name>.obj per target. [--threads N]\n"
    "Exit code: 0 ok, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  try {
    std::string source_path, mesh_path, output, output_dir;
    std::vector<std::string> targets, maps;
    int threads = 0;
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        std::fputs(kUsage, stdout);
        return kExitOk;
      } else if (arg == "--source")
        source_path = args.Value();
      else if (arg == "--mesh")
        mesh_path = args.Value();
      else if (arg == "--target")
        targets.push_back(args.Value());
      else if (arg == "--map")
        maps.push_back(args.Value());
      else if (arg == "--output")
        output = args.Value();
      else if (arg == "--output-dir")
        output_dir = args.Value();
      else if (arg == "--threads")
        threads = args.IntValue(0, kMaxThreads);
      else
        throw InputError("unknown option " + arg);
    }
    if (source_path.empty() || mesh_path.empty() || targets.empty())
      throw InputError("--source, --mesh and at least one --target with its --map are required");
    if (targets.size() != maps.size())
      throw InputError(std::to_string(targets.size()) + " --target but " +
                       std::to_string(maps.size()) + " --map");
    if (output.empty() == output_dir.empty())
      throw InputError("give either --output or --output-dir");
    if (!output.empty() && targets.size() > 1)
      throw InputError("several targets need --output-dir");

    const TriangleMesh source = LoadMesh(source_path).mesh;
    const PolygonMeshData mesh = ReadPolygonMesh(mesh_path);
    const MeshTransfer transfer(source, mesh.V, threads);
    std::printf(
        "mesh %s: %d vertices, %zu faces; largest distance to the source %.3g (%.3g of its "
        "diagonal)\n",
        mesh_path.c_str(), static_cast<int>(mesh.V.rows()), mesh.faces.size(),
        transfer.max_snap_distance(),
        transfer.max_snap_distance() / source.bounding_box_diagonal());

    // Read and carry everything first, then write: a bad target writes nothing.
    std::vector<std::pair<std::string, Vertices>> results;
    std::set<std::string> names;
    for (size_t t = 0; t < targets.size(); ++t) {
      const TriangleMesh target = LoadMesh(targets[t]).mesh;
      const SurfaceMap P =
          ReadAnyMap(maps[t], source.num_vertices(), target.num_vertices(), target.F());
      const std::string path =
          !output.empty()
              ? output
              : output_dir + "/" + std::filesystem::path(targets[t]).stem().string() + ".obj";
      if (!names.insert(path).second)
        throw InputError("two targets would both be written to " + path);
      results.emplace_back(path, transfer.Carry(P, target));
    }
    if (!output_dir.empty()) std::filesystem::create_directories(output_dir);
    for (const auto& [path, V] : results) {
      WritePolygonMesh(path, V, mesh.faces);
      std::printf("wrote %s\n", path.c_str());
    }
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "transfer-mesh: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "transfer-mesh: %s\n", e.what());
    return kExitBadInput;
  }
}

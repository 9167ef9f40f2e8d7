// subdivide INPUT OUTPUT [--times N]
// Midpoint-subdivides a mesh N times (default 1; libmatch/mesh/subdivision.h): the surface is the
// same and the original vertices keep their ids, so vertex-id ground truth (.vts) stays valid.
#include <cstdio>
#include <string>

#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/mesh/subdivision.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"

int main(int argc, char** argv) {
  using namespace libmatch;
  std::string input, output;
  int times = 1;
  try {
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string a = args.arg();
      if (a == "--help" || a == "-h") {
        std::printf(
            "usage: subdivide INPUT OUTPUT [--times N]\n"
            "Midpoint (1-to-4) subdivision, N times (default 1): the original vertices keep their\n"
            "ids, each pass adds one vertex per edge and splits each face into four.\n");
        return kExitOk;
      }
      if (a == "--times") {
        times = args.IntValue(0, 6);
      } else if (input.empty()) {
        input = a;
      } else if (output.empty()) {
        output = a;
      } else {
        throw InputError("unexpected argument " + a);
      }
    }
    if (output.empty()) throw InputError("needs INPUT and OUTPUT (see --help)");
    TriangleMesh mesh = LoadMesh(input).mesh;
    for (int k = 0; k < times; ++k) mesh = MidpointSubdivide(mesh);
    WriteMesh(output, mesh.V(), mesh.F());
    std::printf("%s: %d vertices, %d faces\n", output.c_str(), mesh.num_vertices(),
                mesh.num_faces());
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "subdivide: error: %s\n", e.what());
    return kExitBadInput;
  }
}

// make-example [--base spot.obj] [--output DIR] [--edge L] [--source-edge L]
// Regenerates the bundled example pair: the base mesh, deformed by ExampleDeformation
// (libmatch/synthetic/deformed_pair.h) and remeshed isotropically, with its exact ground truth.
#include <cstdio>
#include <string>

#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/synthetic/deformed_pair.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"

int main(int argc, char** argv) {
  using namespace libmatch;
  std::string base = "data/example/spot.obj", out = "data/example";
  double edge = 0.0, source_edge = 0.0;
  try {
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string a = args.arg();
      if (a == "--help" || a == "-h") {
        std::printf(
            "usage: make-example [--base MESH] [--output DIR] [--edge L] [--source-edge L]\n"
            "Writes DIR/spot_deformed.obj (the deformed, remeshed base), DIR/ground_truth.txt\n"
            "(source -> target map) and DIR/ground_truth_reverse.txt. --edge: target edge length\n"
            "(default: 1.15 x the base's mean edge length after deformation). --source-edge: also\n"
            "remesh the source to this edge length, written as DIR/spot_remeshed.obj (the maps\n"
            "then start there; e.g. large pairs for benchmarks).\n");
        return kExitOk;
      }
      if (a == "--base")
        base = args.Value();
      else if (a == "--output")
        out = args.Value();
      else if (a == "--edge")
        edge = args.NumberValue(0);
      else if (a == "--source-edge")
        source_edge = args.NumberValue(0);
      else
        throw InputError("unknown argument " + a);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "make-example: %s\n", e.what());
    return kExitBadInput;
  }
  try {
    const TriangleMesh mesh = LoadMesh(base).mesh;
    if (edge <= 0) {
      const TriangleMesh deformed = mesh.WithVertices(ExampleDeformation(mesh.V()));
      double sum = 0;
      for (int e = 0; e < deformed.num_edges(); ++e)
        sum += (deformed.V().row(deformed.edges()(e, 0)) - deformed.V().row(deformed.edges()(e, 1)))
                   .norm();
      edge = 1.15 * sum / deformed.num_edges();
    }
    const SyntheticPair pair =
        MakeDeformedRemeshedPair(mesh, ExampleDeformation, source_edge, edge, 0);
    if (source_edge > 0) WriteMesh(out + "/spot_remeshed.obj", pair.source.V(), pair.source.F());
    WriteMesh(out + "/spot_deformed.obj", pair.target.V(), pair.target.F());
    WriteSurfaceMap(out + "/ground_truth.txt", pair.ground_truth, pair.target.num_vertices(),
                    pair.target.num_faces());
    WriteSurfaceMap(out + "/ground_truth_reverse.txt", pair.ground_truth_reverse,
                    pair.source.num_vertices(), pair.source.num_faces());
    std::printf(
        "target: %d vertices, %d faces (edge %.4f); wrote "
        "%s/{spot_deformed.obj,ground_truth*.txt}\n",
        pair.target.num_vertices(), pair.target.num_faces(), edge, out.c_str());
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "make-example: error: %s\n", e.what());
    return kExitBadInput;
  }
}

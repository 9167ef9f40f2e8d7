// shell-energy REST DEFORMED [options]: the discrete-shell energies of a deformation (paper eq. 2,
// 7, 8, 9) between two meshes that share connectivity, one `name value` line per quantity.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"

namespace {

const char* kUsage =
    "usage: shell-energy REST DEFORMED [--mu M] [--lambda L] [--epsilon E] [--alpha A] [--eta H]\n"
    "                    [--unit-area]\n"
    "Evaluates the discrete-shell deformation energy of DEFORMED relative to REST (same faces, in\n"
    "the same order) and prints, with round-trip precision:\n"
    "  W_mem      nonlinear membrane energy, sum of rest area x W(G) (paper eq. 7)\n"
    "  W_bnd_cos  cosine bending energy (eq. 9) over admissible interior edges\n"
    "  W_bnd_ds   Discrete Shells bending energy (eq. 8), same edges\n"
    "  W_def      alpha W_mem + eta W_bnd_cos (eq. 2)\n"
    "  admissible_edges / interior_edges\n"
    "Options (defaults): --mu 1 --lambda 1 --epsilon 1e-4 (log extension threshold on det G)\n"
    "  --alpha 20 --eta 0.01. The meshes are evaluated as given; --unit-area first scales each to\n"
    "  unit total area about its area-weighted centroid.\n"
    "Exit code 0, or 2 on bad input (unreadable or invalid mesh, different connectivity, bad "
    "option).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  try {
    ElasticParams params;
    bool unit_area = false;
    std::vector<std::string> files;
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        std::fputs(kUsage, stdout);
        return kExitOk;
      } else if (arg == "--mu") {
        params.mu = args.NumberValue();
      } else if (arg == "--lambda") {
        params.lambda = args.NumberValue();
      } else if (arg == "--epsilon") {
        params.epsilon = args.NumberValue();
      } else if (arg == "--alpha") {
        params.alpha = args.NumberValue();
      } else if (arg == "--eta") {
        params.eta = args.NumberValue();
      } else if (arg == "--unit-area") {
        unit_area = true;
      } else if (!arg.empty() && arg[0] == '-') {
        throw InputError("unknown option " + arg);
      } else {
        files.push_back(arg);
      }
    }
    if (files.size() != 2) {
      std::fputs(kUsage, stderr);
      return kExitBadInput;
    }
    params.Check();
    const TriangleMesh rest = LoadMesh(files[0]).mesh;
    // The deformed shape may have collapsed triangles; only its connectivity must match.
    const MeshData deformed = ReadMesh(files[1]);
    if (deformed.V.rows() != rest.num_vertices() || deformed.F.rows() != rest.num_faces() ||
        deformed.F != rest.F())
      throw InputError(files[1] + ": connectivity differs from " + files[0] + " (" +
                       std::to_string(deformed.V.rows()) + " vertices, " +
                       std::to_string(deformed.F.rows()) + " faces vs " +
                       std::to_string(rest.num_vertices()) + ", " +
                       std::to_string(rest.num_faces()) + "; faces must be listed identically)");
    TriangleMesh X = rest;
    Vertices Y = deformed.V;
    if (unit_area) {
      X = TriangleMesh(UnitAreaSimilarity(rest).Apply(rest.V()), rest.F());
      Y = UnitAreaSimilarity(TriangleMesh(deformed.V, deformed.F)).Apply(deformed.V);
    }
    ElasticParams shells = params;
    shells.bending = BendingModel::kDiscreteShells;
    params.bending = BendingModel::kCosine;
    const DeformationEnergies cosine = DeformationEnergy(X, Y, params);
    const DeformationEnergies ds = DeformationEnergy(X, Y, shells);
    std::printf("W_mem %.17g\n", cosine.membrane);
    std::printf("W_bnd_cos %.17g\n", cosine.bending);
    std::printf("W_bnd_ds %.17g\n", ds.bending);
    std::printf("W_def %.17g\n", cosine.total);
    std::printf("admissible_edges %d\n", cosine.admissible_edges);
    std::printf("interior_edges %zu\n", X.hinges().size());
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "shell-energy: %s\n", e.what());
    return kExitBadInput;
  }
}

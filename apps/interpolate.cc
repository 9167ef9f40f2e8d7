// interpolate: the time-discrete geodesic in shell space between two shells with one connectivity
// (libmatch/shell_space/geodesic_path.h), written as OBJ frames, a PNG filmstrip and energies.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/shell_space/geodesic_path.h"
#include "libmatch/util/atomic_file.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/json_writer.h"
#include "libmatch/visual/filmstrip.h"

namespace {

constexpr int kMaxThreads = 1024;
constexpr int kMaxPaneSide = 8192;

const char* kUsage =
    "usage: interpolate --source S --deformed D --output DIR [--frames K] [--alpha A] [--eta E]\n"
    "                   [--bending cosine|discrete_shells] [--mu M] [--lambda L]\n"
    "                   [--max-iterations N] [--cg N] [--threads N] [--pane-size PX] "
    "[--no-unit-area]\n"
    "  S and D share connectivity (D: e.g. a match's deformed_source.obj or remeshed_target.obj).\n"
    "  Computes S = S_0, S_1, ..., S_{K+1} = D minimising (K+1) sum_k W_def(S_k, S_{k+1}),\n"
    "  W_def = alpha W_mem + eta W_bnd (the matcher's thin-shell energy), from the linear blend,\n"
    "  at unit area of S unless --no-unit-area (defaults: K = 6, alpha = 20, eta = 0.01, cosine).\n"
    "  Writes DIR/frame_000.obj ... frame_{K+1}.obj, DIR/filmstrip.png and DIR/energies.json\n"
    "  (path energy of the result and of the linear blend). --cg N: inexact LM steps with N\n"
    "  conjugate-gradient iterations instead of sparse Cholesky (faster on large meshes).\n"
    "Exit code: 0 ok, 2 bad input, 3 the optimisation failed.\n";

std::string FramePath(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%03d.obj", k);
  return dir + name;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  try {
    std::string source_path, deformed_path, output;
    std::string bending = "cosine";
    ShellPathOptions options;
    options.threads = 0;
    int pane_size = 256;
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        std::fputs(kUsage, stdout);
        return kExitOk;
      } else if (arg == "--source")
        source_path = args.Value();
      else if (arg == "--deformed")
        deformed_path = args.Value();
      else if (arg == "--output")
        output = args.Value();
      else if (arg == "--frames")
        options.interior_frames = args.IntValue(1, 998);
      else if (arg == "--alpha")
        options.elastic.alpha = args.NumberValue(0);
      else if (arg == "--eta")
        options.elastic.eta = args.NumberValue(0);
      else if (arg == "--mu")
        options.elastic.mu = args.NumberValue(0);
      else if (arg == "--lambda")
        options.elastic.lambda = args.NumberValue(0);
      else if (arg == "--bending")
        bending = args.Value();
      else if (arg == "--max-iterations")
        options.max_iterations = args.IntValue(0);
      else if (arg == "--threads")
        options.threads = args.IntValue(0, kMaxThreads);
      else if (arg == "--cg")
        options.max_linear_iterations = args.IntValue(0);
      else if (arg == "--pane-size")
        pane_size = args.IntValue(16, kMaxPaneSide);
      else if (arg == "--no-unit-area")
        options.unit_area = false;
      else
        throw InputError("unknown option " + arg);
    }
    if (source_path.empty() || deformed_path.empty() || output.empty())
      throw InputError("--source, --deformed and --output are required");
    if (bending == "discrete_shells")
      options.elastic.bending = BendingModel::kDiscreteShells;
    else if (bending != "cosine")
      throw InputError("--bending must be cosine or discrete_shells, not " + bending);

    const TriangleMesh source = LoadMesh(source_path).mesh;
    const TriangleMesh deformed = LoadMesh(deformed_path).mesh;
    if (deformed.num_vertices() != source.num_vertices() || deformed.F() != source.F())
      throw InputError(deformed_path + ": not the connectivity of " + source_path + " (" +
                       std::to_string(deformed.num_vertices()) + " vertices, " +
                       std::to_string(deformed.num_faces()) + " faces; the source has " +
                       std::to_string(source.num_vertices()) + " and " +
                       std::to_string(source.num_faces()) + ", or the faces differ)");

    const ShellPath path = ComputeShellGeodesic(source, deformed.V(), options);

    const int count = static_cast<int>(path.frames.size());
    FilmstripOptions film;
    film.view.width = film.view.height = pane_size;
    for (int k = 0; k < count; ++k) {
      char caption[32];
      std::snprintf(caption, sizeof caption, "t = %.2f", static_cast<double>(k) / (count - 1));
      film.captions.push_back(caption);
    }
    const Image strip = RenderFilmstrip(path.frames, source.F(), film);

    std::filesystem::create_directories(output);
    for (int k = 0; k < count; ++k) WriteMesh(FramePath(output, k), path.frames[k], source.F());
    WritePng(output + "/filmstrip.png", strip);
    JsonWriter j;
    j.BeginObject()
        .Field("source", source_path)
        .Field("deformed", deformed_path)
        .Field("interior_frames", options.interior_frames)
        .Field("alpha", options.elastic.alpha)
        .Field("eta", options.elastic.eta)
        .Field("bending", bending)
        .Field("unit_area", options.unit_area)
        .Field("path_energy", path.energy)
        .Field("linear_blend_energy", path.linear_blend_energy)
        .Field("iterations", path.iterations)
        .Field("converged", path.converged)
        .Field("solver_message", path.solver_message)
        .EndObject();
    WriteFileAtomically(output + "/energies.json",
                        [&](std::ostream& out) { out << j.str() << "\n"; });
    std::printf("frames %d (frame_000.obj ... frame_%03d.obj) in %s\n", count, count - 1,
                output.c_str());
    std::printf("path_energy %.10g\nlinear_blend_energy %.10g\nratio %.4g\n", path.energy,
                path.linear_blend_energy, path.energy / path.linear_blend_energy);
    std::printf("iterations %d converged %s\n", path.iterations, path.converged ? "yes" : "no");
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "interpolate: %s\n", e.what());
    return kExitBadInput;
  } catch (const SolveError& e) {
    std::fprintf(stderr, "interpolate: %s\n", e.what());
    return kExitSolveFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "interpolate: %s\n", e.what());
    return kExitBadInput;
  }
}

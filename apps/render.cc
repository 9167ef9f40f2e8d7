// render: headless pictures of a mesh or of a map, straight to PNG (no display needed).
//   render --mesh M --output OUT.png [--color grey|normals|texture]
//   render --source S --target T --map P [--initial-map P0] --output OUT.png [--style
//   texture|normals]
// Common: [--width W] [--height H] [--azimuth DEG] [--elevation DEG]
#include <cstdio>
#include <optional>
#include <string>

#include "libmatch/eval/curvature.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/atomic_file.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/normal_transfer.h"
#include "libmatch/visual/panel.h"
#include "libmatch/visual/texture.h"
#include "libmatch/visual/view.h"

namespace {

// Limits of the options: a pane of 8192² pixels is 256 MB of colour and depth; angles in degrees.
constexpr int kMaxPaneSide = 8192;
constexpr double kMaxAngle = 3600;

const char* kUsage =
    "usage: render --mesh M --output OUT.png [--color grey|normals|texture]\n"
    "       render --source S --target T --map P [--initial-map P0] --output OUT.png\n"
    "              [--style texture|normals]\n"
    "  common: [--width W] [--height H] (per pane, 1 to 8192, default 512) [--azimuth DEG] "
    "[--elevation DEG]\n"
    "  The view is chosen automatically (principal axis with the largest silhouette, one view for\n"
    "  source and target) unless --azimuth or --elevation fixes the camera.\n"
    "  The second form draws the panel 'target | initial map | result': the target with its\n"
    "  planar-projection texture (or normal colours) and the source coloured through each map.\n"
    "  Maps: a libmatch surface map file or a 0-based vertex map (one target vertex per line).\n"
    "Exit code: 0 ok, 2 bad input.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  std::string mesh_path, source_path, target_path, map_path, initial_path, output;
  std::string color = "grey", style = "texture";
  RenderView view;
  bool fixed_view = false;
  try {
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        std::fputs(kUsage, stdout);
        return kExitOk;
      } else if (arg == "--mesh")
        mesh_path = args.Value();
      else if (arg == "--source")
        source_path = args.Value();
      else if (arg == "--target")
        target_path = args.Value();
      else if (arg == "--map")
        map_path = args.Value();
      else if (arg == "--initial-map")
        initial_path = args.Value();
      else if (arg == "--output")
        output = args.Value();
      else if (arg == "--color")
        color = args.Value();
      else if (arg == "--style")
        style = args.Value();
      else if (arg == "--width")
        view.width = args.IntValue(1, kMaxPaneSide);
      else if (arg == "--height")
        view.height = args.IntValue(1, kMaxPaneSide);
      else if (arg == "--azimuth")
        view.azimuth_deg = args.NumberValue(-kMaxAngle, kMaxAngle), fixed_view = true;
      else if (arg == "--elevation")
        view.elevation_deg = args.NumberValue(-kMaxAngle, kMaxAngle), fixed_view = true;
      else
        throw InputError("unknown option " + arg);
    }
    if (output.empty()) throw InputError("--output is required");
    CheckWritable(output);
    if (!mesh_path.empty()) {
      const TriangleMesh mesh = LoadMesh(mesh_path).mesh;
      if (!fixed_view) view = AutomaticView({&mesh}, view);
      SurfaceColors colors;
      Image texture;
      if (color == "normals") {
        colors.vertex_colors = NormalColors(VertexNormals(mesh.V(), mesh.F()));
      } else if (color == "texture") {
        texture = MakeCheckerTexture(1024, DefaultCheckerCells(mesh.num_vertices()));
        colors.texture = &texture;
        PlanarProjection projection;
        if (!fixed_view) {  // the texture faces the camera
          projection.normal = view.direction;
          projection.up = view.up;
        }
        colors.uv = PlanarProjectionUV(mesh.V(), projection);
      } else if (color != "grey") {
        throw InputError("--color must be grey, normals or texture, not " + color);
      }
      WritePng(output, RenderMesh(mesh.V(), mesh.F(), colors, view));
    } else {
      if (source_path.empty() || target_path.empty() || map_path.empty())
        throw InputError("give --mesh, or --source, --target and --map");
      const TriangleMesh source = LoadMesh(source_path).mesh;
      const TriangleMesh target = LoadMesh(target_path).mesh;
      const SurfaceMap result =
          ReadAnyMap(map_path, source.num_vertices(), target.num_vertices(), target.F());
      std::optional<SurfaceMap> initial;
      if (!initial_path.empty())
        initial =
            ReadAnyMap(initial_path, source.num_vertices(), target.num_vertices(), target.F());
      PanelOptions options;
      options.view = view;
      options.automatic_view = !fixed_view;
      if (style == "normals")
        options.style = PanelStyle::kNormals;
      else if (style != "texture")
        throw InputError("--style must be texture or normals, not " + style);
      options.captions = {"target"};
      if (initial) options.captions.push_back("initial map");
      options.captions.push_back(initial ? "result" : "source through the map");
      WritePanel(output, source, target, initial ? &*initial : nullptr, result, options);
    }
    std::printf("wrote %s\n", output.c_str());
    return kExitOk;
  } catch (const InputError& error) {
    std::fprintf(stderr, "render: %s\n", error.what());
    return kExitBadInput;
  } catch (const std::exception& error) {  // e.g. out of memory: still a message and an exit code
    std::fprintf(stderr, "render: error: %s\n", error.what());
    return kExitBadInput;
  }
}

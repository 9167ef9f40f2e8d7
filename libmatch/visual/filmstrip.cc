#include "libmatch/visual/filmstrip.h"

#include "libmatch/util/error.h"
#include "libmatch/visual/panel.h"
#include "libmatch/visual/planar_uv.h"
#include "libmatch/visual/texture.h"
#include "libmatch/visual/view.h"

namespace libmatch {

Image RenderFilmstrip(const std::vector<Vertices>& frames, const Faces& F,
                      const FilmstripOptions& options) {
  if (frames.empty()) throw InputError("filmstrip: no frames");
  std::vector<TriangleMesh> meshes;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (frames[k].rows() != frames[0].rows())
      throw InputError("filmstrip: frame " + std::to_string(k) + " has " +
                       std::to_string(frames[k].rows()) + " vertices, frame 0 has " +
                       std::to_string(frames[0].rows()));
    meshes.emplace_back(frames[k], F);
  }
  std::vector<const TriangleMesh*> shapes;
  for (const TriangleMesh& m : meshes) shapes.push_back(&m);
  RenderView view = AutomaticView(shapes, options.view);
  view.frame_points.resize(0, 3);
  for (const Vertices& X : frames) {  // one framing for all: the union of the frames
    view.frame_points.conservativeResize(view.frame_points.rows() + X.rows(), 3);
    view.frame_points.bottomRows(X.rows()) = X;
  }
  const Image texture =
      MakeCheckerTexture(1024, DefaultCheckerCells(static_cast<int>(frames[0].rows())));
  SurfaceColors colors;
  colors.texture = &texture;
  PlanarProjection facing;  // the texture faces the camera
  facing.normal = view.direction;
  facing.up = view.up;
  colors.uv = PlanarProjectionUV(frames[0], facing);
  std::vector<Image> panes;
  for (const Vertices& X : frames) panes.push_back(RenderMesh(X, F, colors, view));
  return ComposeCaptioned(panes, options.captions, options.caption_scale, view.background);
}

}  // namespace libmatch

#include "libmatch/visual/panel.h"

#include <algorithm>

#include "libmatch/eval/curvature.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/normal_transfer.h"
#include "libmatch/visual/text.h"
#include "libmatch/visual/texture.h"
#include "libmatch/visual/texture_transfer.h"
#include "libmatch/visual/view.h"

namespace libmatch {

Image ComposeSideBySide(const std::vector<Image>& images, int gap,
                        std::array<std::uint8_t, 3> background) {
  if (images.empty()) throw InputError("panel: no images to compose");
  int width = gap * (static_cast<int>(images.size()) - 1), height = 0;
  for (const Image& im : images) width += im.width, height = std::max(height, im.height);
  Image panel(width, height, background[0], background[1], background[2]);
  int x0 = 0;
  for (const Image& im : images) {
    const int y0 = (height - im.height) / 2;
    for (int y = 0; y < im.height; ++y)
      std::copy(im.at(0, y), im.at(0, y) + 3 * im.width, panel.at(x0, y0 + y));
    x0 += im.width + gap;
  }
  return panel;
}

Image ComposeCaptioned(const std::vector<Image>& panes, const std::vector<std::string>& captions,
                       int caption_scale, std::array<std::uint8_t, 3> background) {
  const int gap = 8;
  const Image row = ComposeSideBySide(panes, gap, background);
  if (captions.empty()) return row;
  if (captions.size() != panes.size())
    throw InputError("panel: " + std::to_string(captions.size()) + " captions for " +
                     std::to_string(panes.size()) + " panes");
  int text_height = 0;
  for (const std::string& c : captions)
    text_height = std::max(text_height, TextSize(c, caption_scale)[1]);
  const int margin = 4 * caption_scale, band = text_height + 2 * margin;
  Image panel(row.width, row.height + band, background[0], background[1], background[2]);
  std::copy(row.rgb.begin(), row.rgb.end(), panel.at(0, band));
  int x0 = 0;
  for (size_t i = 0; i < panes.size(); ++i) {
    const int text_width = TextSize(captions[i], caption_scale)[0];
    DrawText(&panel, x0 + std::max(0, (panes[i].width - text_width) / 2), margin, captions[i],
             caption_scale);
    x0 += panes[i].width + gap;
  }
  return panel;
}

Image RenderMapPanel(const TriangleMesh& source, const TriangleMesh& target,
                     const SurfaceMap* initial, const SurfaceMap& result,
                     const PanelOptions& options) {
  std::vector<const SurfaceMap*> maps;
  if (initial) maps.push_back(initial);
  maps.push_back(&result);
  for (const SurfaceMap* P : maps)
    if (P->size() != source.num_vertices())
      throw InputError("panel: a map has " + std::to_string(P->size()) +
                       " rows but the source has " + std::to_string(source.num_vertices()) +
                       " vertices");
  const RenderView view =
      options.automatic_view ? AutomaticView({&target, &source}, options.view) : options.view;
  std::vector<Image> panes;
  if (options.style == PanelStyle::kTexture) {
    const Image texture =
        MakeCheckerTexture(options.texture_size, options.texture_cells > 0
                                                     ? options.texture_cells
                                                     : DefaultCheckerCells(target.num_vertices()));
    PlanarProjection projection = options.projection;
    if (options.automatic_view && projection.drop_axis < 0 &&
        projection.normal.squaredNorm() == 0.0) {
      projection.normal = view.direction;  // the texture faces the camera
      projection.up = view.up;
    }
    const Eigen::MatrixX2d uv = PlanarProjectionUV(target.V(), projection);
    SurfaceColors colors;
    colors.texture = &texture;
    colors.uv = uv;
    panes.push_back(RenderMesh(target.V(), target.F(), colors, view));
    for (const SurfaceMap* P : maps) {
      colors.uv = TransferUV(*P, uv, target.F());
      panes.push_back(RenderMesh(source.V(), source.F(), colors, view));
    }
  } else {
    SurfaceColors colors;
    colors.vertex_colors = NormalColors(VertexNormals(target.V(), target.F()));
    panes.push_back(RenderMesh(target.V(), target.F(), colors, view));
    for (const SurfaceMap* P : maps) {
      colors.vertex_colors = TransferNormalColors(*P, target);
      panes.push_back(RenderMesh(source.V(), source.F(), colors, view));
    }
  }
  return ComposeCaptioned(panes, options.captions, options.caption_scale, options.view.background);
}

void WritePanel(const std::string& png_path, const TriangleMesh& source, const TriangleMesh& target,
                const SurfaceMap* initial, const SurfaceMap& result, const PanelOptions& options) {
  WritePng(png_path, RenderMapPanel(source, target, initial, result, options));
}

}  // namespace libmatch

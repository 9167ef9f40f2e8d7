// Side-by-side pictures of a map, like the paper's Fig. 1 and 12: "target | initial map | result".
// The target is drawn with its own planar-projection texture (or its normal colours), the source
// with the same texture (colours) carried through each map, all from the same view direction and
// each framed on its own bounding box.
#pragma once

#include <string>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/image.h"
#include "libmatch/visual/planar_uv.h"
#include "libmatch/visual/raster.h"

namespace libmatch {

// Images placed left to right with `gap` background pixels between them (heights may differ;
// shorter ones are centred vertically).
Image ComposeSideBySide(const std::vector<Image>& images, int gap = 8,
                        std::array<std::uint8_t, 3> background = {255, 255, 255});

// Panes side by side (gap 8) under a band with one caption per pane, centred above it (no band
// when `captions` is empty; otherwise one caption per pane, printable ASCII).
Image ComposeCaptioned(const std::vector<Image>& panes, const std::vector<std::string>& captions,
                       int caption_scale = 2,
                       std::array<std::uint8_t, 3> background = {255, 255, 255});

enum class PanelStyle { kTexture, kNormals };

struct PanelOptions {
  RenderView view;  // size of each pane, view direction, background
  // Choose the view direction from the target and source together (AutomaticView, view.h),
  // keeping view's size and background; false: view's direction / azimuth and elevation as given.
  bool automatic_view = true;
  PanelStyle style = PanelStyle::kTexture;
  PlanarProjection projection;  // target UVs for kTexture (PCA default: with automatic_view,
                                // the plane facing the camera instead)
  int texture_size = 1024;
  int texture_cells = 0;  // checker cells; 0: DefaultCheckerCells(target vertices)
  // One caption per pane, left to right (e.g. "target", "initial: error 0.031"), drawn in a band
  // above the panes; empty: no band. Printable ASCII.
  std::vector<std::string> captions;
  int caption_scale = 2;  // font pixels per image pixel
};

// Panes: target, then the source through `initial` (skipped when nullptr), then through `result`.
// Maps: #V rows (source vertices) on the target.
Image RenderMapPanel(const TriangleMesh& source, const TriangleMesh& target,
                     const SurfaceMap* initial, const SurfaceMap& result,
                     const PanelOptions& options = {});

// RenderMapPanel written as PNG (atomically). This is what `match` calls at the end of a run.
void WritePanel(const std::string& png_path, const TriangleMesh& source, const TriangleMesh& target,
                const SurfaceMap* initial, const SurfaceMap& result,
                const PanelOptions& options = {});

}  // namespace libmatch

#include "libmatch/visual/text.h"

#include <gtest/gtest.h>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/panel.h"

namespace libmatch {
namespace {

bool IsBackground(const Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

TEST(Text, SizeGrowsWithLengthAndScale) {
  EXPECT_EQ(TextSize("")[0], 0);
  const auto one = TextSize("result", 1), two = TextSize("result", 2);
  EXPECT_GT(one[0], 0);
  EXPECT_GT(one[1], 0);
  EXPECT_EQ(two[0], 2 * one[0]);
  EXPECT_EQ(two[1], 2 * one[1]);
  EXPECT_GT(TextSize("result - mean error 0.0128", 2)[0], two[0]);
}

TEST(Text, InkStaysInsideItsBoxAndClipsAtTheBorder) {
  Image im(200, 60);
  const std::string text = "error 0.0128";
  const auto size = TextSize(text, 2);
  DrawText(&im, 10, 20, text, 2);
  int ink = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (!IsBackground(im, x, y)) {
        ++ink;
        EXPECT_GE(x, 10);
        EXPECT_LT(x, 10 + size[0]);
        EXPECT_GE(y, 20);
        EXPECT_LT(y, 20 + size[1]);
      }
  EXPECT_GT(ink, 50);
  Image small(8, 8);
  DrawText(&small, -20, -3, "clipped text", 3);  // must not write outside the image
  DrawText(&small, 2, 2, "\xe2\x86\x92", 1);     // non-ASCII is drawn as '?'
  int small_ink = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) small_ink += !IsBackground(small, x, y);
  EXPECT_GT(small_ink, 0);
}

TEST(Panel, CaptionsAddABandAboveThePanes) {
  const TriangleMesh sphere = MakeIcosphere(2, 1.0);
  const SurfaceMap identity = SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(sphere.num_vertices(), 0, sphere.num_vertices() - 1), sphere.F());
  PanelOptions options;
  options.view.width = options.view.height = 64;
  const Image plain = RenderMapPanel(sphere, sphere, nullptr, identity, options);
  options.captions = {"target", "result"};
  const Image captioned = RenderMapPanel(sphere, sphere, nullptr, identity, options);
  EXPECT_EQ(captioned.width, plain.width);
  EXPECT_GT(captioned.height, plain.height);
  const int band = captioned.height - plain.height;
  int ink = 0;
  for (int y = 0; y < band; ++y)
    for (int x = 0; x < captioned.width; ++x) ink += !IsBackground(captioned, x, y);
  EXPECT_GT(ink, 20);
  // Below the band, the panes are unchanged.
  for (int y = 0; y < plain.height; y += 7)
    for (int x = 0; x < plain.width; x += 7)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(captioned.at(x, y + band)[c], plain.at(x, y)[c]);
  options.captions = {"only one"};
  EXPECT_THROW(RenderMapPanel(sphere, sphere, nullptr, identity, options), InputError);
}

}  // namespace
}  // namespace libmatch

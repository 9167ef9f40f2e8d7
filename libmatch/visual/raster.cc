#include "libmatch/visual/raster.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "libmatch/eval/curvature.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/texture.h"

namespace libmatch {

void ViewFrame(const RenderView& view, Eigen::Vector3d* eye, Eigen::Vector3d* right,
               Eigen::Vector3d* up) {
  if (view.direction.squaredNorm() > 0.0) {
    *eye = view.direction.normalized();
  } else {
    const double az = view.azimuth_deg * M_PI / 180.0, el = view.elevation_deg * M_PI / 180.0;
    *eye = Eigen::Vector3d(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  }
  const Eigen::Vector3d hint =
      view.direction.squaredNorm() > 0.0 ? view.up : Eigen::Vector3d::UnitY();
  *right = hint.cross(*eye);
  if (right->norm() < 1e-9)  // looking along the up hint
    *right = std::abs(eye->x()) < 0.9 ? Eigen::Vector3d(Eigen::Vector3d::UnitX())
                                      : eye->unitOrthogonal();
  right->normalize();
  *up = eye->cross(*right);
}

Image RenderMesh(const Vertices& V, const Faces& F, const SurfaceColors& colors,
                 const RenderView& view) {
  if (view.width <= 0 || view.height <= 0 || view.supersample < 1 || view.supersample > 8)
    throw InputError("render: image size must be positive and supersample in [1, 8]");
  if (!V.allFinite() || !view.frame_points.allFinite() || !view.direction.allFinite() ||
      !view.up.allFinite())
    throw InputError("render: vertex positions or view vectors are not finite");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
    throw InputError("render: a face index is outside [0, " + std::to_string(V.rows()) + ")");
  const bool use_colors = colors.vertex_colors.rows() > 0;
  const bool use_texture = !use_colors && colors.texture != nullptr;
  if (use_colors && colors.vertex_colors.rows() != V.rows())
    throw InputError("render: " + std::to_string(colors.vertex_colors.rows()) + " colours for " +
                     std::to_string(V.rows()) + " vertices");
  if (use_texture && colors.uv.rows() != V.rows())
    throw InputError("render: " + std::to_string(colors.uv.rows()) + " UVs for " +
                     std::to_string(V.rows()) + " vertices");

  const int k = view.supersample;
  const int W = view.width * k, H = view.height * k;
  Eigen::Vector3d eye, right, up;
  ViewFrame(view, &eye, &right, &up);

  // Orthographic projection onto (right, up); the projected bounding box (of the mesh or of
  // view.frame_points) is centred and scaled to fill the image minus the margin.
  const auto project = [&](const Vertices& P) {
    Eigen::MatrixX3d S(P.rows(), 3);  // screen x (right), y (down), depth (larger = nearer)
    for (int i = 0; i < P.rows(); ++i) {
      const Eigen::Vector3d p = P.row(i).transpose();
      S(i, 0) = p.dot(right);
      S(i, 1) = -p.dot(up);
      S(i, 2) = p.dot(eye);
    }
    return S;
  };
  Eigen::MatrixX3d S = project(V);
  const Eigen::MatrixX3d framed = view.frame_points.rows() > 0 ? project(view.frame_points) : S;
  if (framed.rows() > 0) {
    const Eigen::RowVector3d lo = framed.colwise().minCoeff(), hi = framed.colwise().maxCoeff();
    const double extent_x = std::max(hi(0) - lo(0), 1e-300),
                 extent_y = std::max(hi(1) - lo(1), 1e-300);
    const double scale = (1.0 - 2.0 * view.margin) * std::min(W / extent_x, H / extent_y);
    S.col(0) = ((S.col(0).array() - 0.5 * (lo(0) + hi(0))) * scale + 0.5 * W).matrix();
    S.col(1) = ((S.col(1).array() - 0.5 * (lo(1) + hi(1))) * scale + 0.5 * H).matrix();
  }

  // Visibility pass: nearest face and its barycentrics per pixel.
  std::vector<double> depth(static_cast<size_t>(W) * H, -std::numeric_limits<double>::infinity());
  std::vector<int> face_at(static_cast<size_t>(W) * H, -1);
  std::vector<Eigen::Vector3d> bary_at(static_cast<size_t>(W) * H);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = S.row(F(f, 0)), b = S.row(F(f, 1)), c = S.row(F(f, 2));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (std::abs(area) < 1e-12) continue;  // edge-on or degenerate
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Edge functions divided by the signed area: barycentrics of either orientation.
        const double w0 = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double w1 = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.0 || w1 < 0.0 || w2 < 0.0) continue;
        const double z = w0 * a.z() + w1 * b.z() + w2 * c.z();
        const size_t pixel = static_cast<size_t>(y) * W + x;
        if (z > depth[pixel]) {
          depth[pixel] = z;
          face_at[pixel] = f;
          bary_at[pixel] = Eigen::Vector3d(w0, w1, w2);
        }
      }
  }

  // Shading pass.
  const Eigen::MatrixX3d N = VertexNormals(V, F);
  const Eigen::Vector3d light = (eye + 0.5 * up).normalized();
  std::vector<double> accum(3 * static_cast<size_t>(view.width) * view.height, 0.0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t pixel = static_cast<size_t>(y) * W + x;
      double rgb[3] = {view.background[0] / 255.0, view.background[1] / 255.0,
                       view.background[2] / 255.0};
      const int f = face_at[pixel];
      if (f >= 0) {
        const Eigen::Vector3d& w = bary_at[pixel];
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (int j = 0; j < 3; ++j) n += w(j) * N.row(F(f, j)).transpose();
        const double lambert = n.norm() > 0.0 ? std::abs(n.normalized().dot(light)) : 1.0;
        const double intensity = 0.4 + 0.6 * lambert;
        double base[3] = {0.8, 0.8, 0.8};
        if (use_colors) {
          for (int c = 0; c < 3; ++c)
            base[c] = w(0) * colors.vertex_colors(F(f, 0), c) +
                      w(1) * colors.vertex_colors(F(f, 1), c) +
                      w(2) * colors.vertex_colors(F(f, 2), c);
        } else if (use_texture) {
          const double u = w(0) * colors.uv(F(f, 0), 0) + w(1) * colors.uv(F(f, 1), 0) +
                           w(2) * colors.uv(F(f, 2), 0);
          const double v = w(0) * colors.uv(F(f, 0), 1) + w(1) * colors.uv(F(f, 1), 1) +
                           w(2) * colors.uv(F(f, 2), 1);
          SampleTexture(*colors.texture, u, v, base);
        }
        for (int c = 0; c < 3; ++c) rgb[c] = std::clamp(base[c] * intensity, 0.0, 1.0);
      }
      const size_t out = 3 * (static_cast<size_t>(y / k) * view.width + x / k);
      for (int c = 0; c < 3; ++c) accum[out + c] += rgb[c];
    }
  Image image(view.width, view.height);
  for (size_t i = 0; i < accum.size(); ++i)
    image.rgb[i] = static_cast<std::uint8_t>(std::lround(255.0 * accum[i] / (k * k)));
  return image;
}

}  // namespace libmatch

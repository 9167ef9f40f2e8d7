#include "libmatch/visual/normal_transfer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "libmatch/eval/curvature.h"
#include "libmatch/eval/output_file.h"
#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixX3d NormalColors(const Eigen::MatrixX3d& normals) {
  return ((normals.array() + 1.0) * 0.5).cwiseMax(0.0).cwiseMin(1.0).matrix();
}

Eigen::MatrixX3d TransferNormalColors(const SurfaceMap& P, const TriangleMesh& target) {
  P.Check(target.num_faces(), 1e-6);
  const Eigen::MatrixX3d colors = NormalColors(VertexNormals(target.V(), target.F()));
  return P.Apply(Eigen::MatrixXd(colors), target.F());
}

void WriteColoredPly(const std::string& path, const Vertices& V, const Faces& F,
                     const Eigen::MatrixX3d& colors) {
  if (colors.rows() != V.rows())
    throw InputError("coloured PLY " + path + ": " + std::to_string(V.rows()) + " vertices but " +
                     std::to_string(colors.rows()) + " colours");
  if (!V.allFinite() || !colors.allFinite())
    throw InputError("coloured PLY " + path + ": positions or colours are not finite");
  std::string text =
      "ply\nformat ascii 1.0\ncomment libmatch normal transfer\nelement vertex " +
      std::to_string(V.rows()) +
      "\nproperty double x\nproperty double y\nproperty double z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face " +
      std::to_string(F.rows()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  char line[160];
  auto byte = [](double c) {
    return static_cast<int>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)));
  };
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %d %d %d\n", V(i, 0), V(i, 1), V(i, 2),
                  byte(colors(i, 0)), byte(colors(i, 1)), byte(colors(i, 2)));
    text += line;
  }
  for (int f = 0; f < F.rows(); ++f) {
    std::snprintf(line, sizeof line, "3 %d %d %d\n", F(f, 0), F(f, 1), F(f, 2));
    text += line;
  }
  WriteOutputFile(path, text);
}

}  // namespace libmatch

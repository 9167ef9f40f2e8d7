#include "libmatch/visual/texture_transfer.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include "libmatch/eval/output_file.h"
#include "libmatch/util/error.h"

namespace libmatch {

Eigen::MatrixX2d TransferUV(const SurfaceMap& P, const Eigen::MatrixX2d& target_uv,
                            const Faces& target_faces) {
  if (target_faces.size() > 0 && target_faces.maxCoeff() >= target_uv.rows())
    throw InputError("texture transfer: " + std::to_string(target_uv.rows()) +
                     " target UVs but the target faces use vertex " +
                     std::to_string(target_faces.maxCoeff()));
  P.Check(static_cast<int>(target_faces.rows()), 1e-6);
  return P.Apply(Eigen::MatrixXd(target_uv), target_faces);
}

void WriteTexturedObj(const std::string& obj_path, const Vertices& V, const Faces& F,
                      const Eigen::MatrixX2d& uv, const Image& texture) {
  namespace fs = std::filesystem;
  if (uv.rows() != V.rows())
    throw InputError("textured OBJ " + obj_path + ": " + std::to_string(V.rows()) +
                     " vertices but " + std::to_string(uv.rows()) + " UVs");
  if (!V.allFinite() || !uv.allFinite())
    throw InputError("textured OBJ " + obj_path + ": positions or UVs are not finite");
  const fs::path obj(obj_path);
  const std::string stem = obj.stem().string();
  const fs::path mtl = obj.parent_path() / (stem + ".mtl");
  const std::string png_name = stem + "_texture.png";
  WritePng((obj.parent_path() / png_name).string(), texture);
  WriteOutputFile(mtl.string(),
                  "# libmatch texture transfer\nnewmtl transferred\nKa 1 1 1\nKd 1 1 1\n"
                  "Ks 0 0 0\nillum 1\nmap_Kd " +
                      png_name + "\n");
  std::string text = "# libmatch texture transfer\nmtllib " + stem + ".mtl\n";
  char line[128];
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", V(i, 0), V(i, 1), V(i, 2));
    text += line;
  }
  for (int i = 0; i < uv.rows(); ++i) {
    std::snprintf(line, sizeof line, "vt %.9g %.9g\n", uv(i, 0), uv(i, 1));
    text += line;
  }
  text += "usemtl transferred\n";
  for (int f = 0; f < F.rows(); ++f) {
    std::snprintf(line, sizeof line, "f %d/%d %d/%d %d/%d\n", F(f, 0) + 1, F(f, 0) + 1, F(f, 1) + 1,
                  F(f, 1) + 1, F(f, 2) + 1, F(f, 2) + 1);
    text += line;
  }
  WriteOutputFile(obj_path, text);
}

}  // namespace libmatch

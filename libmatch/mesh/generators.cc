#include "libmatch/mesh/generators.h"

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace libmatch {

TriangleMesh MakeIcosphere(int subdivisions, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return midpoint[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : f) {
      const int a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  Vertices V(v.size(), 3);
  Faces F(f.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) V.row(i) = radius * v[i].transpose();
  for (size_t i = 0; i < f.size(); ++i) F.row(i) = f[i].transpose();
  return TriangleMesh(V, F);
}

TriangleMesh MakeTorus(int n, int m, double R, double r) {
  Vertices V(n * m, 3);
  Faces F(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      V.row(i * m + j) << (R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u),
          r * std::sin(w);
    }
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int k = 2 * (i * m + j);
      F.row(k) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      F.row(k + 1) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
    }
  return TriangleMesh(V, F);
}

TriangleMesh MakeGrid(int nx, int ny, double width, double height) {
  Vertices V((nx + 1) * (ny + 1), 3);
  Faces F(2 * nx * ny, 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) V.row(j * (nx + 1) + i) << width * i / nx, height * j / ny, 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      const int k = 2 * (j * nx + i);
      F.row(k) << a, b, d;
      F.row(k + 1) << a, d, c;
    }
  return TriangleMesh(V, F);
}

}  // namespace libmatch

#include "libmatch/init/nearest_rows.h"

#include <algorithm>
#include <nanoflann.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "libmatch/mesh/vertex_ids.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

constexpr int kRowChunk = 256;  // queries per task

}  // namespace

struct NearestRows::Tree {
  using Adaptor =
      nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd, -1, nanoflann::metric_L2, true>;
  explicit Tree(const Eigen::MatrixXd& points)
      : adaptor(static_cast<Adaptor::Dimension>(points.cols()), std::cref(points), 16) {}
  Adaptor adaptor;
};

NearestRows::NearestRows(Eigen::MatrixXd points) : points_(std::move(points)) {
  if (points_.rows() == 0) throw InputError("nearest rows: no points");
  if (!points_.allFinite()) throw InputError("nearest rows: non-finite point coordinates");
  tree_ = std::make_unique<Tree>(points_);
}

NearestRows::~NearestRows() = default;

int NearestRows::Query(const double* query) const {
  Eigen::Index index = 0;
  double dist2 = 0.0;
  tree_->adaptor.query(query, 1, &index, &dist2);
  return static_cast<int>(index);
}

Eigen::VectorXi NearestRows::Query(const Eigen::MatrixXd& queries) const {
  if (queries.cols() != points_.cols())
    throw InputError("nearest rows: query dimension differs from the points'");
  // Row-major copy so each query is contiguous.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Q = queries;
  Eigen::VectorXi out(Q.rows());
  const int n = static_cast<int>(Q.rows());
  ParallelFor((n + kRowChunk - 1) / kRowChunk, 0, [&](int c) {
    for (int i = c * kRowChunk; i < std::min(n, (c + 1) * kRowChunk); ++i)
      out(i) = Query(Q.row(i).data());
  });
  return out;
}

Eigen::VectorXi NearestRowIndices(const Eigen::MatrixXd& points, const Eigen::MatrixXd& queries) {
  return NearestRows(points).Query(queries);
}

std::vector<std::vector<int>> VertexNeighbours(const Faces& F, int num_vertices) {
  std::vector<std::vector<int>> out(num_vertices);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < 0 || a >= num_vertices || b < 0 || b >= num_vertices)
        throw InputError("vertex neighbours: face " + std::to_string(f) +
                         " has a vertex outside [0, " + std::to_string(num_vertices) + ")");
      out[a].push_back(b);
      out[b].push_back(a);
    }
  for (auto& list : out) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return out;
}

GraphDescent::GraphDescent(const std::vector<std::vector<int>>& neighbours)
    : neighbours_(neighbours) {
  const int n = static_cast<int>(neighbours.size());
  for (int v = 0; v < n; ++v)
    for (int z : neighbours[v])
      if (z < 0 || z >= n)
        throw InputError("graph descent: neighbour " + std::to_string(z) + " of row " +
                         std::to_string(v) + " is outside [0, " + std::to_string(n) + ")");
}

Eigen::VectorXi GraphDescent::Query(const Eigen::MatrixXd& points, const Eigen::MatrixXd& queries,
                                    const Eigen::VectorXi& start) const {
  if (queries.cols() != points.cols() || start.size() != queries.rows() ||
      static_cast<Eigen::Index>(neighbours_.size()) != points.rows())
    throw InputError("graph descent: sizes of points, queries, neighbours and start disagree");
  CheckVertexIds(start, points.rows(), "graph descent: start (rows of points)");
  // Row-major copies: each distance reads one contiguous row.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMatrix P = points, Q = queries;
  Eigen::VectorXi out(Q.rows());
  const int n = static_cast<int>(Q.rows());
  ParallelFor((n + kRowChunk - 1) / kRowChunk, 0, [&](int c) {
    for (int i = c * kRowChunk; i < std::min(n, (c + 1) * kRowChunk); ++i) {
      int current = start(i);
      double best = (P.row(current) - Q.row(i)).squaredNorm();
      for (bool moved = true; moved;) {
        moved = false;
        int next = current;
        for (int z : neighbours_[current]) {
          const double d = (P.row(z) - Q.row(i)).squaredNorm();
          if (d < best) best = d, next = z, moved = true;
        }
        current = next;
      }
      out(i) = current;
    }
  });
  return out;
}

Eigen::VectorXi NearestRowsByGraphDescent(const Eigen::MatrixXd& points,
                                          const Eigen::MatrixXd& queries,
                                          const std::vector<std::vector<int>>& neighbours,
                                          const Eigen::VectorXi& start) {
  return GraphDescent(neighbours).Query(points, queries, start);
}

}  // namespace libmatch

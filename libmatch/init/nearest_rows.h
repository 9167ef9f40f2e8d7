// Exact nearest neighbours among the rows of a point matrix (any dimension), by a k-d tree
// (nanoflann). Spectral embeddings are 2-manifolds sampled in k-D, for which the tree stays
// effective even at k ≈ 100.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

class NearestRows {
 public:
  // points  #P×k, one point per row (copied).
  explicit NearestRows(Eigen::MatrixXd points);
  ~NearestRows();
  NearestRows(const NearestRows&) = delete;
  NearestRows& operator=(const NearestRows&) = delete;

  const Eigen::MatrixXd& points() const { return points_; }
  // Index of the row nearest (Euclidean) to each row of queries (#Q×k): #Q. Parallel over rows.
  Eigen::VectorXi Query(const Eigen::MatrixXd& queries) const;
  // The same for one point given by k values.
  int Query(const double* query) const;

 private:
  struct Tree;
  Eigen::MatrixXd points_;
  std::unique_ptr<Tree> tree_;
};

// One-off: NearestRows(points).Query(queries).
Eigen::VectorXi NearestRowIndices(const Eigen::MatrixXd& points, const Eigen::MatrixXd& queries);

// Vertex neighbours (one-ring) of each of num_vertices vertices of faces F (#F×3), sorted.
std::vector<std::vector<int>> VertexNeighbours(const Faces& F, int num_vertices);

// Approximate nearest rows by descent on a graph: for each query row q (#Q×k), start at point
// start(q) and move to the neighbour (in `neighbours`, over the rows of points #P×k) nearest to q
// while that improves, ending at a local minimum of the distance. Exact whenever the distance has
// no other local minimum on the graph; warm-started from a nearby answer (e.g. the previous
// ZoomOut iteration's) it costs a few one-rings per query instead of a global search.
class GraphDescent {
 public:
  // neighbours: one list per point (e.g. VertexNeighbours), ids in [0, #lists), checked here once
  // (InputError). Referenced, not copied: it must outlive the object.
  explicit GraphDescent(const std::vector<std::vector<int>>& neighbours);
  // points #P×k with #P = #lists, queries #Q×k, start #Q rows of points. Returns #Q row ids.
  // Throws InputError on mismatched sizes or a start id outside [0, #P).
  Eigen::VectorXi Query(const Eigen::MatrixXd& points, const Eigen::MatrixXd& queries,
                        const Eigen::VectorXi& start) const;

 private:
  const std::vector<std::vector<int>>& neighbours_;
};

// One-off: GraphDescent(neighbours).Query(points, queries, start).
Eigen::VectorXi NearestRowsByGraphDescent(const Eigen::MatrixXd& points,
                                          const Eigen::MatrixXd& queries,
                                          const std::vector<std::vector<int>>& neighbours,
                                          const Eigen::VectorXi& start);

}  // namespace libmatch

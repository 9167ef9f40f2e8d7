// TriangleMesh: vertex positions, faces and the connectivity-derived data every part of the
// method needs (edges, hinges for bending, boundary, areas, normals, lumped mass).
//
// Immutable: everything is computed once in the constructor. A "deformed" configuration with the
// same connectivity is just another #V×3 array (see WithVertices for a new mesh on new positions).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace libmatch {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;  // #V×3
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;        // #F×3

// An interior edge shared by two faces, oriented so that face0 = (v0, v1, opp0) and
// face1 = (v1, v0, opp1) as cyclic orders (both counter-clockwise for a consistently oriented
// mesh).
struct Hinge {
  int v0, v1;      // the shared edge
  int opp0, opp1;  // vertex opposite the edge in face0 / face1
  int face0, face1;
};

class TriangleMesh {
 public:
  TriangleMesh() = default;
  // V  #V×3 positions, F  #F×3 vertex ids (0-based). Requires a manifold mesh (each edge in at
  // most two faces, consistently oriented); validate with ValidateMesh first for a good message.
  TriangleMesh(Vertices V, Faces F);

  // The same connectivity (and derived topology) on new positions Vnew (#V×3).
  TriangleMesh WithVertices(const Vertices& Vnew) const;

  const Vertices& V() const { return V_; }
  const Faces& F() const { return F_; }
  int num_vertices() const { return static_cast<int>(V_.rows()); }
  int num_faces() const { return static_cast<int>(F_.rows()); }
  int num_edges() const { return static_cast<int>(edges_.rows()); }

  const Eigen::MatrixX2i& edges() const { return edges_; }                    // #E×2, v0 < v1
  const std::vector<Hinge>& hinges() const { return hinges_; }                // interior edges
  const Eigen::MatrixX2i& boundary_edges() const { return boundary_edges_; }  // #B×2, face order
  const std::vector<std::vector<int>>& boundary_loops() const { return boundary_loops_; }
  const Eigen::VectorXd& face_areas() const { return face_areas_; }  // #F
  const Eigen::MatrixX3d& face_normals() const {
    return face_normals_;
  }  // #F×3, unit (0 if degenerate)
  const Eigen::VectorXd& vertex_mass() const { return vertex_mass_; }  // #V, ⅓ incident areas
  double total_area() const { return total_area_; }

  int euler_characteristic() const { return num_vertices() - num_edges() + num_faces(); }
  // Number of connected components (by faces; isolated vertices count as their own component).
  int num_components() const { return num_components_; }
  // Genus of a mesh with one component: χ = 2 − 2g − b.
  int genus() const;

  // Axis-aligned bounding-box diagonal length.
  double bounding_box_diagonal() const;
  // Mean length of the edges (0 without edges).
  double mean_edge_length() const;

 private:
  void ComputeTopology();
  void ComputeGeometry();

  Vertices V_;
  Faces F_;
  Eigen::MatrixX2i edges_;
  std::vector<Hinge> hinges_;
  Eigen::MatrixX2i boundary_edges_;
  std::vector<std::vector<int>> boundary_loops_;
  Eigen::VectorXd face_areas_;
  Eigen::MatrixX3d face_normals_;
  Eigen::VectorXd vertex_mass_;
  double total_area_ = 0.0;
  int num_components_ = 0;
};

// Lumped mass per vertex (⅓ of the incident face areas) of positions V with faces F: #V.
Eigen::VectorXd LumpedMass(const Vertices& V, const Faces& F);

// A similarity x ↦ scale·(x − center) that takes a mesh to unit total area about its
// area-weighted centroid, remembered so results can be written back in input units.
struct Similarity {
  Eigen::RowVector3d center = Eigen::RowVector3d::Zero();
  double scale = 1.0;
  Vertices Apply(const Vertices& X) const;    // to normalised units
  Vertices Inverse(const Vertices& X) const;  // back to input units
};

// The similarity that brings `mesh` to unit area about its area-weighted centroid.
Similarity UnitAreaSimilarity(const TriangleMesh& mesh);

}  // namespace libmatch

// The element table of one mesh's discrete-shell energy W_def = α W_mem + η W_bnd (paper eq. 2):
// the rest data of every triangle (membrane, eq. 7) and every interior edge (bending, eq. 8/9),
// computed once from the rest mesh and shared by every evaluation, solver and Ceres problem.
//
// AddShellEnergy is the entry point for users who build their own ceres::Problem (see
// apps/deform_handles.cc): it adds W_def as residual blocks on one 3-vector block per vertex, to
// which they add their own terms (handles, data terms, …).
#pragma once

#include <ceres/problem.h>

#include <array>
#include <vector>

#include "libmatch/energy/bending.h"
#include "libmatch/energy/elastic_params.h"
#include "libmatch/energy/membrane.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct ShellElements {
  // Throws InputError naming the face if a rest triangle has zero area.
  explicit ShellElements(const TriangleMesh& rest);

  int num_vertices = 0;
  std::vector<std::array<int, 3>> triangles;  // #F: vertices of each face
  std::vector<MembraneRest> membrane;         // #F: rest data of each face
  std::vector<std::array<int, 4>> hinges;     // #H interior edges: v0, v1, opp0, opp1 (Hinge)
  std::vector<BendingRest> bending;           // #H: rest data of each hinge
};

// Adds params.alpha·W_mem (MembraneResidual) and params.bending's params.eta·W_bnd (for
// params.model = kHarmonic: params.alpha·E_D, DirichletResidual, instead of both) to `problem`
// as residual blocks on the parameter blocks y + 3i, i < elements.num_vertices (y: #V×3
// row-major, owned by the caller). A term whose weight is 0 adds no blocks.
// admissible: optional #H per-hinge flags read at every evaluation (bending.h; they must outlive
// the problem); nullptr: the geometric test at every evaluation.
void AddShellEnergy(ceres::Problem* problem, const ShellElements& elements,
                    const ElasticParams& params, double* y,
                    const std::vector<char>* admissible = nullptr);

// The same for a mesh given directly (builds its element table; throws as ShellElements does).
void AddShellEnergy(ceres::Problem* problem, const TriangleMesh& rest, const ElasticParams& params,
                    double* y);

// The admissible-edge mask of paper §5.2 at y (#V×3 row-major): entry h is 1 iff both deformed
// triangles of hinge h have area above kDegenerateAreaRatio (bending.h) times their rest area.
std::vector<char> AdmissibleHinges(const ShellElements& elements, const double* y);

}  // namespace libmatch

#include "libmatch/eval/robust_curvature.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "libmatch/eval/curvature.h"
#include "libmatch/mesh/vertex_faces.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;  // θ = (a, b, e, f, g)
using Mat5 = Eigen::Matrix<double, 5, 5>;

// A normal sample around the vertex, in world coordinates.
struct RawSample {
  Eigen::Vector3d offset;  // sample position − x_p
  Eigen::Vector3d normal;  // unit
  double weight;           // spatial weight: area × Gaussian of the distance
};

// The same in p's tangent frame, offsets divided by R so the unknowns are of one magnitude.
struct Sample {
  double du, dv, nu, nv, w;
};

void Accumulate(const Sample& s, double w, Mat5* M, Vec5* rhs) {
  // Rows [1 0 du dv 0] → nu and [0 1 0 du dv] → nv; the upper triangle of Σ w rᵀr, written out.
  const double du = s.du, dv = s.dv, wdu = w * du, wdv = w * dv;
  Mat5& m = *M;
  m(0, 0) += w, m(0, 2) += wdu, m(0, 3) += wdv;
  m(1, 1) += w, m(1, 3) += wdu, m(1, 4) += wdv;
  m(2, 2) += wdu * du, m(2, 3) += wdu * dv;
  m(3, 3) += wdu * du + wdv * dv, m(3, 4) += wdu * dv;
  m(4, 4) += wdv * dv;
  Vec5& r = *rhs;
  r(0) += w * s.nu, r(1) += w * s.nv, r(2) += wdu * s.nu, r(3) += wdv * s.nu + wdu * s.nv,
      r(4) += wdv * s.nv;
}

// Solves the (upper-triangle) normal equations; false if singular or ill-conditioned.
bool Solve(Mat5 M, const Vec5& rhs, Vec5* theta) {
  M = M.selfadjointView<Eigen::Upper>();
  const Eigen::LDLT<Mat5> ldlt(M);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  const Eigen::VectorXd d = ldlt.vectorD();
  if (!(d.minCoeff() > 1e-10 * d.maxCoeff())) return false;
  *theta = ldlt.solve(rhs);
  return theta->allFinite();
}

double Residual(const Sample& s, const Vec5& t) {
  const double ru = s.nu - (t(0) + t(2) * s.du + t(3) * s.dv);
  const double rv = s.nv - (t(1) + t(3) * s.du + t(4) * s.dv);
  return std::sqrt(ru * ru + rv * rv);
}

double Median(std::vector<double>* x) {
  const size_t mid = x->size() / 2;
  std::nth_element(x->begin(), x->begin() + mid, x->end());
  return (*x)[mid];
}

// IRLS from `start` with the Welsch weight, the scale from the median absolute residual. Returns
// the median absolute residual of the result; *gross: some residual is above 6.4 σ (weight < 1 %)
// or above 0.2 (a normal off the fitted field by ~11°): then a bad start may have misled the fit.
double Irls(const std::vector<Sample>& samples, const RobustCurvatureOptions& options,
            const Vec5& start, std::vector<double>* scratch, std::vector<double>* residuals,
            Vec5* theta, bool* gross) {
  const int n = static_cast<int>(samples.size());
  *theta = start;
  for (int it = 0;; ++it) {
    for (int k = 0; k < n; ++k) (*scratch)[k] = (*residuals)[k] = Residual(samples[k], *theta);
    const double median = Median(scratch);
    const double sigma = std::max(1.4826 * median, 1e-9);
    const double c = 2.9846 * sigma;
    if (it == options.max_iterations) {
      const double worst = *std::max_element(residuals->begin(), residuals->end());
      *gross = worst > 2.146 * c || worst > 0.2;
      return median;
    }
    Mat5 M = Mat5::Zero();
    Vec5 rhs = Vec5::Zero();
    for (int k = 0; k < n; ++k) {
      const double z = (*residuals)[k] / c;
      Accumulate(samples[k], samples[k].w * std::exp(-z * z), &M, &rhs);
    }
    Vec5 next;
    // Singular (every weight but a few vanished): keep the last estimate.
    const bool solved = Solve(M, rhs, &next);
    const double change = solved ? (next - *theta).norm() / std::max(theta->norm(), 1e-12) : 0.0;
    if (solved) *theta = next;
    if (change < 1e-6) it = options.max_iterations - 1;  // one more pass for the residuals
  }
}

// The robust fit of θ to the samples (see the header). false: no usable fit.
bool RobustFit(const std::vector<Sample>& samples, const RobustCurvatureOptions& options,
               std::minstd_rand* rng, std::vector<double>* scratch, std::vector<double>* residuals,
               Vec5* theta, bool* restarted) {
  const int n = static_cast<int>(samples.size());
  if (n < 3) return false;
  scratch->resize(n);
  residuals->resize(n);
  auto median_residual = [&](const Vec5& t) {
    for (int k = 0; k < n; ++k) (*scratch)[k] = Residual(samples[k], t);
    return Median(scratch);
  };
  // First from the spatially weighted least squares.
  Mat5 M = Mat5::Zero();
  Vec5 rhs = Vec5::Zero();
  for (const Sample& s : samples) Accumulate(s, s.w, &M, &rhs);
  Vec5 start;
  bool gross = true;
  double fit_median = std::numeric_limits<double>::infinity();
  if (Solve(M, rhs, &start))
    fit_median = Irls(samples, options, start, scratch, residuals, theta, &gross);
  if (!gross || options.trials == 0) return std::isfinite(fit_median);
  *restarted = true;
  // A gross outlier remains: the least-median-of-squares start over random minimal subsets (and
  // the fit so far), then IRLS again; the result with the smaller median residual.
  Vec5 best = Vec5::Zero();
  double best_median = std::numeric_limits<double>::infinity();
  if (std::isfinite(fit_median)) best = *theta, best_median = fit_median;
  for (int trial = 0; trial < options.trials; ++trial) {
    int pick[3];
    pick[0] = static_cast<int>((*rng)() % n);
    do pick[1] = static_cast<int>((*rng)() % n);
    while (pick[1] == pick[0]);
    do pick[2] = static_cast<int>((*rng)() % n);
    while (pick[2] == pick[0] || pick[2] == pick[1]);
    Mat5 Ms = Mat5::Zero();
    Vec5 rs = Vec5::Zero();
    for (const int k : pick) Accumulate(samples[k], 1.0, &Ms, &rs);
    Vec5 t;
    if (!Solve(Ms, rs, &t)) continue;  // collinear offsets
    const double m = median_residual(t);
    if (m < best_median) best = t, best_median = m;
  }
  if (!std::isfinite(best_median)) return false;
  Vec5 refit;
  const double refit_median = Irls(samples, options, best, scratch, residuals, &refit, &gross);
  if (!std::isfinite(fit_median) || refit_median < fit_median) *theta = refit;
  return true;
}

// An orthonormal tangent frame (u, v) with u × v = n.
void Frame(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  int axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  *u = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  *v = n.cross(*u);
}

void Project(const std::vector<RawSample>& raw, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
             double R, std::vector<Sample>* out) {
  out->clear();
  for (const RawSample& s : raw)
    out->push_back(
        {s.offset.dot(u) / R, s.offset.dot(v) / R, s.normal.dot(u), s.normal.dot(v), s.weight});
}

void CheckOptions(const RobustCurvatureOptions& o) {
  if (!(o.radius > 0.0) || !std::isfinite(o.radius))
    throw InputError("robust curvature: radius must be positive (got " + std::to_string(o.radius) +
                     ")");
  if (o.min_samples < 3) throw InputError("robust curvature: min_samples must be at least 3");
  if (o.trials < 0) throw InputError("robust curvature: trials must be non-negative");
  if (o.max_iterations < 1) throw InputError("robust curvature: max_iterations must be at least 1");
}

}  // namespace

CurvatureTensors RobustCurvatureTensors(const TriangleMesh& mesh,
                                        const RobustCurvatureOptions& options) {
  CheckOptions(options);
  const int nv = mesh.num_vertices();
  if (nv == 0 || mesh.num_faces() == 0)
    throw InputError("robust curvature: the mesh is empty (" + std::to_string(nv) + " vertices, " +
                     std::to_string(mesh.num_faces()) + " faces)");
  const Vertices& V = mesh.V();
  const Faces& F = mesh.F();
  for (int i = 0; i < nv; ++i)
    if (!V.row(i).allFinite())
      throw InputError("robust curvature: vertex " + std::to_string(i) +
                       " has a non-finite coordinate");
  const double h = mesh.mean_edge_length();
  if (!(h > 0.0)) throw InputError("robust curvature: the mesh has no edge of positive length");

  // Vertex adjacency in compressed rows.
  std::vector<int> adj_start(nv + 1, 0), adj;
  for (int e = 0; e < mesh.num_edges(); ++e)
    ++adj_start[mesh.edges()(e, 0) + 1], ++adj_start[mesh.edges()(e, 1) + 1];
  for (int i = 0; i < nv; ++i) adj_start[i + 1] += adj_start[i];
  adj.resize(adj_start[nv]);
  {
    std::vector<int> next(adj_start.begin(), adj_start.end() - 1);
    for (int e = 0; e < mesh.num_edges(); ++e) {
      const int a = mesh.edges()(e, 0), b = mesh.edges()(e, 1);
      adj[next[a]++] = b, adj[next[b]++] = a;
    }
  }
  const VertexFaces vertex_faces(mesh);
  const Eigen::MatrixX3d vertex_normals = VertexNormals(V, F);
  Eigen::MatrixX3d centroids(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f)
    centroids.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  const bool use_faces = options.samples == RobustCurvatureOptions::Samples::kFaces;

  CurvatureTensors out;
  out.mean = Eigen::VectorXd::Zero(nv);
  out.gaussian = Eigen::VectorXd::Zero(nv);
  out.principal = Eigen::MatrixX2d::Zero(nv, 2);
  out.normals = vertex_normals;
  std::vector<bool> fitted(nv, false);

  std::vector<int> vertex_stamp(nv, -1), face_stamp(F.rows(), -1), queue;
  std::vector<RawSample> raw;
  std::vector<Sample> samples;
  std::vector<double> scratch, residuals;
  int stamp = 0;
  // The samples within radius R of vertex p (see the header).
  auto gather = [&](int p, double R) {
    ++stamp;
    raw.clear();
    queue.assign(1, p);
    vertex_stamp[p] = stamp;
    const Eigen::RowVector3d x = V.row(p);
    const double inv_two_sigma2 = 2.0 / (R * R);  // σ_s = R/2
    for (size_t head = 0; head < queue.size(); ++head) {
      const int q = queue[head];
      if (use_faces) {
        for (const int* f = vertex_faces.begin(q); f != vertex_faces.end(q); ++f) {
          if (face_stamp[*f] == stamp) continue;
          face_stamp[*f] = stamp;
          const Eigen::Vector3d offset = (centroids.row(*f) - x).transpose();
          const double d2 = offset.squaredNorm();
          if ((q != p && d2 > R * R) || !(mesh.face_areas()(*f) > 0.0)) continue;
          raw.push_back({offset, mesh.face_normals().row(*f).transpose(),
                         mesh.face_areas()(*f) * std::exp(-d2 * inv_two_sigma2)});
        }
      } else if (vertex_normals.row(q).squaredNorm() > 0.0) {
        const Eigen::Vector3d offset = (V.row(q) - x).transpose();
        raw.push_back({offset, vertex_normals.row(q).transpose(),
                       mesh.vertex_mass()(q) * std::exp(-offset.squaredNorm() * inv_two_sigma2)});
      }
      for (int k = adj_start[q]; k < adj_start[q + 1]; ++k) {
        const int r = adj[k];
        if (vertex_stamp[r] == stamp || (V.row(r) - x).squaredNorm() > R * R) continue;
        vertex_stamp[r] = stamp;
        queue.push_back(r);
      }
    }
  };

  const double max_radius = 4.0 * options.radius * h * (1.0 + 1e-12);
  for (int p = 0; p < nv; ++p) {
    Eigen::Vector3d n = vertex_normals.row(p).transpose();
    if (!(n.squaredNorm() > 0.0)) continue;  // isolated or only degenerate faces
    double R = options.radius * h;
    gather(p, R);
    while (static_cast<int>(raw.size()) < options.min_samples && R * 1.5 <= max_radius)
      gather(p, R *= 1.5);
    std::minstd_rand rng(static_cast<unsigned>(p) + 1u);  // deterministic per vertex
    Vec5 theta = Vec5::Zero(), trial_theta = Vec5::Zero();
    Eigen::Vector3d u = Eigen::Vector3d::Zero(), v = u, trial_u = u, trial_v = u;
    bool ok = false, restarted = false;
    for (int round = 0; round < 2; ++round) {
      Frame(n, &trial_u, &trial_v);
      Project(raw, trial_u, trial_v, R, &samples);
      if (!RobustFit(samples, options, &rng, &scratch, &residuals, &trial_theta, &restarted))
        break;  // keeps the first round's fit, if any
      ok = true;
      theta = trial_theta, u = trial_u, v = trial_v;
      const Eigen::Vector3d fitted_normal = (n + theta(0) * u + theta(1) * v).normalized();
      // A frame normal off by more than 3° is replaced by the fitted one for a second fit.
      if (round == 1 || fitted_normal.dot(n) > std::cos(3.0 * M_PI / 180.0)) break;
      n = fitted_normal;
    }
    out.num_restarted += restarted;
    if (!ok) continue;
    n = u.cross(v);  // the frame normal of the fit kept
    const double e = theta(2) / R, f = theta(3) / R, g = theta(4) / R;
    const double mean = 0.5 * (e + g), half_gap = std::hypot(0.5 * (e - g), f);
    out.mean(p) = mean;
    out.gaussian(p) = e * g - f * f;
    out.principal.row(p) << mean - half_gap, mean + half_gap;
    out.normals.row(p) = (n + theta(0) * u + theta(1) * v).normalized().transpose();
    fitted[p] = true;
  }

  // Unfit vertices: the mean of their fitted edge neighbours.
  for (int p = 0; p < nv; ++p) {
    if (fitted[p]) continue;
    ++out.num_unfit;
    int count = 0;
    for (int k = adj_start[p]; k < adj_start[p + 1]; ++k)
      if (fitted[adj[k]]) {
        ++count;
        out.mean(p) += out.mean(adj[k]);
        out.gaussian(p) += out.gaussian(adj[k]);
        out.principal.row(p) += out.principal.row(adj[k]);
      }
    if (count > 0) {
      out.mean(p) /= count;
      out.gaussian(p) /= count;
      out.principal.row(p) /= count;
    }
  }
  return out;
}

Eigen::VectorXd RobustMeanCurvature(const TriangleMesh& mesh,
                                    const RobustCurvatureOptions& options) {
  return RobustCurvatureTensors(mesh, options).mean;
}

}  // namespace libmatch

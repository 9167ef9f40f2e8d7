// What the region measure (evaluate's region_error: the worst of K farthest-point regions' mean
// error ÷ the median of all errors) can reach. For each map's per-pair errors (evaluate's
// geodesic_errors.csv, all for the same source mesh) it prints, as a Markdown row:
//   the worst-region ratio itself; the same with each region's median instead of its mean;
//   the shuffle floor: the median (and 90th percentile) of the worst-region ratio after the same
//   errors are dealt out to the measured vertices at random, N times — what a map with exactly
//   this error distribution but no spatial structure scores.
// With two or more maps, a last row takes, per region, the map of least region mean (the ground
// truth chooses: a bound for any per-region selection among them).
//   bench_region_floor SOURCE.off ERRORS.csv [ERRORS2.csv ...] [--regions K] [--shuffles N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/eval/region_error.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

namespace {

using namespace libmatch;

struct Errors {
  Eigen::VectorXi vertices;
  Eigen::VectorXd values;
};

Errors ReadErrors(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::string line;
  std::getline(in, line);  // header: source_vertex,error[,symmetric_error]
  std::vector<int> v;
  std::vector<double> e;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream row(line);
    std::string a, b;
    std::getline(row, a, ',');
    std::getline(row, b, ',');
    v.push_back(std::stoi(a));
    e.push_back(std::stod(b));
  }
  if (v.empty()) throw InputError(path + ": no errors");
  Errors out;
  out.vertices = Eigen::Map<Eigen::VectorXi>(v.data(), static_cast<Eigen::Index>(v.size()));
  out.values = Eigen::Map<Eigen::VectorXd>(e.data(), static_cast<Eigen::Index>(e.size()));
  return out;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The largest per-region median ÷ the overall median.
double WorstRegionMedianRatio(const SourceRegions& regions, const Errors& e) {
  std::vector<std::vector<double>> by_region(regions.samples.size());
  for (Eigen::Index i = 0; i < e.values.size(); ++i)
    if (regions.region(e.vertices(i)) >= 0)
      by_region[regions.region(e.vertices(i))].push_back(e.values(i));
  double worst = 0.0;
  for (const auto& r : by_region) worst = std::max(worst, Median(r));
  return worst / Median(std::vector<double>(e.values.data(), e.values.data() + e.values.size()));
}

void PrintRow(const std::string& name, const SourceRegions& regions, const Errors& e,
              int shuffles) {
  const RegionErrors r = SummarizeRegionErrors(regions, e.vertices, e.values);
  std::mt19937 rng(1);
  Errors shuffled = e;
  std::vector<double> floor;
  for (int s = 0; s < shuffles; ++s) {
    std::shuffle(shuffled.values.data(), shuffled.values.data() + shuffled.values.size(), rng);
    floor.push_back(
        SummarizeRegionErrors(regions, shuffled.vertices, shuffled.values).worst_region_ratio);
  }
  std::sort(floor.begin(), floor.end());
  std::printf("| %s | %.4f | %.4f | %.4f (region %d) | %.2f | %.2f | %.2f / %.2f |\n", name.c_str(),
              e.values.mean(), r.median, r.worst_region_mean, r.worst_region, r.worst_region_ratio,
              WorstRegionMedianRatio(regions, e), floor.empty() ? 0.0 : floor[floor.size() / 2],
              floor.empty() ? 0.0 : floor[floor.size() * 9 / 10]);
}

}  // namespace

int main(int argc, char** argv) {
  int num_regions = 20, shuffles = 400;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--regions") && i + 1 < argc)
      num_regions = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--shuffles") && i + 1 < argc)
      shuffles = std::max(0, std::atoi(argv[++i]));
    else
      files.push_back(argv[i]);
  }
  if (files.size() < 2) {
    std::fprintf(stderr,
                 "usage: bench_region_floor SOURCE.off ERRORS.csv [ERRORS2.csv ...] [--regions K] "
                 "[--shuffles N]\n");
    return kExitBadInput;
  }
  try {
    const TriangleMesh source = LoadMesh(files[0]).mesh;
    const SourceRegions regions = FarthestPointRegions(source, num_regions);
    std::vector<Errors> maps;
    for (size_t k = 1; k < files.size(); ++k) {
      maps.push_back(ReadErrors(files[k]));
      for (Eigen::Index i = 0; i < maps.back().vertices.size(); ++i)
        if (maps.back().vertices(i) < 0 || maps.back().vertices(i) >= source.num_vertices())
          throw InputError(files[k] + ": source vertex outside " + files[0]);
    }
    std::printf(
        "| errors | mean | median | worst region mean | ÷ median | worst region median ÷ median "
        "| shuffle floor (median / p90) |\n|---|---|---|---|---|---|---|\n");
    for (size_t k = 0; k < maps.size(); ++k) PrintRow(files[k + 1], regions, maps[k], shuffles);
    if (maps.size() > 1) {
      // Per region the map of least region mean; the pairs must be the same in every file.
      std::vector<RegionErrors> r;
      for (const Errors& m : maps) {
        if (m.vertices != maps[0].vertices)
          throw InputError("the error files measure different source vertices");
        r.push_back(SummarizeRegionErrors(regions, m.vertices, m.values));
      }
      Errors best = maps[0];
      for (Eigen::Index i = 0; i < best.values.size(); ++i) {
        const int g = regions.region(best.vertices(i));
        if (g < 0) continue;
        size_t choice = 0;
        for (size_t k = 1; k < maps.size(); ++k)
          if (r[k].means(g) < r[choice].means(g)) choice = k;
        best.values(i) = maps[choice].values(i);
      }
      PrintRow("per-region best (oracle)", regions, best, shuffles);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_region_floor: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_region_floor: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

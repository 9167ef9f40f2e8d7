#include "libmatch/mesh/map_io.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Iterates over the non-empty, non-comment lines of a text file with their line numbers.
class DataLines {
 public:
  explicit DataLines(const std::string& path) : path_(path), in_(path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw InputError(path + ": is a directory, not a file");
    if (!in_) throw InputError(path + ": cannot open file");
  }
  bool Next(std::istringstream* line) {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_no_;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (line_no_ == 1 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 BOM
      const size_t start = text.find_first_not_of(" \t");
      if (start == std::string::npos || text[start] == '#') continue;
      line->clear();
      line->str(text);
      return true;
    }
    return false;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
};

void CheckVertexId(const DataLines& lines, long id, int count, const char* what) {
  if (id < 0 || id >= count)
    lines.Fail(std::string(what) + " " + std::to_string(id) + " out of range [0, " +
               std::to_string(count) + ")");
}

bool AtEnd(std::istringstream& s) {
  std::string rest;
  return !(s >> rest);
}

}  // namespace

void WriteSurfaceMap(const std::string& path, const SurfaceMap& map, int target_vertices,
                     int target_faces) {
  // NaN or a face out of range never reaches a file (the reader would refuse it anyway); the
  // reader's own tolerances on signs and sums are not the writer's concern, hence no tolerance.
  try {
    map.Check(target_faces, std::numeric_limits<double>::infinity());
  } catch (const InputError& e) {
    throw SolveError(path + ": refusing to write an invalid map: " + e.what());
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# libmatch surface map\n"
        << "source_vertices " << map.size() << " target_vertices " << target_vertices
        << " target_faces " << target_faces << "\n";
    char buf[128];
    for (const SurfacePoint& p : map.points()) {
      std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g\n", p.face, p.bary(0), p.bary(1),
                    p.bary(2));
      out << buf;
    }
  });
}

SurfaceMap ReadSurfaceMap(const std::string& path, int source_vertices, int target_vertices,
                          int target_faces) {
  DataLines lines(path);
  std::istringstream s;
  if (!lines.Next(&s)) lines.Fail("empty map file (no counts line)");
  std::string k1, k2, k3;
  long n = -1, m = -1, f = -1;
  if (!(s >> k1 >> n >> k2 >> m >> k3 >> f) || k1 != "source_vertices" || k2 != "target_vertices" ||
      k3 != "target_faces")
    lines.Fail("expected 'source_vertices N target_vertices M target_faces K'");
  if (n != source_vertices || m != target_vertices || f != target_faces)
    lines.Fail("map is for meshes with " + std::to_string(n) + " source vertices, " +
               std::to_string(m) + " target vertices and " + std::to_string(f) +
               " target faces, but the meshes have " + std::to_string(source_vertices) + ", " +
               std::to_string(target_vertices) + " and " + std::to_string(target_faces));
  std::vector<SurfacePoint> points;
  points.reserve(n);
  while (lines.Next(&s)) {
    if (static_cast<long>(points.size()) == n)
      lines.Fail("more rows than source_vertices " + std::to_string(n));
    SurfacePoint p;
    long face;
    if (!(s >> face >> p.bary(0) >> p.bary(1) >> p.bary(2)) || !AtEnd(s))
      lines.Fail("expected 'face b0 b1 b2'");
    CheckVertexId(lines, face, target_faces, "face");
    if (!p.bary.allFinite() || p.bary.minCoeff() < -1e-9)
      lines.Fail("barycentric coordinates must be finite and ≥ 0");
    const double sum = p.bary.sum();
    if (std::abs(sum - 1.0) > 1e-6)
      lines.Fail("barycentric coordinates sum to " + std::to_string(sum) + ", not 1");
    p.face = static_cast<int>(face);
    p.bary = p.bary.cwiseMax(0.0);  // round-off negatives (≥ −1e-9) become 0; values kept otherwise
    points.push_back(p);
  }
  if (static_cast<long>(points.size()) != n)
    throw InputError(path + ": has " + std::to_string(points.size()) + " rows, expected " +
                     std::to_string(n));
  return SurfaceMap(std::move(points));
}

Eigen::VectorXi ReadVertexMap(const std::string& path, int expected_rows, int target_vertices,
                              bool one_based) {
  DataLines lines(path);
  std::istringstream s;
  std::vector<int> ids;
  while (lines.Next(&s)) {
    long id;
    if (!(s >> id) || !AtEnd(s)) lines.Fail("expected one vertex id per line");
    if (one_based) --id;
    CheckVertexId(lines, id, target_vertices,
                  one_based ? "vertex id (1-based, minus 1)" : "vertex id");
    ids.push_back(static_cast<int>(id));
  }
  if (static_cast<int>(ids.size()) != expected_rows)
    throw InputError(path + ": has " + std::to_string(ids.size()) + " rows, expected " +
                     std::to_string(expected_rows) + " (one per source vertex)");
  return Eigen::Map<Eigen::VectorXi>(ids.data(), static_cast<int>(ids.size()));
}

void WriteVertexMap(const std::string& path, const Eigen::VectorXi& map) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    for (int i = 0; i < map.size(); ++i) out << map(i) << "\n";
  });
}

std::vector<int> ReadShrecLandmarks(const std::string& path, int num_vertices) {
  DataLines lines(path);
  std::istringstream s;
  std::vector<int> ids;
  while (lines.Next(&s)) {
    long id;
    double x, y, z;
    if (!(s >> id >> x >> y >> z)) lines.Fail("expected 'vertex_id x y z'");
    CheckVertexId(lines, id, num_vertices, "landmark vertex id");
    ids.push_back(static_cast<int>(id));
  }
  if (ids.empty()) throw InputError(path + ": no landmarks");
  return ids;
}

std::vector<int> ReadFaustVts(const std::string& path, int num_vertices) {
  DataLines lines(path);
  std::istringstream s;
  std::vector<int> ids;
  while (lines.Next(&s)) {
    long id;
    if (!(s >> id) || !AtEnd(s)) lines.Fail("expected one 1-based vertex id per line");
    CheckVertexId(lines, id - 1, num_vertices, "vertex id (1-based, minus 1)");
    ids.push_back(static_cast<int>(id - 1));
  }
  if (ids.empty()) throw InputError(path + ": no vertex ids");
  return ids;
}

std::vector<int> ReadVts(const std::string& path, int num_vertices) {
  DataLines lines(path);
  std::istringstream s;
  if (!lines.Next(&s)) throw InputError(path + ": empty file");
  int columns = 0;
  std::string token;
  while (s >> token) ++columns;
  if (columns == 4) return ReadShrecLandmarks(path, num_vertices);
  if (columns == 1) return ReadFaustVts(path, num_vertices);
  throw InputError(path + ": unrecognised .vts file (expected 1 column, FAUST_r, or 4, SHREC'07)");
}

std::vector<std::pair<int, int>> ReadLandmarkPairs(const std::string& path, int source_vertices,
                                                   int target_vertices) {
  DataLines lines(path);
  std::istringstream s;
  std::vector<std::pair<int, int>> pairs;
  while (lines.Next(&s)) {
    long a, b;
    if (!(s >> a >> b) || !AtEnd(s)) lines.Fail("expected 'source_vertex target_vertex'");
    CheckVertexId(lines, a, source_vertices, "source vertex");
    CheckVertexId(lines, b, target_vertices, "target vertex");
    pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }
  if (pairs.empty()) throw InputError(path + ": no landmark pairs");
  return pairs;
}

SurfaceMap ReadAnyMap(const std::string& path, int source_vertices, int target_vertices,
                      const Faces& target_faces, bool one_based) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open map file " + path);
  std::string line;
  while (std::getline(in, line) && line.empty()) {
  }
  if (line.find("libmatch surface map") != std::string::npos)
    return ReadSurfaceMap(path, source_vertices, target_vertices,
                          static_cast<int>(target_faces.rows()));
  return SurfaceMap::FromVertexMap(ReadVertexMap(path, source_vertices, target_vertices, one_based),
                                   target_faces);
}

}  // namespace libmatch

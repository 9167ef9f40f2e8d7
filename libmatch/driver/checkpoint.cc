#include "libmatch/driver/checkpoint.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

void WriteVertices(std::ostream& out, const char* name, const Vertices& V) {
  out << name << " " << V.rows() << "\n";
  char buf[96];
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", V(i, 0), V(i, 1), V(i, 2));
    out << buf;
  }
}

void WriteMap(std::ostream& out, const char* name, const SurfaceMap& map) {
  out << name << " " << map.size() << "\n";
  char buf[128];
  for (const SurfacePoint& p : map.points()) {
    std::snprintf(buf, sizeof buf, "%d %.17g %.17g %.17g\n", p.face, p.bary(0), p.bary(1),
                  p.bary(2));
    out << buf;
  }
}

class Parser {
 public:
  explicit Parser(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError(path + ": cannot open checkpoint");
  }
  template <typename T>
  T Field(const std::string& name) {
    std::string key;
    T value;
    if (!(in_ >> key >> value) || key != name) Fail("expected '" + name + "'");
    return value;
  }
  double Number(const std::string& name) {
    double value;
    if (!(in_ >> value)) Fail("expected a second number after '" + name + "'");
    return value;
  }
  Vertices ReadVertices(const std::string& name, int expected) {
    const int n = Field<int>(name);
    if (n != expected)
      Fail(name + " has " + std::to_string(n) + " rows, expected " + std::to_string(expected));
    Vertices V(n, 3);
    for (int i = 0; i < n; ++i)
      if (!(in_ >> V(i, 0) >> V(i, 1) >> V(i, 2))) Fail("truncated " + name);
    if (!V.allFinite()) Fail(name + " has a NaN or infinite coordinate");
    return V;
  }
  // Rows on the `faces` faces of the other mesh, as ReadSurfaceMap checks them.
  SurfaceMap ReadMap(const std::string& name, int expected, int faces) {
    const int n = Field<int>(name);
    if (n != expected)
      Fail(name + " has " + std::to_string(n) + " rows, expected " + std::to_string(expected));
    std::vector<SurfacePoint> points(n);
    for (int i = 0; i < n; ++i) {
      SurfacePoint& p = points[i];
      if (!(in_ >> p.face >> p.bary(0) >> p.bary(1) >> p.bary(2))) Fail("truncated " + name);
      if (p.face < 0 || p.face >= faces || !p.bary.allFinite() || p.bary.minCoeff() < -1e-9 ||
          std::abs(p.bary.sum() - 1) > 1e-6)
        Fail(name + " row " + std::to_string(i) + " is not a point of a face in [0, " +
             std::to_string(faces) + ")");
    }
    return SurfaceMap(std::move(points));
  }
  void ExpectEnd() {
    std::string rest;
    if (in_ >> rest) Fail("unexpected '" + rest + "' after the last row");
  }
  [[noreturn]] void Fail(const std::string& what) {
    throw InputError(path_ + ": bad checkpoint: " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
};

}  // namespace

uint64_t Fingerprint(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

void SaveCheckpoint(const std::string& path, const MatchState& s, uint64_t config_fingerprint,
                    int level) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    char buf[64], radii[96];
    std::snprintf(buf, sizeof buf, "%.17g", s.last_energy);
    std::snprintf(radii, sizeof radii, "%.17g %.17g", s.radius_forward, s.radius_backward);
    out << "libmatch_checkpoint " << (level > 0 ? 3 : 2) << "\n"
        << "config_fingerprint " << config_fingerprint << "\n";
    if (level > 0) out << "level " << level << "\n";
    out << "iteration " << s.iteration << "\n"
        << "last_energy " << buf << "\n"
        << "small_decrease_streak " << s.small_decrease_streak << "\n"
        << "failed_step_streak " << s.failed_step_streak << "\n"
        << "trust_region_radii " << radii << "\n";
    WriteVertices(out, "Y", s.Y);
    WriteVertices(out, "Ytilde", s.Ytilde);
    WriteMap(out, "P", s.P);
    WriteMap(out, "Q", s.Q);
  });
}

namespace {

// The header: format, fingerprint and (format 3) level; returns the level.
int ReadHeader(Parser& p, uint64_t config_fingerprint) {
  const int version = p.Field<int>("libmatch_checkpoint");
  if (version != 2 && version != 3) p.Fail("unknown version");
  if (p.Field<uint64_t>("config_fingerprint") != config_fingerprint)
    p.Fail("it was written with a different configuration; remove it or run without --resume");
  if (version == 2) return 0;
  const int level = p.Field<int>("level");
  if (level < 1) p.Fail("level must be >= 1 in format 3");
  return level;
}

}  // namespace

int CheckpointLevel(const std::string& path, uint64_t config_fingerprint) {
  Parser p(path);
  return ReadHeader(p, config_fingerprint);
}

MatchState LoadCheckpoint(const std::string& path, uint64_t config_fingerprint, int source_vertices,
                          int source_faces, int target_vertices, int target_faces) {
  Parser p(path);
  ReadHeader(p, config_fingerprint);
  MatchState s;
  s.iteration = p.Field<int>("iteration");
  s.last_energy = p.Field<double>("last_energy");
  s.small_decrease_streak = p.Field<int>("small_decrease_streak");
  s.failed_step_streak = p.Field<int>("failed_step_streak");
  s.radius_forward = p.Field<double>("trust_region_radii");
  s.radius_backward = p.Number("trust_region_radii");
  if (s.iteration < 0 || s.small_decrease_streak < 0 || s.failed_step_streak < 0 ||
      !std::isfinite(s.last_energy) ||
      !(s.radius_forward >= 0 && s.radius_backward >= 0 && std::isfinite(s.radius_forward) &&
        std::isfinite(s.radius_backward)))
    p.Fail("negative counters, or a non-finite energy or radius");
  s.Y = p.ReadVertices("Y", source_vertices);
  // The injective model stores no Ỹ and Q (0 rows).
  s.Ytilde = p.ReadVertices("Ytilde", target_vertices);
  s.P = p.ReadMap("P", source_vertices, target_faces);
  s.Q = p.ReadMap("Q", target_vertices, source_faces);
  p.ExpectEnd();
  return s;
}

}  // namespace libmatch

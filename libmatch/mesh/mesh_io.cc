#include "libmatch/mesh/mesh_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"

namespace libmatch {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : Lower(path.substr(dot + 1));
}

// Line reader that strips '\r', tracks line numbers and formats errors as "path:line: what".
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& path) : in_(in), path_(path) {}
  bool Next(std::string* line) {
    if (!std::getline(in_, *line)) return false;
    ++line_no_;
    if (!line->empty() && line->back() == '\r') line->pop_back();
    // A UTF-8 byte-order mark (some Windows editors write one) is not part of the first line.
    if (line_no_ == 1 && line->compare(0, 3, "\xEF\xBB\xBF") == 0) line->erase(0, 3);
    return true;
  }
  // Next line that is neither empty nor a '#' comment.
  bool NextContent(std::string* line) {
    while (Next(line)) {
      const size_t start = line->find_first_not_of(" \t");
      if (start == std::string::npos || (*line)[start] == '#') continue;
      return true;
    }
    return false;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  int line() const { return line_no_; }
  const std::string& path() const { return path_; }

 private:
  std::istream& in_;
  const std::string& path_;
  int line_no_ = 0;
};

struct FaceBuilder {
  std::vector<Eigen::Vector3i> faces;
  bool triangulate = false;
  bool keep_polygons = false;  // collect `polygons` as read instead of triangles
  std::vector<std::vector<int>> polygons;
  // Adds polygon `poly`; returns an error message or "".
  std::string Add(const std::vector<int>& poly) {
    if (poly.size() < 3) return "face has " + std::to_string(poly.size()) + " corners (need 3)";
    if (keep_polygons) {
      polygons.push_back(poly);
      return "";
    }
    if (poly.size() > 3 && !triangulate)
      return "face has " + std::to_string(poly.size()) +
             " corners; only triangles are accepted (ask for triangulation explicitly to split "
             "polygons)";
    for (size_t k = 1; k + 1 < poly.size(); ++k) faces.emplace_back(poly[0], poly[k], poly[k + 1]);
    return "";
  }
};

void CheckFinite(const Eigen::Vector3d& p, const LineReader& reader, int index) {
  if (!p.allFinite())
    reader.Fail("vertex " + std::to_string(index) + " has a NaN or infinite coordinate");
}

MeshData Assemble(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f,
                  const std::string& path) {
  if (v.empty()) throw InputError(path + ": file contains no vertices");
  if (f.empty()) throw InputError(path + ": file contains no faces");
  MeshData m;
  m.V.resize(static_cast<int>(v.size()), 3);
  m.F.resize(static_cast<int>(f.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = v[i].transpose();
  for (size_t i = 0; i < f.size(); ++i) m.F.row(i) = f[i].transpose();
  return m;
}

bool ParseDouble(const std::string& token, double* value) { return TryParseDouble(token, value); }

bool ParseInt(const std::string& token, long long* value) { return TryParseInteger(token, value); }

std::string FormatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// The largest element count a header may announce: beyond what an int index can address.
constexpr long long kMaxCount = std::numeric_limits<int>::max();

// ---------------------------------------------------------------- OFF
// Reads the vertices and hands every face to `faces`.
std::vector<Eigen::Vector3d> ReadOff(std::istream& in, const std::string& path,
                                     FaceBuilder& faces) {
  LineReader reader(in, path);
  std::string line;
  if (!reader.NextContent(&line)) throw InputError(path + ": empty file");
  std::istringstream header(line);
  std::string magic;
  header >> magic;
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF")
    reader.Fail("expected 'OFF' header, found '" + magic + "'");
  long long nv = -1, nf = -1;
  std::string count_text[2];
  if (!(header >> count_text[0] >> count_text[1])) {
    if (!reader.NextContent(&line)) reader.Fail("missing vertex/face counts");
    std::istringstream counts(line);
    if (!(counts >> count_text[0] >> count_text[1]))
      reader.Fail("cannot read vertex and face counts");
  }
  if (!ParseInt(count_text[0], &nv) || !ParseInt(count_text[1], &nf) || nv < 0 || nf < 0 ||
      nv > kMaxCount || nf > kMaxCount)
    reader.Fail("vertex and face counts must be integers in [0, " + std::to_string(kMaxCount) +
                "], got '" + count_text[0] + "' and '" + count_text[1] + "'");
  std::vector<Eigen::Vector3d> v;
  v.reserve(static_cast<size_t>(
      std::min<long long>(nv, 1 << 20)));  // the file may be shorter than it says
  for (long long i = 0; i < nv; ++i) {
    if (!reader.NextContent(&line))
      reader.Fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                  " vertices");
    std::istringstream s(line);
    std::string tok[3];
    Eigen::Vector3d p;
    if (!(s >> tok[0] >> tok[1] >> tok[2]))
      reader.Fail("vertex " + std::to_string(i) + ": need 3 coordinates");
    for (int k = 0; k < 3; ++k)
      if (!ParseDouble(tok[k], &p(k)))
        reader.Fail("vertex " + std::to_string(i) + ": '" + tok[k] + "' is not a number");
    CheckFinite(p, reader, static_cast<int>(i));
    v.push_back(p);
  }
  // When the header's vertex count is too small, the first "face" is really a vertex.
  const std::string header_hint = " (the header announces " + std::to_string(nv) +
                                  " vertices and " + std::to_string(nf) +
                                  " faces; do the counts match the file?)";
  for (long long i = 0; i < nf; ++i) {
    if (!reader.NextContent(&line))
      reader.Fail("file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces");
    std::istringstream s(line);
    std::string count;
    long long n = 0;
    s >> count;
    if (!ParseInt(count, &n) || n < 0 || n > 1000000)
      reader.Fail("face " + std::to_string(i) + ": '" + count + "' is not a corner count" +
                  header_hint);
    std::vector<int> poly;
    for (long long k = 0; k < n; ++k) {
      std::string token;
      long long id;
      if (!(s >> token) || !ParseInt(token, &id))
        reader.Fail("face " + std::to_string(i) + ": expected " + std::to_string(n) +
                    " integer vertex ids" + header_hint);
      if (id < 0 || id >= nv)
        reader.Fail("face " + std::to_string(i) + ": vertex id " + std::to_string(id) +
                    " out of range [0, " + std::to_string(nv) + ")");
      poly.push_back(static_cast<int>(id));
    }
    const std::string error = faces.Add(poly);
    if (!error.empty())
      reader.Fail("face " + std::to_string(i) + ": " + error + (n < 3 ? header_hint : ""));
  }
  if (reader.NextContent(&line))
    reader.Fail("unexpected content after the last of the " + std::to_string(nf) + " faces" +
                header_hint);
  return v;
}

// ---------------------------------------------------------------- OBJ
// Reads the vertices and hands every face to `faces`.
std::vector<Eigen::Vector3d> ReadObj(std::istream& in, const std::string& path,
                                     FaceBuilder& faces) {
  LineReader reader(in, path);
  std::string line;
  std::vector<Eigen::Vector3d> v;
  std::vector<std::pair<std::vector<long>, int>> pending;  // raw ids, line number
  while (reader.Next(&line)) {
    std::istringstream s(line);
    std::string tag;
    if (!(s >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      std::string tok[3];
      Eigen::Vector3d p;
      if (!(s >> tok[0] >> tok[1] >> tok[2])) reader.Fail("vertex needs 3 coordinates");
      for (int k = 0; k < 3; ++k)
        if (!ParseDouble(tok[k], &p(k))) reader.Fail("'" + tok[k] + "' is not a number");
      CheckFinite(p, reader, static_cast<int>(v.size()));
      v.push_back(p);
    } else if (tag == "f") {
      std::vector<int> poly;
      std::string corner;
      while (s >> corner) {
        long long id;
        const std::string first = corner.substr(0, corner.find('/'));
        if (!ParseInt(first, &id) || id == 0) reader.Fail("bad face corner '" + corner + "'");
        // OBJ ids are 1-based; negative ids count back from the last vertex read so far.
        const long long count = static_cast<long long>(v.size());
        if (id < -count || id > count)
          reader.Fail("face corner '" + corner + "' refers to vertex " + std::to_string(id) +
                      " but only " + std::to_string(v.size()) + " vertices precede it");
        const long long zero_based = id > 0 ? id - 1 : count + id;
        if (zero_based < 0 || zero_based >= count)
          reader.Fail("face corner '" + corner + "' refers to vertex " + std::to_string(id) +
                      " but only " + std::to_string(v.size()) + " vertices precede it");
        poly.push_back(static_cast<int>(zero_based));
      }
      const std::string error = faces.Add(poly);
      if (!error.empty()) reader.Fail(error);
    }
    // vt, vn, o, g, s, usemtl, mtllib, l: not needed for geometry.
  }
  if (reader.line() == 0) throw InputError(path + ": empty file");
  return v;
}

// ---------------------------------------------------------------- PLY
enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

struct PlyProperty {
  std::string name, type, list_count_type;  // list_count_type empty for scalars
};
struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

int PlyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

class PlyBinary {
 public:
  PlyBinary(std::istream& in, bool big, const std::string& path)
      : in_(in), big_(big), path_(path) {}
  double Read(const std::string& type, const std::string& where) {
    const int size = PlyTypeSize(type);
    unsigned char buf[8];
    if (!in_.read(reinterpret_cast<char*>(buf), size))
      throw InputError(path_ + ": truncated binary PLY (file ends in " + where + ")");
    const uint16_t one = 1;
    const bool host_little = *reinterpret_cast<const unsigned char*>(&one) == 1;
    if (big_ == host_little) std::reverse(buf, buf + size);
    if (type == "char" || type == "int8") return As<int8_t>(buf);
    if (type == "uchar" || type == "uint8") return As<uint8_t>(buf);
    if (type == "short" || type == "int16") return As<int16_t>(buf);
    if (type == "ushort" || type == "uint16") return As<uint16_t>(buf);
    if (type == "int" || type == "int32") return As<int32_t>(buf);
    if (type == "uint" || type == "uint32") return As<uint32_t>(buf);
    if (type == "float" || type == "float32") return As<float>(buf);
    return As<double>(buf);
  }

 private:
  // The bytes at buf (already in host order) as a T; memcpy, as buf need not be aligned for T.
  template <typename T>
  static double As(const unsigned char* buf) {
    T x;
    std::memcpy(&x, buf, sizeof(T));
    return static_cast<double>(x);
  }

  std::istream& in_;
  bool big_;
  const std::string& path_;
};

// Reads the vertices and hands every face to `faces`.
std::vector<Eigen::Vector3d> ReadPly(std::istream& in, const std::string& path,
                                     FaceBuilder& faces) {
  LineReader reader(in, path);
  std::string line;
  if (!reader.Next(&line)) throw InputError(path + ": empty file");
  if (line != "ply") reader.Fail("expected 'ply' magic line");
  PlyFormat format = PlyFormat::kAscii;
  bool have_format = false;
  std::vector<PlyElement> elements;
  while (true) {
    if (!reader.Next(&line)) reader.Fail("header has no end_header line");
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "end_header") break;
    if (word == "comment" || word == "obj_info" || word.empty()) continue;
    if (word == "format") {
      std::string f;
      s >> f;
      if (f == "ascii")
        format = PlyFormat::kAscii;
      else if (f == "binary_little_endian")
        format = PlyFormat::kBinaryLittle;
      else if (f == "binary_big_endian")
        format = PlyFormat::kBinaryBig;
      else
        reader.Fail("unknown PLY format '" + f + "'");
      have_format = true;
    } else if (word == "element") {
      PlyElement e;
      std::string count;
      long long n = -1;
      if (!(s >> e.name >> count) || !ParseInt(count, &n) || n < 0 || n > kMaxCount)
        reader.Fail("malformed element line (expected 'element NAME COUNT', COUNT in [0, " +
                    std::to_string(kMaxCount) + "])");
      e.count = static_cast<long>(n);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) reader.Fail("property before any element");
      PlyProperty p;
      s >> p.type;
      if (p.type == "list") s >> p.list_count_type >> p.type;
      s >> p.name;
      if (PlyTypeSize(p.type) == 0 ||
          (!p.list_count_type.empty() && PlyTypeSize(p.list_count_type) == 0))
        reader.Fail("unknown property type in '" + line + "'");
      elements.back().properties.push_back(p);
    } else {
      reader.Fail("unexpected header line '" + line + "'");
    }
  }
  if (!have_format) reader.Fail("header has no format line");

  std::vector<Eigen::Vector3d> v;
  PlyBinary binary(in, format == PlyFormat::kBinaryBig, path);
  long num_vertices = 0;
  for (const PlyElement& e : elements)
    if (e.name == "vertex") num_vertices = e.count;

  for (const PlyElement& e : elements) {
    int xyz[3] = {-1, -1, -1};
    int face_list = -1;
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const std::string& n = e.properties[k].name;
      if (n == "x") xyz[0] = static_cast<int>(k);
      if (n == "y") xyz[1] = static_cast<int>(k);
      if (n == "z") xyz[2] = static_cast<int>(k);
      if ((n == "vertex_indices" || n == "vertex_index") &&
          !e.properties[k].list_count_type.empty())
        face_list = static_cast<int>(k);
    }
    if (e.name == "vertex" && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      throw InputError(path + ": PLY vertex element lacks x, y or z");
    if (e.name == "face" && face_list < 0)
      throw InputError(path + ": PLY face element lacks a vertex_indices list");
    for (long i = 0; i < e.count; ++i) {
      const std::string where = e.name + " " + std::to_string(i);
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      std::vector<int> poly;
      std::istringstream ascii_line;
      if (format == PlyFormat::kAscii) {
        if (!reader.NextContent(&line))
          reader.Fail("file ends in " + where + " of " + std::to_string(e.count));
        ascii_line.str(line);
      }
      auto read_value = [&](const std::string& type) -> double {
        if (format != PlyFormat::kAscii) return binary.Read(type, where);
        std::string tok;
        double value;
        if (!(ascii_line >> tok)) reader.Fail(where + ": too few values");
        if (!ParseDouble(tok, &value)) reader.Fail(where + ": '" + tok + "' is not a number");
        return value;
      };
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        if (prop.list_count_type.empty()) {
          const double value = read_value(prop.type);
          for (int c = 0; c < 3; ++c)
            if (static_cast<int>(k) == xyz[c]) p(c) = value;
        } else {
          const double n = read_value(prop.list_count_type);
          if (!(n >= 0 && n <= 1e6 && n == std::floor(n)))
            throw InputError(path + ": " + where + ": bad list length");
          for (int c = 0; c < static_cast<int>(n); ++c) {
            const double id = read_value(prop.type);
            if (static_cast<int>(k) == face_list) {
              if (!(id >= 0 && id < num_vertices && id == std::floor(id)))
                throw InputError(path + ": " + where + ": vertex id " + FormatNumber(id) +
                                 " out of range [0, " + std::to_string(num_vertices) + ")");
              poly.push_back(static_cast<int>(id));
            }
          }
        }
      }
      if (e.name == "vertex") {
        if (!p.allFinite())
          throw InputError(path + ": " + where + " has a NaN or infinite coordinate");
        v.push_back(p);
      } else if (e.name == "face") {
        const std::string error = faces.Add(poly);
        if (!error.empty()) throw InputError(path + ": " + where + ": " + error);
      }
    }
  }
  return v;
}

// ---------------------------------------------------------------- writers
void WriteOff(std::ostream& out, const Vertices& V, const Faces& F) {
  out << "OFF\n" << V.rows() << " " << F.rows() << " 0\n";
  char buf[96];
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", V(i, 0), V(i, 1), V(i, 2));
    out << buf;
  }
  for (int f = 0; f < F.rows(); ++f)
    out << "3 " << F(f, 0) << " " << F(f, 1) << " " << F(f, 2) << "\n";
}

void WriteObj(std::ostream& out, const Vertices& V, const Faces& F) {
  char buf[100];
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", V(i, 0), V(i, 1), V(i, 2));
    out << buf;
  }
  for (int f = 0; f < F.rows(); ++f)
    out << "f " << F(f, 0) + 1 << " " << F(f, 1) + 1 << " " << F(f, 2) + 1 << "\n";
}

void WritePly(std::ostream& out, const Vertices& V, const Faces& F, bool binary) {
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
      << "comment written by libmatch\n"
      << "element vertex " << V.rows()
      << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << F.rows() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (binary) {
    // Assumes a little-endian host (x86, ARM): written as stored.
    for (int i = 0; i < V.rows(); ++i)
      for (int k = 0; k < 3; ++k) out.write(reinterpret_cast<const char*>(&V(i, k)), 8);
    for (int f = 0; f < F.rows(); ++f) {
      const unsigned char n = 3;
      out.write(reinterpret_cast<const char*>(&n), 1);
      for (int k = 0; k < 3; ++k) {
        const int32_t id = F(f, k);
        out.write(reinterpret_cast<const char*>(&id), 4);
      }
    }
    return;
  }
  char buf[96];
  for (int i = 0; i < V.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", V(i, 0), V(i, 1), V(i, 2));
    out << buf;
  }
  for (int f = 0; f < F.rows(); ++f)
    out << "3 " << F(f, 0) << " " << F(f, 1) << " " << F(f, 2) << "\n";
}

std::vector<Eigen::Vector3d> ReadAny(const std::string& path, FaceBuilder& faces) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  const std::string ext = Extension(path);
  if (ext == "off") return ReadOff(in, path, faces);
  if (ext == "obj") return ReadObj(in, path, faces);
  if (ext == "ply") return ReadPly(in, path, faces);
  throw InputError(path + ": unknown mesh format '." + ext + "' (expected .off, .obj or .ply)");
}

}  // namespace

MeshData ReadMesh(const std::string& path, const ReadOptions& options) {
  FaceBuilder faces;
  faces.triangulate = options.triangulate;
  const std::vector<Eigen::Vector3d> v = ReadAny(path, faces);
  return Assemble(v, faces.faces, path);
}

PolygonMeshData ReadPolygonMesh(const std::string& path) {
  FaceBuilder faces;
  faces.keep_polygons = true;
  const std::vector<Eigen::Vector3d> v = ReadAny(path, faces);
  if (v.empty()) throw InputError(path + ": file contains no vertices");
  if (faces.polygons.empty()) throw InputError(path + ": file contains no faces");
  PolygonMeshData m;
  m.V.resize(static_cast<int>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(i) = v[i].transpose();
  m.faces = std::move(faces.polygons);
  return m;
}

void WritePolygonMesh(const std::string& path, const Vertices& V,
                      const std::vector<std::vector<int>>& faces) {
  const std::string ext = Extension(path);
  if (ext != "off" && ext != "obj")
    throw InputError(path + ": polygon meshes are written as .off or .obj, not '." + ext + "'");
  for (const std::vector<int>& face : faces)
    for (int id : face)
      if (id < 0 || id >= V.rows())
        throw InputError(path + ": a face refers to vertex " + std::to_string(id) + " of " +
                         std::to_string(V.rows()));
  WriteFileAtomically(path, [&](std::ostream& out) {
    const bool off = ext == "off";
    char buf[100];
    if (off) out << "OFF\n" << V.rows() << " " << faces.size() << " 0\n";
    for (int i = 0; i < V.rows(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.17g %.17g %.17g\n", off ? "" : "v ", V(i, 0), V(i, 1),
                    V(i, 2));
      out << buf;
    }
    for (const std::vector<int>& face : faces) {
      out << (off ? std::to_string(face.size()) : std::string("f"));
      for (int id : face) out << " " << (off ? id : id + 1);
      out << "\n";
    }
  });
}

void WriteMesh(const std::string& path, const Vertices& V, const Faces& F, bool binary_ply) {
  const std::string ext = Extension(path);
  if (ext != "off" && ext != "obj" && ext != "ply")
    throw InputError(path + ": unknown mesh format '." + ext + "' (expected .off, .obj or .ply)");
  WriteFileAtomically(
      path,
      [&](std::ostream& out) {
        if (ext == "off")
          WriteOff(out, V, F);
        else if (ext == "obj")
          WriteObj(out, V, F);
        else
          WritePly(out, V, F, binary_ply);
      },
      /*binary=*/true);
}

}  // namespace libmatch

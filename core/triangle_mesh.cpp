#include "core/triangle_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace icesim::core {

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const Triangle& tri = triangles_[t];
    for (std::uint32_t i : tri) {
      if (i >= vertices_.size()) {
        throw InputError("triangle mesh: triangle " + std::to_string(t) + " refers to vertex " +
                         std::to_string(i) + " but the mesh has " +
                         std::to_string(vertices_.size()) + " vertices");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InputError("triangle mesh: triangle " + std::to_string(t) +
                       " repeats a vertex (expected three distinct vertices)");
    }
  }
}

Vec3 TriangleMesh::triangle_normal(std::size_t t) const {
  const Triangle& tri = triangles_[t];
  const Vec3 n =
      (vertices_[tri[1]] - vertices_[tri[0]]).cross(vertices_[tri[2]] - vertices_[tri[0]]);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

double TriangleMesh::triangle_area_m2(std::size_t t) const {
  const Triangle& tri = triangles_[t];
  return 0.5 * (vertices_[tri[1]] - vertices_[tri[0]])
                   .cross(vertices_[tri[2]] - vertices_[tri[0]])
                   .norm();
}

std::vector<Vec3> TriangleMesh::normals() const {
  std::vector<Vec3> out(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) out[t] = triangle_normal(t);
  return out;
}

std::vector<double> TriangleMesh::triangle_areas_m2() const {
  std::vector<double> out(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); ++t) out[t] = triangle_area_m2(t);
  return out;
}

double TriangleMesh::surface_area_m2() const {
  double a = 0.0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) a += triangle_area_m2(t);
  return a;
}

bool TriangleMesh::is_closed() const {
  // Each directed edge must appear once and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& tri : triangles_) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{tri[k], tri[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.find({edge.second, edge.first}) == directed.end()) return false;
  }
  return !triangles_.empty();
}

namespace {
// Eberly, "Polyhedral Mass Properties (Revisited)", 2002 (after Mirtich 1996): per-axis
// subexpressions of the surface integrals of x, x^2, x^3 and the mixed terms over a triangle.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  Sub s;
  const double t0 = w0 + w1;
  s.f1 = t0 + w2;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}
}  // namespace

MeshMassProperties TriangleMesh::mass_properties() const {
  MeshMassProperties out;
  if (vertices_.empty()) return out;
  // Integrate about the bounding-box centre to keep the cubic terms well conditioned.
  Vec3 lo = vertices_[0], hi = vertices_[0];
  for (const Vec3& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 ref = 0.5 * (lo + hi);
  // integral order: 1, x, y, z, x^2, y^2, z^2, xy, yz, zx (Eberly 2002, section 3).
  double in[10] = {};
  for (const Triangle& tri : triangles_) {
    const Vec3 p0 = vertices_[tri[0]] - ref;
    const Vec3 p1 = vertices_[tri[1]] - ref;
    const Vec3 p2 = vertices_[tri[2]] - ref;
    const Vec3 d = (p1 - p0).cross(p2 - p0);  // twice the area times the outward normal
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  constexpr double mult[10] = {1.0 / 6,  1.0 / 24, 1.0 / 24,  1.0 / 24,  1.0 / 60,
                               1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= mult[i];
  const double vol = in[0];
  out.volume_m3 = vol;
  if (vol == 0.0) return out;
  const Vec3 c(in[1] / vol, in[2] / vol, in[3] / vol);
  out.centroid_m = ref + c;
  // Parallel-axis shift to the centroid (Eberly 2002, end of section 3).
  Mat3& J = out.inertia_per_density_m5;
  J(0, 0) = in[5] + in[6] - vol * (c.y() * c.y() + c.z() * c.z());
  J(1, 1) = in[4] + in[6] - vol * (c.z() * c.z() + c.x() * c.x());
  J(2, 2) = in[4] + in[5] - vol * (c.x() * c.x() + c.y() * c.y());
  J(0, 1) = J(1, 0) = -(in[7] - vol * c.x() * c.y());
  J(1, 2) = J(2, 1) = -(in[8] - vol * c.y() * c.z());
  J(0, 2) = J(2, 0) = -(in[9] - vol * c.z() * c.x());
  return out;
}

TriangleMesh TriangleMesh::translated(const Vec3& offset) const {
  TriangleMesh m = *this;
  for (Vec3& v : m.vertices_) v += offset;
  return m;
}

// ---------------------------------------------------------------------------------------------
// Reading

namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path.string() + ": cannot open mesh file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b) out.push_back(line.substr(b, i - b));
  }
  return out;
}

bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

// Merges exactly coincident vertices (STL stores every facet's corners separately).
class VertexWelder {
 public:
  std::uint32_t add(const Vec3& v) {
    const auto [it, inserted] =
        index_.try_emplace({v.x(), v.y(), v.z()}, static_cast<std::uint32_t>(vertices_.size()));
    if (inserted) vertices_.push_back(v);
    return it->second;
  }
  std::vector<Vec3> take() { return std::move(vertices_); }

 private:
  std::map<std::array<double, 3>, std::uint32_t> index_;
  std::vector<Vec3> vertices_;
};

std::string where(const std::filesystem::path& path, std::size_t line) {
  return path.string() + ":" + std::to_string(line) + ": ";
}

TriangleMesh read_stl_binary(const std::filesystem::path& path, const std::string& data) {
  const auto u32 = [&](std::size_t off) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(data[off])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(data[off + 1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(data[off + 2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(data[off + 3])) << 24;
  };
  const std::uint32_t count = u32(80);
  VertexWelder welder;
  std::vector<TriangleMesh::Triangle> tris;
  tris.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t base = 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip the normal
    TriangleMesh::Triangle tri;
    for (int k = 0; k < 3; ++k) {
      Vec3 v;
      for (int a = 0; a < 3; ++a) {
        v[a] = static_cast<double>(std::bit_cast<float>(u32(base + 12 * k + 4 * a)));
        if (!std::isfinite(v[a])) {
          throw InputError(path.string() + ": binary STL facet " + std::to_string(t) +
                           ": expected finite vertex coordinates");
        }
      }
      tri[k] = welder.add(v);
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      throw InputError(path.string() + ": binary STL facet " + std::to_string(t) +
                       ": expected three distinct vertices");
    }
    tris.push_back(tri);
  }
  return TriangleMesh(welder.take(), std::move(tris));
}

TriangleMesh read_stl_ascii(const std::filesystem::path& path, const std::string& data) {
  VertexWelder welder;
  std::vector<TriangleMesh::Triangle> tris;
  enum class State { kSolid, kFacet, kLoop, kEndLoop, kEndFacet, kDone } state = State::kSolid;
  bool started = false;
  int nvert = 0;
  TriangleMesh::Triangle tri{};
  std::size_t line_no = 0, facet_line = 0;
  std::istringstream in(data);
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    const auto tok = split_ws(line);
    if (tok.empty()) continue;
    const std::string_view key = tok[0];
    const auto fail = [&](const std::string& expected) {
      throw InputError(where(path, line_no) + "expected " + expected + ", got '" +
                       std::string(line) + "'");
    };
    if (!started) {
      if (key != "solid") fail("'solid <name>'");
      started = true;
      continue;
    }
    switch (state) {
      case State::kSolid:
        if (key == "endsolid") {
          state = State::kDone;
          break;
        }
        if (key != "facet" || tok.size() != 5 || tok[1] != "normal")
          fail("'facet normal nx ny nz'");
        for (int a = 0; a < 3; ++a) {
          double v;
          if (!parse_double(tok[2 + a], v)) fail("'facet normal nx ny nz' with numbers");
        }
        facet_line = line_no;
        state = State::kFacet;
        break;
      case State::kFacet:
        if (key != "outer" || tok.size() != 2 || tok[1] != "loop") fail("'outer loop'");
        nvert = 0;
        state = State::kLoop;
        break;
      case State::kLoop: {
        if (key != "vertex" || tok.size() != 4) fail("'vertex x y z'");
        Vec3 v;
        for (int a = 0; a < 3; ++a) {
          if (!parse_double(tok[1 + a], v[a])) fail("'vertex x y z' with three finite numbers");
        }
        tri[nvert++] = welder.add(v);
        if (nvert == 3) state = State::kEndLoop;
        break;
      }
      case State::kEndLoop:
        if (key != "endloop") fail("'endloop' after three vertices (only triangles are allowed)");
        state = State::kEndFacet;
        break;
      case State::kEndFacet:
        if (key != "endfacet") fail("'endfacet'");
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
          throw InputError(where(path, facet_line) +
                           "facet has coincident vertices (expected a non-degenerate triangle)");
        }
        tris.push_back(tri);
        state = State::kSolid;
        break;
      case State::kDone:
        fail("nothing after 'endsolid'");
    }
  }
  if (state != State::kDone) {
    throw InputError(where(path, line_no) + "unexpected end of file (expected 'endsolid')");
  }
  if (tris.empty()) throw InputError(path.string() + ": STL file has no facets");
  return TriangleMesh(welder.take(), std::move(tris));
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path) {
  const std::string data = read_all(path);
  if (data.size() >= 84) {
    const std::size_t count = static_cast<unsigned char>(data[80]) |
                              static_cast<std::size_t>(static_cast<unsigned char>(data[81])) << 8 |
                              static_cast<std::size_t>(static_cast<unsigned char>(data[82])) << 16 |
                              static_cast<std::size_t>(static_cast<unsigned char>(data[83])) << 24;
    if (84 + 50 * count == data.size()) {
      if (count == 0) throw InputError(path.string() + ": binary STL file has no facets");
      return read_stl_binary(path, data);
    }
  }
  std::size_t first = data.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && data.compare(first, 5, "solid") == 0) {
    return read_stl_ascii(path, data);
  }
  throw InputError(path.string() +
                   ": not an STL file (expected ASCII starting with 'solid' or binary of 84 + 50 "
                   "n bytes, got " +
                   std::to_string(data.size()) + " bytes)");
}

TriangleMesh read_obj(const std::filesystem::path& path) {
  const std::string data = read_all(path);
  std::vector<Vec3> verts;
  std::vector<TriangleMesh::Triangle> tris;
  std::istringstream in(data);
  std::string line;
  std::size_t line_no = 0;
  std::vector<long> face;
  while (std::getline(in, line)) {
    ++line_no;
    const auto tok = split_ws(line);
    if (tok.empty() || tok[0].front() == '#') continue;
    const auto fail = [&](const std::string& expected) {
      throw InputError(where(path, line_no) + "expected " + expected + ", got '" +
                       std::string(line) + "'");
    };
    if (tok[0] == "v") {
      if (tok.size() != 4 && tok.size() != 5) fail("'v x y z'");
      Vec3 v;
      for (int a = 0; a < 3; ++a) {
        if (!parse_double(tok[1 + a], v[a])) fail("'v x y z' with three finite numbers");
      }
      verts.push_back(v);
    } else if (tok[0] == "f") {
      if (tok.size() < 4) fail("a face with at least three vertices");
      face.clear();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        const std::string_view s = tok[k].substr(0, tok[k].find('/'));  // v/vt/vn -> v
        long idx = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), idx);
        if (ec != std::errc() || p != s.data() + s.size() || idx == 0) {
          fail("vertex indices (1-based integers, negative counting back)");
        }
        // OBJ indices are 1-based; negative ones count back from the latest vertex.
        const long resolved = idx > 0 ? idx - 1 : static_cast<long>(verts.size()) + idx;
        if (resolved < 0 || resolved >= static_cast<long>(verts.size())) {
          fail("indices of vertices defined above (" + std::to_string(verts.size()) + " so far)");
        }
        face.push_back(resolved);
      }
      // Fan triangulation of a (convex) polygonal face.
      for (std::size_t k = 1; k + 1 < face.size(); ++k) {
        const TriangleMesh::Triangle tri{static_cast<std::uint32_t>(face[0]),
                                         static_cast<std::uint32_t>(face[k]),
                                         static_cast<std::uint32_t>(face[k + 1])};
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
          fail("a face with distinct vertices");
        }
        tris.push_back(tri);
      }
    }
    // Other records (vn, vt, o, g, s, usemtl, mtllib, l) do not affect the geometry.
  }
  if (tris.empty()) throw InputError(path.string() + ": OBJ file has no faces");
  return TriangleMesh(std::move(verts), std::move(tris));
}

TriangleMesh read_mesh(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".stl") return read_stl(path);
  if (ext == ".obj") return read_obj(path);
  throw InputError(path.string() + ": unknown mesh format (expected .stl or .obj, got '" + ext +
                   "')");
}

// ---------------------------------------------------------------------------------------------
// Writing

namespace {
std::ofstream open_for_writing(const std::filesystem::path& path, bool binary) {
  std::ofstream f(path, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!f) throw RunError(path.string() + ": cannot open for writing");
  return f;
}
void finish(std::ofstream& f, const std::filesystem::path& path) {
  f.flush();
  if (!f) throw RunError(path.string() + ": write failed");
}
}  // namespace

void write_stl_ascii(const std::filesystem::path& path, const TriangleMesh& mesh,
                     const std::string& solid_name) {
  std::ofstream f = open_for_writing(path, false);
  f << std::setprecision(17);
  f << "solid " << solid_name << "\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 n = mesh.triangle_normal(t);
    f << "  facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n    outer loop\n";
    for (std::uint32_t i : mesh.triangles()[t]) {
      const Vec3& v = mesh.vertices()[i];
      f << "      vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
    f << "    endloop\n  endfacet\n";
  }
  f << "endsolid " << solid_name << "\n";
  finish(f, path);
}

void write_stl_binary(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::ofstream f = open_for_writing(path, true);
  std::string header(80, ' ');
  header.replace(0, 18, "icesim binary STL ");
  f.write(header.data(), 80);
  const auto put_u32 = [&](std::uint32_t u) {
    const char b[4] = {static_cast<char>(u & 0xff), static_cast<char>((u >> 8) & 0xff),
                       static_cast<char>((u >> 16) & 0xff), static_cast<char>((u >> 24) & 0xff)};
    f.write(b, 4);
  };
  const auto put_vec = [&](const Vec3& v) {
    for (int a = 0; a < 3; ++a) put_u32(std::bit_cast<std::uint32_t>(static_cast<float>(v[a])));
  };
  put_u32(static_cast<std::uint32_t>(mesh.triangle_count()));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    put_vec(mesh.triangle_normal(t));
    for (std::uint32_t i : mesh.triangles()[t]) put_vec(mesh.vertices()[i]);
    const char attr[2] = {0, 0};
    f.write(attr, 2);
  }
  finish(f, path);
}

void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::ofstream f = open_for_writing(path, false);
  f << std::setprecision(17) << "# icesim triangle mesh\n";
  for (const Vec3& v : mesh.vertices()) f << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& tri : mesh.triangles()) {
    f << "f " << tri[0] + 1 << " " << tri[1] + 1 << " " << tri[2] + 1 << "\n";
  }
  finish(f, path);
}

}  // namespace icesim::core

// Procedural meshes and the OBJ reader. The procedural ones carry analytic normals and tangents so
// that only the flat facets differ from the analytic objects, not the frames.
#include "rasterizer_gl/mesh.h"

#include "btfcut/errors.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>
#include <tuple>

namespace btf::gl {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Quads of a (columns + 1) x (rows + 1) vertex grid, index = row * (columns + 1) + column, with u
// along columns and v along rows: counter-clockwise from the side (T x B).
void GridIndices(Mesh& mesh, int columns, int rows) {
  const auto at = [&](int c, int r) { return static_cast<std::uint32_t>(r * (columns + 1) + c); };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      mesh.indices.insert(mesh.indices.end(), {at(c, r), at(c + 1, r), at(c + 1, r + 1)});
      mesh.indices.insert(mesh.indices.end(), {at(c, r), at(c + 1, r + 1), at(c, r + 1)});
    }
  }
}

void CheckSegments(int segments) {
  if (segments < 3 || segments > 16384) throw Error(fmt::format("mesh segments {} outside [3, 16384]", segments));
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> Split(std::string_view s) {
  std::vector<std::string_view> parts;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > start) parts.push_back(s.substr(start, i - start));
  }
  return parts;
}

class ObjParser {
 public:
  ObjParser(std::string fileName) : fileName_(std::move(fileName)) {}

  Mesh Parse(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      ++line_;
      std::string_view s = Trim(line);
      if (const auto hash = s.find('#'); hash != std::string_view::npos) s = Trim(s.substr(0, hash));
      if (s.empty()) continue;
      const std::vector<std::string_view> parts = Split(s);
      const std::string_view key = parts[0];
      if (key == "v")
        positions_.push_back(Vec<3>(parts, "v x y z"));
      else if (key == "vn")
        normals_.push_back(Vec<3>(parts, "vn x y z"));
      else if (key == "vt")
        Uv(parts);
      else if (key == "f")
        Face(parts);
      else if (key == "o" || key == "g" || key == "s" || key == "usemtl" || key == "mtllib")
        continue;
      else
        Fail(fmt::format("unsupported OBJ statement '{}' (v, vt, vn, f, o, g, s, usemtl, mtllib)", key));
    }
    if (mesh_.indices.empty()) throw DataError(fileName_, "", "no faces");
    ComputeTangents(mesh_);
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void Fail(const std::string& message) const {
    throw DataError(fmt::format("{}:{}", fileName_, line_), "", message);
  }

  float Number(std::string_view text) const {
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
      Fail(fmt::format("'{}' is not a finite number", text));
    return v;
  }

  template <int N>
  glm::vec<3, float> Vec(const std::vector<std::string_view>& parts, const char* form) const {
    // "v x y z w" (rational w) is legal OBJ but means nothing here: refuse rather than drop it.
    if (parts.size() != N + 1) Fail(fmt::format("expected '{}', got {} numbers", form, parts.size() - 1));
    return {Number(parts[1]), Number(parts[2]), Number(parts[3])};
  }

  void Uv(const std::vector<std::string_view>& parts) {
    // A third (w) texture coordinate is allowed if it is 0, as exporters write it.
    if (parts.size() != 3 && !(parts.size() == 4 && Number(parts[3]) == 0.0f))
      Fail(fmt::format("expected 'vt u v', got {} numbers", parts.size() - 1));
    uvs_.push_back({Number(parts[1]), Number(parts[2])});
  }

  std::size_t Index(std::string_view text, std::size_t count, const char* what) const {
    long long i = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
    if (ec != std::errc() || end != text.data() + text.size() || i == 0)
      Fail(fmt::format("bad {} index '{}'", what, text));
    const long long resolved = i > 0 ? i - 1 : static_cast<long long>(count) + i;
    if (resolved < 0 || resolved >= static_cast<long long>(count))
      Fail(fmt::format("{} index {} out of range (1..{} defined so far)", what, i, count));
    return static_cast<std::size_t>(resolved);
  }

  std::uint32_t Corner(std::string_view corner) {
    const auto s1 = corner.find('/');
    const auto s2 = s1 == std::string_view::npos ? s1 : corner.find('/', s1 + 1);
    if (s1 == std::string_view::npos || s2 == std::string_view::npos || s2 == s1 + 1 || s2 + 1 >= corner.size())
      Fail(fmt::format("face corner '{}' needs v/vt/vn (texture coordinates and normals for the BTF frame)", corner));
    const std::size_t v = Index(corner.substr(0, s1), positions_.size(), "position");
    const std::size_t t = Index(corner.substr(s1 + 1, s2 - s1 - 1), uvs_.size(), "texture coordinate");
    const std::size_t n = Index(corner.substr(s2 + 1), normals_.size(), "normal");
    const auto key = std::make_tuple(v, t, n);
    if (const auto it = corners_.find(key); it != corners_.end()) return it->second;
    // In double: the squared length of a finite float normal such as (5, 0, 1.8e35) overflows a float,
    // and dividing by an infinite length would give a zero normal, then a NaN tangent frame.
    const glm::dvec3 normal(normals_[n]);
    const double length = glm::length(normal);
    if (!(length > 1e-12)) Fail(fmt::format("normal {} has zero length", n + 1));
    Vertex vertex;
    vertex.position = positions_[v];
    vertex.normal = glm::vec3(normal / length);
    vertex.uv = uvs_[t];
    const auto index = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.push_back(vertex);
    corners_.emplace(key, index);
    return index;
  }

  void Face(const std::vector<std::string_view>& parts) {
    if (parts.size() < 4) Fail(fmt::format("a face needs at least 3 corners, got {}", parts.size() - 1));
    std::vector<std::uint32_t> corners;
    for (std::size_t i = 1; i < parts.size(); ++i) corners.push_back(Corner(parts[i]));
    for (std::size_t i = 1; i + 1 < corners.size(); ++i)
      mesh_.indices.insert(mesh_.indices.end(), {corners[0], corners[i], corners[i + 1]});
  }

  std::string fileName_;
  int line_ = 0;
  std::vector<glm::vec3> positions_, normals_;
  std::vector<glm::vec2> uvs_;
  std::map<std::tuple<std::size_t, std::size_t, std::size_t>, std::uint32_t> corners_;
  Mesh mesh_;
};

}  // namespace

float Mesh::BoundingRadius() const {
  float r = 0.0f;
  for (const Vertex& v : vertices) r = std::max(r, glm::length(v.position));
  return r;
}

Mesh MakePlane(double size, double tiltDeg) {
  const double tilt = tiltDeg * kPi / 180.0;
  const glm::dvec3 t{1, 0, 0};
  const glm::dvec3 n{0, -std::sin(tilt), std::cos(tilt)};
  const glm::dvec3 b = glm::cross(n, t);
  Mesh mesh;
  for (int r = 0; r <= 1; ++r) {
    for (int c = 0; c <= 1; ++c) {
      Vertex v;
      v.position = glm::vec3((c - 0.5) * size * t + (r - 0.5) * size * b);
      v.normal = glm::vec3(n);
      v.uv = {static_cast<float>(c), static_cast<float>(r)};
      v.tangent = glm::vec4(glm::vec3(t), 1.0f);
      mesh.vertices.push_back(v);
    }
  }
  GridIndices(mesh, 1, 1);
  return mesh;
}

Mesh MakeSphere(double radius, int segments) {
  CheckSegments(segments);
  const int rings = std::max(2, segments / 2);
  Mesh mesh;
  for (int r = 0; r <= rings; ++r) {
    const double v = static_cast<double>(r) / rings;
    const double theta = (1.0 - v) * kPi;  // from +z; v = 0 is the south pole
    for (int c = 0; c <= segments; ++c) {
      const double u = static_cast<double>(c) / segments;
      const double phi = u * 2.0 * kPi;
      const glm::dvec3 n{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      Vertex vertex;
      vertex.position = glm::vec3(radius * n);
      vertex.normal = glm::vec3(n);
      vertex.uv = {static_cast<float>(u), static_cast<float>(v)};
      vertex.tangent = {static_cast<float>(-std::sin(phi)), static_cast<float>(std::cos(phi)), 0.0f, 1.0f};
      mesh.vertices.push_back(vertex);
    }
  }
  GridIndices(mesh, segments, rings);
  return mesh;
}

Mesh MakeCylinder(double radius, double height, int segments) {
  CheckSegments(segments);
  Mesh mesh;
  for (int r = 0; r <= 1; ++r) {
    for (int c = 0; c <= segments; ++c) {
      const double u = static_cast<double>(c) / segments;
      const double phi = u * 2.0 * kPi;
      Vertex vertex;
      vertex.position = {static_cast<float>(radius * std::cos(phi)), static_cast<float>(radius * std::sin(phi)),
                         static_cast<float>((r - 0.5) * height)};
      vertex.normal = {static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0.0f};
      vertex.uv = {static_cast<float>(u), static_cast<float>(r)};
      vertex.tangent = {static_cast<float>(-std::sin(phi)), static_cast<float>(std::cos(phi)), 0.0f, 1.0f};
      mesh.vertices.push_back(vertex);
    }
  }
  GridIndices(mesh, segments, 1);
  return mesh;
}

void ComputeTangents(Mesh& mesh) {
  std::vector<glm::dvec3> tangents(mesh.vertices.size(), glm::dvec3(0.0)),
      bitangents(mesh.vertices.size(), glm::dvec3(0.0));
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
    const Vertex &a = mesh.vertices[ia], &b = mesh.vertices[ib], &c = mesh.vertices[ic];
    const glm::dvec3 e1 = glm::dvec3(b.position - a.position), e2 = glm::dvec3(c.position - a.position);
    const glm::dvec2 d1 = glm::dvec2(b.uv - a.uv), d2 = glm::dvec2(c.uv - a.uv);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20) continue;  // no (u, v) extent: says nothing about the directions
    // Solve e = dP/du * du + dP/dv * dv for both edges; weighting by the unnormalised result lets
    // larger triangles count more, which is what an area-weighted average wants.
    const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det;
    const glm::dvec3 dpdv = (e2 * d1.x - e1 * d2.x) / det;
    for (const std::uint32_t k : {ia, ib, ic}) {
      tangents[k] += dpdu;
      bitangents[k] += dpdv;
    }
  }
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    Vertex& v = mesh.vertices[k];
    const glm::dvec3 n(v.normal);
    glm::dvec3 t = tangents[k] - n * glm::dot(n, tangents[k]);
    const double length = glm::length(t);
    if (!(length >= 1e-12) || !std::isfinite(length)) {
      // Unused vertex, degenerate mapping, or not finite (positions far apart overflow their float
      // difference): any perpendicular direction keeps the frame valid.
      t = std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3(1, 0, 0)) : glm::cross(n, glm::dvec3(0, 1, 0));
    }
    t = glm::normalize(t);
    const double handedness = glm::dot(glm::cross(n, t), bitangents[k]) < 0.0 ? -1.0 : 1.0;
    v.tangent = glm::vec4(glm::vec3(t), static_cast<float>(handedness));
  }
}

Mesh ReadObj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, "cannot open the mesh file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseObj(text.str(), path);
}

Mesh ParseObj(const std::string& text, const std::string& fileName) { return ObjParser(fileName).Parse(text); }

std::string FormatObj(const Mesh& mesh) {
  std::string out = "# btfcut mesh\n";
  for (const Vertex& v : mesh.vertices) out += fmt::format("v {} {} {}\n", v.position.x, v.position.y, v.position.z);
  for (const Vertex& v : mesh.vertices) out += fmt::format("vt {} {}\n", v.uv.x, v.uv.y);
  for (const Vertex& v : mesh.vertices) out += fmt::format("vn {} {} {}\n", v.normal.x, v.normal.y, v.normal.z);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    out += "f";
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t j = mesh.indices[i + k] + 1;
      out += fmt::format(" {}/{}/{}", j, j, j);
    }
    out += "\n";
  }
  return out;
}

}  // namespace btf::gl

#include "engine/geometry/mesh_geometry.h"

#include <cmath>
#include <string>
#include <vector>

#include "parser/error.h"
#include "parser/xform.h"

namespace engine {
namespace {

Vec3 toVec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Vec3 placePoint(const parser::Transform& t, const Vec3& p) {
  const auto& m = t.m;
  return {p[0] * m[0][0] + p[1] * m[1][0] + p[2] * m[2][0] + m[3][0],
          p[0] * m[0][1] + p[1] * m[1][1] + p[2] * m[2][1] + m[3][1],
          p[0] * m[0][2] + p[1] * m[1][2] + p[2] * m[2][2] + m[3][2]};
}

Vec3 placeDirection(const parser::Transform& t, const Vec3& v) {
  const auto& m = t.m;
  return {v[0] * m[0][0] + v[1] * m[1][0] + v[2] * m[2][0], v[0] * m[0][1] + v[1] * m[1][1] + v[2] * m[2][1],
          v[0] * m[0][2] + v[1] * m[1][2] + v[2] * m[2][2]};
}

// The inverse of a transform made of rotations, mirrors, a uniform scale and
// a translation: the transpose of the linear part over the scale squared.
parser::Transform invertSimilarity(const parser::Transform& f) {
  parser::Transform r;
  const double s2 = f.scale * f.scale;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = f.m[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] / s2;
  for (std::size_t j = 0; j < 3; ++j) r.m[3][j] = -(f.m[3][0] * r.m[0][j] + f.m[3][1] * r.m[1][j] + f.m[3][2] * r.m[2][j]);
  r.scale = 1.0 / f.scale;
  return r;
}

// Which side of the line through a and b (oriented by the ray) the ray
// passes: the sign of the volume of (a - o, b - o, d). Never 0, so that a
// ray through a vertex or along an edge is counted on one side only.
int volumeSign(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& d) {
  const Vec3 ao = a - o, bo = b - o;
  const double vol = ao[0] * (bo[1] * d[2] - bo[2] * d[1]) + ao[1] * (bo[2] * d[0] - bo[0] * d[2]) +
                     ao[2] * (bo[0] * d[1] - bo[1] * d[0]);
  return vol > 0.0 ? 1 : -1;
}

// The edge from vertex i to vertex j, computed from its lower-numbered end
// so that the two triangles sharing it get exactly opposite signs.
int edgeSign(const MeshFacet& f, int i, int j, const Vec3& o, const Vec3& d) {
  const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
  if (f.id[a] <= f.id[b]) return volumeSign(f.vertex_world[a], f.vertex_world[b], o, d);
  return -volumeSign(f.vertex_world[b], f.vertex_world[a], o, d);
}

// Barycentric weights of p (on the triangle's plane), in the projection
// that drops the normal's largest component; false for a degenerate one.
bool barycentric(const MeshFacet& f, const Vec3& p, std::array<double, 3>& w) {
  int drop = 0;
  f.normal_world.cwiseAbs().maxCoeff(&drop);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const auto area = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    return (b[u] - a[u]) * (c[v] - a[v]) - (b[v] - a[v]) * (c[u] - a[u]);
  };
  const auto& x = f.vertex_world;
  const double total = area(x[0], x[1], x[2]);
  if (!(std::abs(total) > 0.0)) return false;
  w[0] = area(p, x[1], x[2]) / total;
  w[1] = area(x[0], p, x[2]) / total;
  w[2] = 1.0 - w[0] - w[1];
  return true;
}

}  // namespace

bool intersect(const MeshFacet& f, const Vec3& o, const Vec3& d, double t_lo, double t_hi, ShapeHit& hit) {
  const int s0 = edgeSign(f, 0, 1, o, d);
  if (edgeSign(f, 1, 2, o, d) != s0 || edgeSign(f, 2, 0, o, d) != s0) return false;
  const double nd = d.dot(f.normal_world);
  if (nd == 0.0) return false;  // along the plane
  const double t = (f.vertex_world[0] - o).dot(f.normal_world) / nd;
  if (!(t > t_lo && t < t_hi)) return false;
  hit.t = t;
  hit.normal_world = f.normal_world;
  return true;
}

void addMesh(const parser::Scene& scene, std::int32_t index, std::vector<MeshFacet>& facets, std::vector<Box>& boxes,
             MeshPlacements& placements) {
  const parser::Object& o = scene.objects()[static_cast<std::size_t>(index)];
  const parser::Scene::MeshUse* use = scene.mesh(index);
  const auto fail = [&](const std::string& what) {
    throw parser::SceneError(scene.place(o), "mesh '" + std::string(o.name) + "': " + what);
  };
  if (!use) fail("mesh not loaded");  // parseFiles()/parseText() load every mesh
  auto placement = std::make_unique<MeshPlacement>();
  MeshPlacement& p = *placement;
  p.file = use->file;
  p.modifier = o.modifier;
  p.first_material = use->first_material;
  // The transform after the file name (Radiance's fullxf(); a negative
  // scale, from mirrors, counts as its size).
  const std::vector<std::string> words(o.strings.begin(), o.strings.end());
  if (parser::parseTransform(words, 1, p.transform.forward) != words.size() - 1) fail("bad transform");
  p.transform.forward.scale = std::abs(p.transform.forward.scale);
  p.transform.inverse = invertSimilarity(p.transform.forward);
  p.transform.identity = words.size() == 1;

  const parser::MeshFile& file = *p.file;
  std::vector<Vec3> world(file.vertices.size());
  p.normal_world.resize(file.vertices.size(), Vec3::Zero());
  for (std::size_t i = 0; i < file.vertices.size(); ++i) {
    const parser::MeshVertex& v = file.vertices[i];
    world[i] = placePoint(p.transform.forward, toVec(v.position));
    if (v.has_normal) p.normal_world[i] = placeDirection(p.transform.forward, toVec(v.normal)).normalized();
  }
  const auto placement_index = static_cast<std::uint32_t>(placements.size());
  facets.reserve(facets.size() + file.triangles.size());
  boxes.reserve(boxes.size() + file.triangles.size());
  for (std::size_t t = 0; t < file.triangles.size(); ++t) {
    const parser::MeshTriangle& tri = file.triangles[t];
    MeshFacet f;
    for (std::size_t k = 0; k < 3; ++k) {
      f.vertex_world[k] = world[tri.vertex[k]];
      f.id[k] = tri.vertex[k];
    }
    // The normal as Radiance makes it, in the mesh's coordinates, then placed.
    const Vec3 a = toVec(file.vertices[tri.vertex[0]].position), b = toVec(file.vertices[tri.vertex[1]].position),
               c = toVec(file.vertices[tri.vertex[2]].position);
    const Vec3 n = placeDirection(p.transform.forward, (a - c).cross(b - a));
    const double len = n.norm();
    if (!(len > 0.0)) continue;  // no area: never hit (Radiance's test finds it tangent)
    f.normal_world = n / len;
    f.object = index;
    f.placement = placement_index;
    f.triangle = static_cast<std::uint32_t>(t);
    const Vec3& x = f.vertex_world[0];
    const Vec3& y = f.vertex_world[1];
    const Vec3& z = f.vertex_world[2];
    facets.push_back(f);
    boxes.push_back(Box{x.cwiseMin(y).cwiseMin(z), x.cwiseMax(y).cwiseMax(z)});
  }
  placements.push_back(std::move(placement));
}

void finishMeshHit(const MeshPlacements& placements, const MeshFacet& facet, SurfaceHit& hit) {
  const MeshPlacement& p = *placements[facet.placement];
  const parser::MeshTriangle& tri = p.file->triangles[facet.triangle];
  // The triangle's own material shades only when the mesh object has none;
  // patterns on it then work in the mesh's coordinates.
  if (p.modifier == parser::kVoid && tri.material >= 0) {
    hit.modifier = p.first_material + tri.material;
    hit.placement = &p.transform;
    hit.flat = true;  // Radiance's pseudo object is a face
  } else {
    hit.flat = false;
  }
  const auto& v = p.file->vertices;
  const bool normals = v[tri.vertex[0]].has_normal && v[tri.vertex[1]].has_normal && v[tri.vertex[2]].has_normal;
  const bool uv = v[tri.vertex[0]].has_uv && v[tri.vertex[1]].has_uv && v[tri.vertex[2]].has_uv;
  if (!normals && !uv) return;
  std::array<double, 3> w{};
  if (!barycentric(facet, hit.point_world, w)) return;  // Radiance warns "bad triangle" and uses neither
  if (normals) {
    Vec3 n = Vec3::Zero();
    for (std::size_t k = 0; k < 3; ++k) n += w[k] * p.normal_world[tri.vertex[k]];
    const double len = n.norm();
    if (len > 0.0) hit.perturbation = n / len - hit.normal_world;
  }
  if (uv) {
    for (std::size_t k = 0; k < 3; ++k)
      hit.uv += w[k] * Vec2(v[tri.vertex[k]].uv[0], v[tri.vertex[k]].uv[1]);
  }
}

}  // namespace engine

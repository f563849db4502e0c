#include "octree/mesh_compile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <span>
#include <unordered_map>

#include "octree/builder.h"
#include "octree/ear_clip.h"
#include "octree/face.h"
#include "octree/octree_writer.h"
#include "octree/vector_ops.h"
#include "parser/mesh_file.h"
#include "rad/error.h"

namespace octree {
namespace {

constexpr int kHasNormals = 2, kHasUv = 4;
constexpr double kCosTolerance = 0.999995;  // tmesh.h COSTOL: normals this close to the face's are dropped
constexpr double kMargin = 10 * kTiny;      // around the mesh's bounds (OMARGIN)
constexpr double kTwo32 = 4294967296.0;

// A fraction in [0, 1] scaled to 32 bits. Rounding can make a point just inside
// the cube's far face land on exactly 2^32; obj2mesh's cast, as compiled for
// x86-64, goes through a 64-bit integer and keeps the low 32 bits (0), so we
// do the same, explicitly, rather than rely on an undefined conversion.
std::uint32_t toQuantum(double scaled) {
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(static_cast<std::int64_t>(scaled)));
}

constexpr int kMeshMagic = 8 + 311;  // MESHMAGIC; plus sizeof(OBJECT)

using Uv = std::array<double, 2>;

// A triangle as cvtri() keeps it: corners (perhaps reordered to agree with
// the normals), what it carries, its material (-1: void).
struct Triangle {
  std::array<double, 9> corners{};
  std::array<Vec3, 3> normal{};
  std::array<Uv, 3> uv{};
  int flags = 0;
  std::int32_t material = -1;
  Vec3 corner(std::size_t k) const { return {corners[3 * k], corners[3 * k + 1], corners[3 * k + 2]}; }
};

// The mesh as mesh.c assembles it: patches of up to 256 vertices; a
// triangle is local to a patch, joins one other patch's vertex (j1) or two
// (j2).
struct Patch {
  std::vector<std::array<std::uint32_t, 3>> xyz;
  std::vector<std::int32_t> normal;
  std::vector<std::array<std::uint32_t, 2>> uv;
  bool has_normals = false, has_uv = false;
  std::vector<std::array<std::uint8_t, 3>> local;
  std::int16_t sole_material = 0;
  std::vector<std::int16_t> materials;  // per local triangle, once they differ
  struct Join1 {
    std::int32_t far;
    std::uint8_t v2, v3;
    std::int16_t material;
  };
  struct Join2 {
    std::int32_t far1, far2;
    std::uint8_t v3;
    std::int16_t material;
  };
  std::vector<Join1> join1;
  std::vector<Join2> join2;
};

struct VertexKey {
  int flags;
  std::array<std::uint32_t, 3> xyz;
  std::int32_t normal;
  std::array<std::uint32_t, 2> uv;
  bool operator<(const VertexKey& o) const {
    return std::tie(flags, xyz, normal, uv) < std::tie(o.flags, o.xyz, o.normal, o.uv);
  }
};

class MeshAssembly {
 public:
  MeshAssembly(const Cube& cube, const Uv& uv_min, const Uv& uv_max) : cube_(cube), uv_min_(uv_min), uv_max_(uv_max) {}

  // addmeshtri(): the triangle's ID (patch << 10 | kind | index).
  std::int64_t add(const Triangle& t) {
    std::array<std::int32_t, 3> vid{};
    std::array<int, 3> pn{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto id = vertex(t, k);
      // Radiance fails here too ("addmeshtri failed"): coordinates so large
      // against their spread that the margin is lost to rounding.
      if (!id) throw rad::FormatError("a vertex falls outside the mesh's cube (coordinates too large for their spread)");
      vid[k] = *id;
      pn[k] = vid[k] >> 8;
    }
    const auto mo = static_cast<std::int16_t>(t.material);
    if (t.material >= 0) material_count_ = std::max(material_count_, t.material + 1);
    if (pn[0] == pn[1] && pn[1] == pn[2]) {
      Patch& p = patches_[static_cast<std::size_t>(pn[0])];
      if (p.local.size() < 512) {
        p.local.push_back({static_cast<std::uint8_t>(vid[0] & 0xff), static_cast<std::uint8_t>(vid[1] & 0xff),
                           static_cast<std::uint8_t>(vid[2] & 0xff)});
        const std::size_t n = p.local.size() - 1;
        if (n == 0) p.sole_material = mo;
        else if (p.materials.empty() && mo != p.sole_material) p.materials.assign(n, p.sole_material);
        if (!p.materials.empty()) p.materials.push_back(mo);
        return static_cast<std::int64_t>(pn[0]) << 10 | static_cast<std::int64_t>(n);
      }
    } else if (pn[0] == pn[1]) {  // rotate so that the odd one is first
      std::rotate(vid.rbegin(), vid.rbegin() + 1, vid.rend());
      std::rotate(pn.rbegin(), pn.rbegin() + 1, pn.rend());
    } else if (pn[0] == pn[2]) {
      std::rotate(vid.begin(), vid.begin() + 1, vid.end());
      std::rotate(pn.begin(), pn.begin() + 1, pn.end());
    }
    if (pn[1] == pn[2]) {
      Patch& p = patches_[static_cast<std::size_t>(pn[1])];
      if (p.join1.size() < 256) {
        p.join1.push_back({vid[0], static_cast<std::uint8_t>(vid[1] & 0xff), static_cast<std::uint8_t>(vid[2] & 0xff), mo});
        return static_cast<std::int64_t>(pn[1]) << 10 | 0x200 | static_cast<std::int64_t>(p.join1.size() - 1);
      }
    }
    // Joins two other patches: kept by the one with the fewest so far.
    std::size_t at = 0;
    for (std::size_t k = 1; k < 3; ++k)
      if (patches_[static_cast<std::size_t>(pn[k])].join2.size() < patches_[static_cast<std::size_t>(pn[at])].join2.size())
        at = k;
    Patch& p = patches_[static_cast<std::size_t>(pn[at])];
    if (p.join2.size() >= 256) throw rad::FormatError("too many triangles joining one patch");
    const auto own = static_cast<std::uint8_t>(vid[at] & 0xff);
    // The two far vertices in the cyclic order that follows the own one.
    const std::int32_t far1 = vid[(at + 1) % 3], far2 = vid[(at + 2) % 3];
    p.join2.push_back({far1, far2, own, mo});
    return static_cast<std::int64_t>(pn[at]) << 10 | 0x300 | static_cast<std::int64_t>(p.join2.size() - 1);
  }

  const std::vector<Patch>& patches() const { return patches_; }
  std::int32_t materialCount() const { return material_count_; }

 private:
  // addmeshvert(): the vertex's ID, new or found; nullopt when outside.
  std::optional<std::int32_t> vertex(const Triangle& t, std::size_t k) {
    VertexKey key{t.flags | 1, {}, 0, {}};
    const Vec3 v = t.corner(k);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(v[i] >= cube_.origin[i] && v[i] < cube_.origin[i] + cube_.size)) return std::nullopt;
      key.xyz[i] = toQuantum(kTwo32 * (v[i] - cube_.origin[i]) / cube_.size);
    }
    if (t.flags & kHasNormals) key.normal = parser::encodeDirection(t.normal[k]);
    if (t.flags & kHasUv) {
      for (std::size_t i = 0; i < 2; ++i) {
        const double u = t.uv[k][i];
        if (!(u > uv_min_[i] && u < uv_max_[i])) return std::nullopt;
        key.uv[i] = toQuantum(kTwo32 * (u - uv_min_[i]) / (uv_max_[i] - uv_min_[i]));
      }
    }
    const auto found = ids_.find(key);
    if (found != ids_.end()) return found->second;
    if (patches_.empty() || patches_.back().xyz.size() >= 256) {
      if (patches_.size() >= (std::size_t{1} << 22)) throw rad::FormatError("too many mesh patches");
      patches_.emplace_back();
    }
    Patch& p = patches_.back();
    p.xyz.push_back(key.xyz);
    p.normal.push_back(key.normal);
    p.uv.push_back(key.uv);
    p.has_normals |= (t.flags & kHasNormals) != 0;
    p.has_uv |= (t.flags & kHasUv) != 0;
    const auto id = static_cast<std::int32_t>((patches_.size() - 1) << 8 | (p.xyz.size() - 1));
    ids_.emplace(key, id);
    return id;
  }

  Cube cube_;
  Uv uv_min_, uv_max_;
  std::vector<Patch> patches_;
  std::map<VertexKey, std::int32_t> ids_;
  std::int32_t material_count_ = 0;
};

// Faces of the triangles for the octree's overlap tests.
class TriangleFaces final : public ObjectSet {
 public:
  TriangleFaces(std::vector<Face> faces, std::vector<Box> boxes) : faces_(std::move(faces)), boxes_(std::move(boxes)) {}
  Overlap overlap(std::uint32_t object, const Cube& cube) const override { return faceOverlap(faces_[object], cube); }
  bool isVolume(std::uint32_t) const override { return false; }
  bool reach(std::uint32_t object, Box& box) const override {
    box = boxes_[object];
    return true;
  }

 private:
  std::vector<Face> faces_;
  std::vector<Box> boxes_;  // each triangle's corners' box: octants beyond it are not tested
};

enum class Bend { bent, flat, reversed_bent, reversed_flat, degenerate };

// flat_tri(): how the given normals sit against the corners' own normal.
Bend bendOf(const Vec3& v1, const Vec3& v2, const Vec3& v3, const Vec3& n1, const Vec3& n2, const Vec3& n3) {
  Vec3 n = cross(sub(v2, v1), sub(v3, v2));
  if (normalize(n) == 0.0) return Bend::degenerate;
  const double d1 = dot(n, n1), d2 = dot(n, n2), d3 = dot(n, n3);
  if (d1 < 0 && d2 < 0 && d3 < 0) {
    if (d1 > -kCosTolerance || d2 > -kCosTolerance || d3 > -kCosTolerance) return Bend::reversed_bent;
    return Bend::reversed_flat;
  }
  if (d1 < kCosTolerance || d2 < kCosTolerance || d3 < kCosTolerance) return Bend::bent;
  return Bend::flat;
}

class Converter {
 public:
  Converter(const Wavefront& model, const std::string& name, const parser::Scene& materials,
            std::vector<std::string>& warnings)
      : model_(model), name_(name), materials_(materials), warnings_(warnings) {}

  void run() {
    for (const WavefrontFace& f : model_.faces) {
      const std::span<const WavefrontCorner> c(model_.corners.data() + f.first, f.count);
      if (f.count == 3) triangle(f, c[0], c[1], c[2]);
      else polygon(f, c);
    }
    if (model_.unrecognized > 0)
      warnings_.push_back(std::to_string(model_.unrecognized) + " of " + std::to_string(model_.statements) +
                          " statements unrecognized");
  }

  std::vector<Triangle> triangles;
  Box bounds;
  Uv uv_min{kHuge, kHuge}, uv_max{-kHuge, -kHuge};

 private:
  [[noreturn]] void fail(const WavefrontFace& f, const std::string& what) const {
    throw rad::FormatError(rad::FileLoc{name_, f.line}, what);
  }

  // getmod(): the face's material as an object index of the material files.
  std::int32_t material(const WavefrontFace& f) const {
    if (materials_.objects().empty() || f.material < 0) return -1;
    const std::string& m = model_.materials[static_cast<std::size_t>(f.material)];
    const std::int32_t index = materials_.findModifier(m);
    if (index == parser::kVoid) fail(f, "undefined modifier \"" + m + "\"");
    return index;
  }

  const Vec3& position(const WavefrontCorner& c) const { return model_.positions[static_cast<std::size_t>(c.v)]; }

  // puttri() and cvtri().
  void triangle(const WavefrontFace& f, const WavefrontCorner& a, const WavefrontCorner& b, const WavefrontCorner& c) {
    Triangle t;
    t.material = material(f);
    std::array<Vec3, 3> v{position(a), position(b), position(c)};
    const bool normals = a.vn >= 0 && b.vn >= 0 && c.vn >= 0;
    const bool uv = a.vt >= 0 && b.vt >= 0 && c.vt >= 0;
    std::array<Vec3, 3> n{};
    std::array<Uv, 3> w{};
    if (normals) n = {model_.normals[static_cast<std::size_t>(a.vn)], model_.normals[static_cast<std::size_t>(b.vn)],
                      model_.normals[static_cast<std::size_t>(c.vn)]};
    if (uv) w = {model_.uvs[static_cast<std::size_t>(a.vt)], model_.uvs[static_cast<std::size_t>(b.vt)],
                 model_.uvs[static_cast<std::size_t>(c.vt)]};
    if (normals) {
      switch (bendOf(v[0], v[1], v[2], n[0], n[1], n[2])) {
        case Bend::bent:
          t.flags |= kHasNormals;
          break;
        case Bend::flat:
          break;
        case Bend::reversed_bent:
          t.flags |= kHasNormals;
          std::swap(n[0], n[2]);
          std::swap(v[0], v[2]);
          std::swap(w[0], w[2]);
          break;
        case Bend::reversed_flat:
          std::swap(v[0], v[2]);
          std::swap(w[0], w[2]);
          break;
        case Bend::degenerate:
          warnings_.emplace_back(name_ + ":" + std::to_string(f.line) + ": degenerate triangle");
          return;
      }
    }
    if (uv) t.flags |= kHasUv;
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < 3; ++i) t.corners[3 * k + i] = v[k][i];
    std::vector<std::string> face_warnings;
    if (makeFace(t.corners, face_warnings).area == 0.0) {  // dropped, as cvtri() does
      warnings_.push_back(name_ + ":" + std::to_string(f.line) + ": zero area triangle");
      return;
    }
    t.normal = n;
    t.uv = w;
    for (std::size_t k = 0; k < 3; ++k) {
      bounds.add(v[k]);
      if (!(t.flags & kHasUv)) continue;
      for (std::size_t i = 0; i < 2; ++i) {
        uv_min[i] = std::min(uv_min[i], w[k][i]);
        uv_max[i] = std::max(uv_max[i], w[k][i]);
      }
    }
    triangles.push_back(t);
  }

  // putface(): broken into triangles in the plane of its dominant axis.
  void polygon(const WavefrontFace& f, std::span<const WavefrontCorner> c) {
    int axis = -1;
    for (int i = static_cast<int>(c.size()) - 3; i >= 0 && axis < 0; --i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3 n = cross(sub(position(c[k + 1]), position(c[k])), sub(position(c[k + 2]), position(c[k + 1])));
      int m = 2;
      for (int j = 1; j >= 0; --j)
        if (n[static_cast<std::size_t>(j)] * n[static_cast<std::size_t>(j)] >
            n[static_cast<std::size_t>(m)] * n[static_cast<std::size_t>(m)])
          m = j;
      if (n[static_cast<std::size_t>(m)] * n[static_cast<std::size_t>(m)] > kTiny * kTiny * kTiny * kTiny) axis = m;
    }
    if (axis < 0) return;  // degenerate: ignored
    const auto ax = static_cast<std::size_t>((axis + 1) % 3), ay = static_cast<std::size_t>((axis + 2) % 3);
    std::vector<Point2> outline(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) outline[k] = {position(c[k])[ax], position(c[k])[ay]};
    const bool reverse = outlineArea(outline) < 0.0;
    std::vector<std::array<int, 3>> ears;
    const bool simple = clipEars(outline, ears);
    for (const auto& e : ears) {
      const auto& [p, q, r] = e;
      if (reverse) triangle(f, c[static_cast<std::size_t>(r)], c[static_cast<std::size_t>(q)], c[static_cast<std::size_t>(p)]);
      else triangle(f, c[static_cast<std::size_t>(p)], c[static_cast<std::size_t>(q)], c[static_cast<std::size_t>(r)]);
    }
    if (!simple)
      warnings_.push_back(name_ + ":" + std::to_string(f.line) + ": self-intersecting face with " +
                          std::to_string(c.size()) + " vertices");
  }

  const Wavefront& model_;
  const std::string& name_;
  const parser::Scene& materials_;
  std::vector<std::string>& warnings_;
};

// cvmeshoct(): each leaf's faces become mesh triangles, children from the
// last to the first and a leaf's faces from the last, as obj2mesh walks them.
void convert(Node& node, std::vector<std::int64_t>& ids, const std::vector<Triangle>& tris, MeshAssembly& mesh) {
  if (node.isBranch()) {
    for (int i = 8; i-- > 0;) convert((*node.kids)[static_cast<std::size_t>(i)], ids, tris, mesh);
    return;
  }
  if (node.set.empty()) return;
  std::vector<std::uint32_t> converted;
  converted.reserve(node.set.size());
  for (auto it = node.set.rbegin(); it != node.set.rend(); ++it) {
    std::int64_t& id = ids[*it];
    if (id < 0) id = mesh.add(tris[*it]);
    converted.push_back(static_cast<std::uint32_t>(id));
  }
  std::sort(converted.begin(), converted.end());
  node.set = std::move(converted);
}

void putPatch(std::string& out, const Patch& p) {
  putInt(out, 1 | (p.has_normals ? kHasNormals : 0) | (p.has_uv ? kHasUv : 0), 1);
  putInt(out, static_cast<std::int64_t>(p.xyz.size()), 2);
  for (const auto& v : p.xyz)
    for (std::uint32_t c : v) putInt(out, c, 4);
  if (p.has_normals)
    for (std::int32_t n : p.normal) putInt(out, n, 4);
  if (p.has_uv)
    for (const auto& w : p.uv)
      for (std::uint32_t c : w) putInt(out, c, 4);
  putInt(out, static_cast<std::int64_t>(p.local.size()), 2);
  for (const auto& t : p.local)
    for (std::uint8_t v : t) putInt(out, v, 1);
  if (p.materials.empty()) {
    putInt(out, 1, 2);
    putInt(out, p.sole_material, 2);
  } else {
    putInt(out, static_cast<std::int64_t>(p.local.size()), 2);
    for (std::int16_t m : p.materials) putInt(out, m, 2);
  }
  putInt(out, static_cast<std::int64_t>(p.join1.size()), 2);
  for (const auto& j : p.join1) {
    putInt(out, j.far, 4);
    putInt(out, j.v2, 1);
    putInt(out, j.v3, 1);
    putInt(out, j.material, 2);
  }
  putInt(out, static_cast<std::int64_t>(p.join2.size()), 2);
  for (const auto& j : p.join2) {
    putInt(out, j.far1, 4);
    putInt(out, j.far2, 4);
    putInt(out, j.v3, 1);
    putInt(out, j.material, 2);
  }
}

// checkmesh()'s material checks: with materials, every triangle names one.
void checkMaterials(const MeshAssembly& mesh) {
  if (mesh.materialCount() <= 0) return;
  const auto bad = [&](std::int32_t m) { return m < 0 || m >= mesh.materialCount(); };
  for (const Patch& p : mesh.patches()) {
    if (!p.local.empty()) {
      if (p.materials.empty() ? bad(p.sole_material) : std::any_of(p.materials.begin(), p.materials.end(), bad))
        throw rad::FormatError("bad local triangle material (a face without a material among faces with one)");
    }
    for (const auto& j : p.join1)
      if (bad(j.material)) throw rad::FormatError("bad j1 triangle material (a face without a material)");
    for (const auto& j : p.join2)
      if (bad(j.material)) throw rad::FormatError("bad j2 triangle material (a face without a material)");
  }
}

// tallyoctree(): empty and full leaves, and the objects of the full ones.
void tally(const Node& node, MeshStatistics& s) {
  if (node.isBranch()) {
    for (const Node& kid : *node.kids) tally(kid, s);
  } else if (node.set.empty()) {
    ++s.empty_leaves;
  } else {
    ++s.full_leaves;
    s.leaf_objects += static_cast<std::int64_t>(node.set.size());
  }
}

MeshStatistics statisticsOf(const MeshAssembly& mesh, const Node& root) {
  MeshStatistics s;
  s.materials = mesh.materialCount();
  s.patches = static_cast<std::int64_t>(mesh.patches().size());
  for (const Patch& p : mesh.patches()) {
    const auto n = static_cast<std::int64_t>(p.xyz.size());
    s.vertices += n;
    if (p.has_normals) {
      s.normal_slots += n;
      s.normals += std::count_if(p.normal.begin(), p.normal.end(), [](std::int32_t c) { return c != 0; });
    }
    if (p.has_uv) {
      s.uv_slots += n;
      s.uvs += std::count_if(p.uv.begin(), p.uv.end(), [](const auto& w) { return w[0] != 0; });
    }
    s.local_triangles += static_cast<std::int64_t>(p.local.size());
    s.join1_triangles += static_cast<std::int64_t>(p.join1.size());
    s.join2_triangles += static_cast<std::int64_t>(p.join2.size());
  }
  tally(root, s);
  return s;
}

std::string printed(const char* format, auto... values) {
  const int n = std::snprintf(nullptr, 0, format, values...);
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), format, values...);
  out.resize(static_cast<std::size_t>(n));
  return out;
}

}  // namespace

std::string formatMeshStatistics(const MeshStatistics& s) {
  // sizeof MESHPATCH, uint32, int32, struct PTri, PJoin1, PJoin2 (mesh.h,
  // x86-64): the real program's estimate of the patches' memory.
  constexpr std::uint64_t kPatch = 72, kWord = 4, kTri = 3, kJoin1 = 8, kJoin2 = 12;
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
  const std::uint64_t bytes = u(s.patches) * kPatch + u(s.vertices) * 3 * kWord + u(s.normal_slots) * kWord +
                              u(s.uv_slots) * 2 * kWord + u(s.local_triangles) * kTri +
                              u(s.join1_triangles) * kJoin1 + u(s.join2_triangles) * kJoin2;
  const std::int64_t triangles = s.local_triangles + s.join1_triangles + s.join2_triangles;
  const std::int64_t leaves = s.full_leaves + s.empty_leaves;
  // Radiance counts in int and divides in double; 0/0 prints as it does there.
  const auto d = [](std::int64_t v) { return static_cast<double>(static_cast<int>(v)); };
  std::string out = "Mesh statistics:\n";
  out += printed("\t%ld materials\n", static_cast<long>(s.materials));
  out += printed("\t%d patches (%.2f MBytes)\n", static_cast<int>(s.patches),
                 static_cast<double>(bytes) / (1024. * 1024.));
  out += printed("\t%d vertices (%.1f%% w/ normals, %.1f%% w/ uv)\n", static_cast<int>(s.vertices),
                 100. * d(s.normals) / d(s.vertices), 100. * d(s.uvs) / d(s.vertices));
  out += printed("\t%d triangles (%.1f%% local, %.1f%% joiner)\n", static_cast<int>(triangles),
                 100. * d(s.local_triangles) / d(triangles), 100. * d(s.join1_triangles) / d(triangles));
  out += printed("\t%d leaves in octree (%.1f%% empty, %.2f avg. set size)\n", static_cast<int>(leaves),
                 100. * d(s.empty_leaves) / d(leaves), d(s.leaf_objects) / d(s.full_leaves));
  return out;
}

std::string compileMesh(const Wavefront& model, const std::string& name, const parser::Scene& materials,
                        const MeshCompileOptions& options, std::vector<std::string>& warnings,
                        MeshStatistics* statistics) {
  Converter conv(model, name, materials, warnings);
  conv.run();
  if (conv.triangles.empty()) throw rad::FormatError("no polygons in mesh");

  // cvmeshbounds(): the cube around the box and a margin, the (u,v) range
  // widened a little so that every coordinate lies strictly inside.
  Cube cube;
  for (std::size_t i = 0; i < 3; ++i) {
    conv.bounds.min[i] -= kMargin;
    conv.bounds.max[i] += kMargin;
    cube.size = std::max(cube.size, conv.bounds.max[i] - conv.bounds.min[i]);
  }
  for (std::size_t i = 0; i < 3; ++i) cube.origin[i] = (conv.bounds.max[i] + conv.bounds.min[i] - cube.size) * .5;
  // Coordinates beyond the doubles' range (1e999 reads as infinity) leave no
  // cube to quantise the vertices in; Radiance's conversion is undefined there.
  if (!std::isfinite(cube.size) || !std::isfinite(cube.origin[0]) || !std::isfinite(cube.origin[1]) ||
      !std::isfinite(cube.origin[2]))
    throw rad::FormatError(name + ": vertex coordinates too large for a mesh");
  Uv uv_min{0, 0}, uv_max{0, 0};
  if (conv.uv_min[0] <= conv.uv_max[0]) {
    for (std::size_t i = 0; i < 2; ++i)
      if (!std::isfinite(conv.uv_max[i] - conv.uv_min[i]))
        throw rad::FormatError(name + ": texture coordinates too large for a mesh");
    for (std::size_t i = 0; i < 2; ++i) {
      // A fused multiply-add, as Radiance's build compiles it.
      const double margin = std::fma(2.0 / 65536.0, conv.uv_max[i] - conv.uv_min[i], kTiny);
      uv_min[i] = conv.uv_min[i] - margin;
      uv_max[i] = conv.uv_max[i] + margin;
    }
  }

  // The octree of the triangles' faces, as obj2mesh's addface() builds it.
  std::vector<Face> faces;
  faces.reserve(conv.triangles.size());
  std::vector<std::string> ignored;
  std::vector<Box> boxes(conv.triangles.size());
  for (std::size_t i = 0; i < conv.triangles.size(); ++i) {
    const Triangle& t = conv.triangles[i];
    faces.push_back(makeFace(t.corners, ignored));
    for (std::size_t k = 0; k < 3; ++k) boxes[i].add(t.corner(k));
  }
  const TriangleFaces shapes(std::move(faces), std::move(boxes));
  std::vector<std::uint32_t> order(conv.triangles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
  Node root;
  std::vector<std::uint32_t> dropped;
  BuildLimits limits;
  limits.set_limit = static_cast<std::size_t>(std::max(options.set_limit, 0));
  limits.min_size = minCubeSize(cube.size, options.resolution);
  // obj2mesh lets a full leaf split further than oconv does (add2full()).
  limits.full_min_size = limits.min_size / 256.0;
  addObjects(root, cube, order, shapes, limits, dropped);
  if (!dropped.empty())
    throw rad::FormatError("set overflow in addobject (t" + std::to_string(materials.objects().size() + dropped[0]) + ")");
  combine(root);
  if (root.isEmpty()) warnings.emplace_back("mesh is empty");

  MeshAssembly mesh(cube, uv_min, uv_max);
  std::vector<std::int64_t> ids(conv.triangles.size(), -1);
  convert(root, ids, conv.triangles, mesh);
  checkMaterials(mesh);
  if (statistics) *statistics = statisticsOf(mesh, root);

  // The modifiers the triangles use, and all before them.
  std::vector<StoredObject> stored;
  const auto& objects = materials.objects();
  for (std::int32_t i = 0; i < mesh.materialCount(); ++i) {
    const parser::Object& o = objects[static_cast<std::size_t>(i)];
    if (!parser::isModifier(o.type))
      throw rad::FormatError("non-modifier in mesh (" + std::string(parser::typeName(o.type)) + " \"" +
                             std::string(o.name) + "\")");
    // Aliases are stored as Radiance holds them in memory (a pass-through
    // one with its target as modifier, else its target's name), as
    // writescene() writes them.
    stored.push_back(StoredObject{o.type, o.modifier, o.name, o.strings, o.reals});
  }

  std::string out = "#?RADIANCE\n" + options.command_line + "\nFORMAT=Radiance_tmesh\n\n";
  putInt(out, kMeshMagic + kObjectSize, 2);
  for (double c : cube.origin) putString(out, formatBound(c));
  putString(out, formatBound(cube.size));
  for (std::size_t i = 0; i < 2; ++i) {
    putReal(out, uv_min[i]);
    putReal(out, uv_max[i]);
  }
  putTree(out, root);
  putObjects(out, stored);
  putInt(out, static_cast<std::int64_t>(mesh.patches().size()), 4);
  for (const Patch& p : mesh.patches()) putPatch(out, p);
  return out;
}

}  // namespace octree

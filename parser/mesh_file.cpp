#include "parser/mesh_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "rad/error.h"

namespace parser {
namespace {

// Radiance 6's MESHMAGIC: the format number is this plus the writer's
// sizeof(OBJECT), at most MAXOBJSIZ (8).
constexpr int kMeshMagic = 8 + 311;
constexpr int kMaxObjectSize = 8;

// Octree node codes.
constexpr int kNodeEmpty = 0, kNodeFull = 1, kNodeTree = 2;

// Vertex flags of a patch: positions always, normals and (u,v) optional.
constexpr int kHasPositions = 1, kHasNormals = 2, kHasUv = 4;

// Patch limits: vertices are indexed by one byte; local triangle IDs by 9
// bits, joiner triangle IDs by 8.
constexpr int kMaxPatchVertices = 256, kMaxLocalTriangles = 512, kMaxJoiners = 256;

// The smallest patch: flags, a vertex count, one position, empty triangle
// lists and a sole material.
constexpr std::size_t kMinPatchBytes = 1 + 2 + 12 + 2 + 2 + 2 + 2 + 2;

// Direction code layout (dircode.c): sign bits, which component the first
// fraction is, whether the second is z, then two 13-bit fractions.
constexpr double kDirScale = 11584.5;  // ((1 << 13) - .5) * sqrt(2)
constexpr std::int32_t kNegX = 1, kNegY = 2, kNegZ = 4, kFirstIsX = 8, kSecondIsZ = 16;
constexpr int kFirstShift = 5, kSecondShift = 18;
constexpr std::int32_t kFractionMask = 0x1fff;

constexpr double kTwo32 = 4294967296.0;

// Skips the header: "#?" first, lines to an empty one; a FORMAT= line, if
// any, must be the mesh format (Radiance's checkheader()).
void skipHeader(BinaryCursor& in) {
  bool first = true;
  for (;;) {
    std::string line;
    for (;;) {
      if (in.atEnd()) in.fail("truncated mesh header");
      const int c = in.byte();
      if (c == '\n') break;
      if (line.size() > 4096) in.fail("mesh header line too long");
      line.push_back(static_cast<char>(c));
    }
    if (first && line.rfind("#?", 0) != 0) in.fail("not a Radiance mesh file (no header)");
    first = false;
    if (line.empty()) return;
    if (line.rfind("FORMAT=", 0) == 0 && line.substr(7) != "Radiance_tmesh")
      in.fail("wrong format '" + line.substr(7) + "' (not a mesh)");
  }
}

// Checks the octree's structure and skips it, without recursion (a corrupt
// tree can nest as deep as the file is long).
void skipOctree(BinaryCursor& in, int object_size) {
  std::size_t pending = 1;
  while (pending > 0) {
    if (in.atEnd()) in.fail("truncated mesh octree");
    switch (in.byte()) {
      case kNodeEmpty:
        --pending;
        break;
      case kNodeFull: {
        const std::int64_t n = in.integer(object_size);
        if (n < 0) in.fail("damaged mesh octree");
        in.skip(static_cast<std::size_t>(n) * static_cast<std::size_t>(object_size));
        --pending;
        break;
      }
      case kNodeTree:
        // Eight children replace this node; each needs at least a byte.
        pending += 7;
        if (pending > in.remaining()) in.fail("truncated mesh octree");
        break;
      default:
        in.fail("damaged mesh octree");
    }
  }
}

double parseBound(BinaryCursor& in) {
  const std::string s(in.string());
  return std::strtod(s.c_str(), nullptr);  // atof(): no number reads as 0, as in Radiance
}

// A triangle as the file gives it: vertex IDs (patch << 8 | index in patch).
struct RawTriangle {
  std::array<std::int64_t, 3> id{};
  std::int64_t material = -1;
};

struct Patch {
  std::uint32_t first_vertex = 0;
  int vertex_count = 0;
};

class MeshReader {
 public:
  MeshReader(std::span<const std::uint8_t> bytes, const std::string& name) : in_(bytes, name, "mesh file") {}

  MeshFile run() {
    skipHeader(in_);
    const int object_size = static_cast<int>(in_.integer(2)) - kMeshMagic;
    if (object_size <= 0 || object_size > kMaxObjectSize) in_.fail("incompatible mesh format");
    for (double& c : out_.origin) c = parseBound(in_);
    out_.size = parseBound(in_);
    for (int i = 0; i < 2; ++i) {
      out_.uv_min[static_cast<std::size_t>(i)] = in_.real();
      out_.uv_max[static_cast<std::size_t>(i)] = in_.real();
    }
    if (!(out_.size > 1e-6) || !std::isfinite(out_.size)) in_.fail("illegal octree bounds in mesh");
    for (double c : out_.origin)
      if (!std::isfinite(c)) in_.fail("illegal octree bounds in mesh");
    skipOctree(in_, object_size);
    out_.materials = readBinaryObjects(in_, object_size);
    for (const BinaryObject& m : out_.materials)
      if (!isModifier(m.type))
        in_.fail("non-modifier in mesh (" + std::string(typeName(m.type)) + " \"" + m.name + "\")");
    const std::int64_t patches = in_.integer(4);
    if (patches < 0) in_.fail("bad number of mesh patches");
    in_.require(static_cast<std::size_t>(patches) * kMinPatchBytes);
    patches_.reserve(static_cast<std::size_t>(patches));
    for (std::int64_t p = 0; p < patches; ++p) patch(p);
    resolve();
    return std::move(out_);
  }

 private:
  std::int64_t count(int bytes, int max, const char* what) {
    const std::int64_t n = in_.integer(bytes);
    if (n < 0 || n > max) in_.fail(std::string("bad number of ") + what);
    return n;
  }

  void patch(std::int64_t p) {
    const int flags = in_.byte();
    if (!(flags & kHasPositions) || (flags & ~(kHasPositions | kHasNormals | kHasUv))) in_.fail("bad patch flags");
    const std::int64_t nverts = in_.integer(2);
    if (nverts <= 0 || nverts > kMaxPatchVertices) in_.fail("bad number of patch vertices");
    const auto n = static_cast<std::size_t>(nverts);
    std::size_t bytes_needed = 12 * n;
    if (flags & kHasNormals) bytes_needed += 4 * n;
    if (flags & kHasUv) bytes_needed += 8 * n;
    in_.require(bytes_needed);
    if ((flags & kHasUv) && uvBoundsDegenerate()) in_.fail("unreferenced uv coordinates");

    Patch info{static_cast<std::uint32_t>(out_.vertices.size()), static_cast<int>(nverts)};
    const double step = out_.size / kTwo32;
    for (std::size_t v = 0; v < n; ++v) {
      MeshVertex mv;
      for (std::size_t k = 0; k < 3; ++k)
        mv.position[k] = out_.origin[k] + (static_cast<double>(static_cast<std::uint32_t>(in_.integer(4))) + .5) * step;
      out_.vertices.push_back(mv);
    }
    if (flags & kHasNormals) {
      for (std::size_t v = 0; v < n; ++v) {
        const auto code = static_cast<std::int32_t>(in_.integer(4));
        if (code == 0) continue;  // this vertex has none
        MeshVertex& mv = out_.vertices[info.first_vertex + v];
        mv.normal = decodeDirection(code);
        mv.has_normal = true;
      }
    }
    if (flags & kHasUv) {
      for (std::size_t v = 0; v < n; ++v) {
        const auto u = static_cast<std::uint32_t>(in_.integer(4));
        const auto w = static_cast<std::uint32_t>(in_.integer(4));
        if (u == 0) continue;  // (0, v) is out of range: this vertex has none
        MeshVertex& mv = out_.vertices[info.first_vertex + v];
        const std::array<std::uint32_t, 2> q{u, w};
        for (std::size_t k = 0; k < 2; ++k)
          mv.uv[k] = out_.uv_min[k] + (out_.uv_max[k] - out_.uv_min[k]) * (q[k] + .5) / kTwo32;
        mv.has_uv = true;
      }
    }
    const std::int64_t base = p << 8;
    const std::int64_t ntris = count(2, kMaxLocalTriangles, "local triangles");
    in_.require(static_cast<std::size_t>(ntris) * 3);
    const std::size_t first_local = raw_.size();
    for (std::int64_t t = 0; t < ntris; ++t) {
      RawTriangle r;
      for (auto& id : r.id) {
        const int local = in_.byte();
        if (local >= nverts) in_.fail("bad local triangle index");
        id = base | local;
      }
      raw_.push_back(r);
    }
    if (in_.integer(2) > 1) {  // one material per local triangle
      in_.require(static_cast<std::size_t>(ntris) * 2);
      for (std::int64_t t = 0; t < ntris; ++t) raw_[first_local + static_cast<std::size_t>(t)].material = in_.integer(2);
    } else {
      const std::int64_t sole = in_.integer(2);
      for (std::size_t t = first_local; t < raw_.size(); ++t) raw_[t].material = sole;
    }
    for (std::size_t t = first_local; t < raw_.size(); ++t) checkMaterial(raw_[t].material, "bad local triangle material");

    const std::int64_t nj1 = count(2, kMaxJoiners, "joiner triangles");
    in_.require(static_cast<std::size_t>(nj1) * 8);
    for (std::int64_t t = 0; t < nj1; ++t) {
      RawTriangle r;
      r.id[0] = in_.integer(4);
      for (std::size_t k = 1; k < 3; ++k) {
        const int local = in_.byte();
        if (local >= nverts) in_.fail("bad j1 triangle local index");
        r.id[k] = base | local;
      }
      r.material = in_.integer(2);
      checkMaterial(r.material, "bad j1 triangle material");
      raw_.push_back(r);
    }
    const std::int64_t nj2 = count(2, kMaxJoiners, "double joiner triangles");
    in_.require(static_cast<std::size_t>(nj2) * 11);
    for (std::int64_t t = 0; t < nj2; ++t) {
      RawTriangle r;
      r.id[0] = in_.integer(4);
      r.id[1] = in_.integer(4);
      const int local = in_.byte();
      if (local >= nverts) in_.fail("bad j2 triangle local index");
      r.id[2] = base | local;
      r.material = in_.integer(2);
      checkMaterial(r.material, "bad j2 triangle material");
      raw_.push_back(r);
    }
    patches_.push_back(info);
  }

  bool uvBoundsDegenerate() const {
    return out_.uv_max[0] - out_.uv_min[0] <= 1e-6 || out_.uv_max[1] - out_.uv_min[1] <= 1e-6;
  }

  // With materials in the file every triangle must name one of them, as
  // Radiance's checkmesh() demands; without any, the mesh object's modifier
  // shades everything and the indices are not used.
  void checkMaterial(std::int64_t& m, const char* what) const {
    if (out_.materials.empty()) {
      m = -1;
      return;
    }
    if (m < 0 || m >= static_cast<std::int64_t>(out_.materials.size())) in_.fail(what);
  }

  // Vertex IDs to indices into the flat vertex list (joiners may name
  // vertices of any patch, so this waits until all are read).
  void resolve() {
    out_.triangles.reserve(raw_.size());
    for (const RawTriangle& r : raw_) {
      MeshTriangle t;
      for (std::size_t k = 0; k < 3; ++k) {
        const std::int64_t id = r.id[k];
        const std::int64_t p = id >> 8, v = id & 0xff;
        if (id < 0 || p >= static_cast<std::int64_t>(patches_.size()) ||
            v >= patches_[static_cast<std::size_t>(p)].vertex_count)
          in_.fail("bad triangle joiner vertex");
        t.vertex[k] = patches_[static_cast<std::size_t>(p)].first_vertex + static_cast<std::uint32_t>(v);
      }
      t.material = static_cast<std::int32_t>(r.material);
      out_.triangles.push_back(t);
    }
  }

  BinaryCursor in_;
  MeshFile out_;
  std::vector<Patch> patches_;
  std::vector<RawTriangle> raw_;
};

}  // namespace

MeshFile readMeshFile(std::span<const std::uint8_t> bytes, const std::string& name) {
  return MeshReader(bytes, name).run();
}

MeshFile loadMeshFile(const std::string& path, const std::string& name) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw rad::IoError(rad::FileLoc{name}, "cannot open mesh file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (f.bad()) throw rad::IoError(rad::FileLoc{name}, "cannot read mesh file");
  return readMeshFile(bytes, name);
}

std::int32_t encodeDirection(const std::array<double, 3>& unit) {
  std::int32_t code = 0;
  std::array<int, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (unit[i] < 0) code |= kNegX << i;
    // A fused multiply-add, as Radiance's build (-mfma) compiles it.
    // A corrupt file's NaN or huge component would make the conversion
    // undefined; a unit vector's components are at most 1.
    const double a = std::isnan(unit[i]) ? 0.0 : std::min(std::abs(unit[i]), 1.0);
    c[i] = static_cast<int>(std::fma(a, kDirScale, .5));
  }
  if (!(c[0] | c[1] | c[2])) return 0;
  // The first fraction is the smaller of x and y; the second the smaller of
  // z and the larger of x and y; the largest component is implied.
  int larger;
  if (c[0] <= c[1]) {
    code |= kFirstIsX | c[0] << kFirstShift;
    larger = c[1];
  } else {
    code |= c[1] << kFirstShift;
    larger = c[0];
  }
  if (c[2] <= larger) code |= kSecondIsZ | c[2] << kSecondShift;
  else code |= larger << kSecondShift;
  return code ? code : kFirstIsX;  // 0 means "no normal"
}

std::array<double, 3> decodeDirection(std::int32_t code) {
  std::array<double, 3> v{0, 0, 0};
  if (code == 0) return v;
  const double d1 = ((code >> kFirstShift) & kFractionMask) / kDirScale;
  const double d2 = ((code >> kSecondShift) & kFractionMask) / kDirScale;
  const double rest = std::sqrt(std::max(0.0, 1.0 - d1 * d1 - d2 * d2));  // corrupt codes: no NaN
  const bool first_x = code & kFirstIsX, second_z = code & kSecondIsZ;
  // Which component each of d1, d2 and the implied rest is.
  const std::size_t i1 = first_x ? 0 : 1;
  const std::size_t i2 = second_z ? 2 : 1 - i1;
  const std::size_t i3 = 3 - i1 - i2;
  v[i1] = d1;
  v[i2] = d2;
  v[i3] = rest;
  if (code & kNegX) v[0] = -v[0];
  if (code & kNegY) v[1] = -v[1];
  if (code & kNegZ) v[2] = -v[2];
  return v;
}

}  // namespace parser

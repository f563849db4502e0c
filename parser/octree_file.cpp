#include "parser/octree_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "parser/error.h"
#include "rad/byte_io.h"

namespace parser {

namespace {

// oconv writes 283 + sizeof(OBJECT) (readoct.c's OCTMAGIC); Radiance reads
// index sizes 1 to 8.
constexpr int kMagicBase = 283;
constexpr int kMaxObjectSize = 8;
// Radiance refuses larger sets on reading (object.h's MAXSET).
constexpr std::int64_t kMaxSet = 511;
constexpr std::string_view kFormat = "Radiance_octree";

enum NodeTag : int { kTagEmpty = 0, kTagSet = 1, kTagTree = 2 };

std::string_view formatValue(std::string_view line) {
  constexpr std::string_view kKey = "FORMAT=";
  if (!line.starts_with(kKey)) return {};
  line.remove_prefix(kKey.size());
  const auto b = line.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  line.remove_prefix(b);
  return line.substr(0, line.find_first_of(" \t\r"));
}

bool isFormatLine(std::string_view line) { return line.starts_with("FORMAT="); }

// The information header: lines up to an empty one (Radiance's getheader).
// Returns the offset after the empty line, or npos when `bytes` ends first.
std::size_t scanHeader(std::string_view bytes, std::vector<std::string_view>& lines) {
  std::size_t pos = 0;
  for (;;) {
    const std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) return std::string_view::npos;
    const std::string_view line = bytes.substr(pos, nl - pos);
    pos = nl + 1;
    if (line.empty() || line == "\r") return pos;
    lines.push_back(line);
  }
}

}  // namespace

OctreeTree::Node OctreeTree::addSet(std::span<const std::int32_t> objects) {
  const std::size_t index = set_begin_.size() - 1;
  if (index > static_cast<std::size_t>(std::numeric_limits<Node>::max() - 2) ||
      set_objects_.size() + objects.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("octree: too many object sets");
  set_objects_.insert(set_objects_.end(), objects.begin(), objects.end());
  set_begin_.push_back(static_cast<std::uint32_t>(set_objects_.size()));
  return -static_cast<Node>(index) - 2;
}

OctreeTree::Node OctreeTree::addTreeNode(const std::array<Node, 8>& kids) {
  const std::size_t index = children_.size() / 8;
  if (index > static_cast<std::size_t>(std::numeric_limits<Node>::max()))
    throw std::length_error("octree: too many tree nodes");
  children_.insert(children_.end(), kids.begin(), kids.end());
  return static_cast<Node>(index);
}

// Reads one octree file from memory, checking each count against the bytes
// that remain before it allocates anything for it.
class OctreeReader {
 public:
  OctreeReader(std::string_view bytes, const std::string& name, const OctreeReadOptions& options)
      : bytes_(bytes), name_(name), options_(options) {}

  OctreeFile read() {
    readHeader();
    const std::int64_t magic = integer(2);
    if (magic - kMagicBase < 1 || magic - kMagicBase > kMaxObjectSize)
      fail("incompatible octree format (magic number " + std::to_string(magic) + ", expected " +
           std::to_string(kMagicBase + 1) + " to " + std::to_string(kMagicBase + kMaxObjectSize) + ")");
    out_.object_size = static_cast<int>(magic - kMagicBase);
    for (int i = 0; i < 3; ++i) out_.cube.origin[static_cast<std::size_t>(i)] = cubeNumber("origin", false);
    out_.cube.size = cubeNumber("size", true);
    for (;;) {
      const std::string_view file = cString("scene file name");
      if (file.empty()) break;
      out_.scene_files.emplace_back(file);
    }
    out_.object_count = integer(out_.object_size);
    if (out_.object_count < 0 || out_.object_count > std::numeric_limits<std::int32_t>::max())
      fail("bad object count " + std::to_string(out_.object_count));
    keep_tree_ = options_.tree || (options_.tree_if_recorded && !out_.frozen());
    readTree();
    if (out_.frozen() && options_.objects) readObjects();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw SceneError(rad::FileLoc{name_}, what); }
  [[noreturn]] void truncated(const char* what) const {
    fail(std::string("truncated octree (ends in the ") + what + ")");
  }

  std::size_t remaining() const { return bytes_.size() - pos_; }

  void readHeader() {
    if (!bytes_.starts_with("#?")) fail("not an octree (no information header)");
    std::vector<std::string_view> lines;
    const std::size_t end = scanHeader(bytes_, lines);
    if (end == std::string_view::npos) truncated("information header");
    for (const std::string_view l : lines) {
      if (isFormatLine(l) && formatValue(l) != kFormat)
        fail("not an octree (FORMAT=" + std::string(formatValue(l)) + ")");
      out_.header.add(std::string(l));
    }
    pos_ = end;
  }

  int byte(const char* what) {
    if (pos_ >= bytes_.size()) truncated(what);
    return static_cast<unsigned char>(bytes_[pos_++]);
  }

  // Radiance's getint: `size` bytes, big-endian, sign-extended.
  std::int64_t integer(int size, const char* what = "object indices") {
    if (remaining() < static_cast<std::size_t>(size)) truncated(what);
    auto first = static_cast<unsigned char>(bytes_[pos_]);
    std::uint64_t r = first & 0x80 ? ~std::uint64_t{0} : 0;
    for (int i = 0; i < size; ++i) r = (r << 8) | static_cast<unsigned char>(bytes_[pos_++]);
    return static_cast<std::int64_t>(r);
  }

  std::string_view cString(const char* what) {
    const std::size_t nul = bytes_.find('\0', pos_);
    if (nul == std::string_view::npos) truncated(what);
    const std::string_view s = bytes_.substr(pos_, nul - pos_);
    pos_ = nul + 1;
    return s;
  }

  double cubeNumber(const char* what, bool positive) {
    const std::string_view text = cString("cube");
    std::string_view digits = text;
    if (digits.starts_with('+')) digits.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v) ||
        (positive && !(v > 0.0)))
      fail(std::string("bad cube ") + what + " '" + std::string(text) + "'");
    return v;
  }

  // One set: its count, then that many object indices, each an object of
  // the octree.
  OctreeTree::Node readSet() {
    const std::int64_t n = integer(out_.object_size, "object set");
    if (n < 0 || n > kMaxSet) fail("damaged octree (a set of " + std::to_string(n) + " objects)");
    if (remaining() / static_cast<std::size_t>(out_.object_size) < static_cast<std::size_t>(n))
      truncated("object set");
    set_.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int64_t o = integer(out_.object_size);
      if (o < 0 || o >= out_.object_count)
        fail("damaged octree (a set names object " + std::to_string(o) + " of " +
             std::to_string(out_.object_count) + ")");
      set_.push_back(static_cast<std::int32_t>(o));
    }
    return keep_tree_ ? out_.tree.addSet(set_) : OctreeTree::kEmpty;
  }

  // A leaf, or a tree node whose children come next (kTreePending).
  static constexpr OctreeTree::Node kTreePending = std::numeric_limits<OctreeTree::Node>::min();

  OctreeTree::Node readNodeStart() {
    switch (byte("tree")) {
      case kTagEmpty:
        return OctreeTree::kEmpty;
      case kTagSet:
        return readSet();
      case kTagTree:
        // Eight children of at least one byte each must follow.
        if (remaining() < 8) truncated("tree");
        return kTreePending;
      default:
        fail("damaged octree (bad node type " + std::to_string(static_cast<unsigned char>(bytes_[pos_ - 1])) + ")");
    }
  }

  // The pre-ordered tree, without recursion (a corrupt file may nest as
  // deep as it is long). Each pending tree node is a slot in `stack`.
  void readTree() {
    struct Pending {
      std::array<OctreeTree::Node, 8> kids;
      int next = 0;
    };
    std::vector<Pending> stack;
    OctreeTree::Node done = readNodeStart();
    if (done == kTreePending) stack.emplace_back();
    while (!stack.empty()) {
      Pending& top = stack.back();
      if (top.next == 8) {
        done = keep_tree_ ? out_.tree.addTreeNode(top.kids) : OctreeTree::kEmpty;
        stack.pop_back();
        if (stack.empty()) break;
        Pending& parent = stack.back();
        parent.kids[static_cast<std::size_t>(parent.next++)] = done;
        continue;
      }
      const OctreeTree::Node n = readNodeStart();
      if (n == kTreePending)
        stack.emplace_back();
      else
        top.kids[static_cast<std::size_t>(top.next++)] = n;
    }
    out_.tree.setRoot(keep_tree_ ? done : OctreeTree::kEmpty);
  }

  // The frozen scene (sceneio.c's readscene): the type table, then objects.
  void readObjects() {
    std::vector<std::string_view> type_names;
    for (;;) {
      const std::string_view t = cString("type table");
      if (t.empty()) break;
      type_names.push_back(t);
    }
    Scene scene;
    // Room for the objects at once, no more than the bytes left can hold:
    // each takes a type byte, its modifier, a name's NUL and two counts.
    const auto least = static_cast<std::size_t>(out_.object_size) + 6;
    scene.reserve(std::min(static_cast<std::size_t>(out_.object_count), remaining() / least));
    const std::uint32_t source = scene.addIndexedSource(name_);
    std::vector<std::string_view> strings;
    std::vector<double> reals;
    for (std::uint32_t number = 0;; ++number) {
      const auto object_fail = [&](const std::string& what) {
        throw SceneError(Place{rad::FileLoc{name_}, "object " + std::to_string(number)}, what);
      };
      const int t = static_cast<signed char>(byte("objects"));
      if (t == -1) break;
      if (number >= out_.object_count)
        object_fail("more objects than the octree's count of " + std::to_string(out_.object_count));
      if (t < 0 || static_cast<std::size_t>(t) >= type_names.size())
        object_fail("type index " + std::to_string(t) + " is not in the type table (" +
                    std::to_string(type_names.size()) + " types)");
      const auto type = findType(type_names[static_cast<std::size_t>(t)]);
      if (!type) object_fail("unknown type '" + std::string(type_names[static_cast<std::size_t>(t)]) + "'");
      const std::int64_t modifier = integer(out_.object_size, "objects");
      if (modifier < -1 || modifier > std::numeric_limits<std::int32_t>::max())
        object_fail("bad modifier index " + std::to_string(modifier));
      const std::string_view name = cString("objects");
      const std::int64_t ns = integer(2, "objects");
      if (ns < 0) object_fail("bad string argument count " + std::to_string(ns));
      if (remaining() < static_cast<std::size_t>(ns)) truncated("objects");  // each string takes a byte at least
      strings.clear();
      for (std::int64_t i = 0; i < ns; ++i) strings.push_back(cString("objects"));
      const std::int64_t nr = integer(2, "objects");
      if (nr < 0) object_fail("bad real argument count " + std::to_string(nr));
      if (remaining() / 5 < static_cast<std::size_t>(nr)) truncated("objects");
      reals.clear();
      for (std::int64_t i = 0; i < nr; ++i) {
        std::array<std::uint8_t, 5> b{};
        for (auto& c : b) c = static_cast<std::uint8_t>(bytes_[pos_++]);
        reals.push_back(decodePortableReal(b));
      }
      scene.appendIndexed(IndexedObject{*type, static_cast<std::int32_t>(modifier), name, strings, reals}, source,
                          number);
    }
    if (static_cast<std::int64_t>(scene.objects().size()) != out_.object_count)
      fail("bad object count (" + std::to_string(out_.object_count) + " in the octree's count, " +
           std::to_string(scene.objects().size()) + " in its scene)");
    out_.scene = std::move(scene);
  }

  std::string_view bytes_;
  const std::string& name_;
  const OctreeReadOptions& options_;
  std::size_t pos_ = 0;
  bool keep_tree_ = true;
  std::vector<std::int32_t> set_;
  OctreeFile out_;
};

bool looksLikeOctree(std::string_view head) {
  if (!head.starts_with("#?")) return false;
  std::vector<std::string_view> lines;
  const std::size_t end = scanHeader(head, lines);
  bool no_format = true;
  for (const std::string_view l : lines) {
    if (!isFormatLine(l)) continue;
    if (formatValue(l) == kFormat) return true;
    no_format = false;
  }
  if (!no_format || end == std::string_view::npos || head.size() - end < 2) return false;
  const int magic = (static_cast<unsigned char>(head[end]) << 8) | static_cast<unsigned char>(head[end + 1]);
  return magic > kMagicBase && magic <= kMagicBase + kMaxObjectSize;
}

OctreeFile readOctree(std::string_view bytes, const std::string& name, const OctreeReadOptions& options) {
  return OctreeReader(bytes, name, options).read();
}

namespace {

// A regular file mapped read-only: the reader parses the page cache in place,
// without copying (nor zero-filling a buffer for) an octree of many MB.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
      flags |= MAP_POPULATE;  // all of it is read: one fault-in rather than one a page
#endif
      void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, flags, fd, 0);
      if (p != MAP_FAILED) {
        data_ = p;
        size_ = static_cast<std::size_t>(st.st_size);
      }
    }
    ::close(fd);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() {
    if (data_) ::munmap(data_, size_);
  }
  bool mapped() const { return data_ != nullptr; }
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace

OctreeFile readOctreeFile(const std::string& path, const OctreeReadOptions& options) {
  if (path != "-") {
    const MappedFile mapped(path);
    if (mapped.mapped()) return readOctree(mapped.bytes(), path, options);
  }
  // Standard input, pipes, empty files and what cannot be mapped (the
  // reader says why a file cannot be opened).
  const std::vector<std::uint8_t> bytes = rad::ByteInput::open(path).readRest();
  const std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return readOctree(view, path == "-" ? "standard input" : path, options);
}

std::array<std::uint8_t, 5> encodePortableReal(double value) {
  // putflt: a 31-bit mantissa (frexp's, truncated) and a signed exponent
  // byte; beyond the exponent's range it saturates or flushes to zero.
  std::int64_t m = 0;
  int e = 0;
  if (std::isnan(value)) {
    m = 0;
  } else if (std::isinf(value)) {
    m = value > 0 ? 0x7fffffff : -0x7fffffff;
    e = 127;
  } else {
    m = static_cast<std::int64_t>(std::frexp(value, &e) * 0x7fffffff);
    if (e > 127) {
      m = m > 0 ? 0x7fffffff : -0x7fffffff;
      e = 127;
    } else if (e < -128) {
      m = 0;
      e = 0;
    }
  }
  const auto u = static_cast<std::uint32_t>(static_cast<std::int32_t>(m));
  return {static_cast<std::uint8_t>(u >> 24), static_cast<std::uint8_t>(u >> 16), static_cast<std::uint8_t>(u >> 8),
          static_cast<std::uint8_t>(u), static_cast<std::uint8_t>(static_cast<std::int8_t>(e))};
}

double decodePortableReal(std::span<const std::uint8_t, 5> b) {
  const auto m = static_cast<std::int32_t>((std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) |
                                           (std::uint32_t{b[2]} << 8) | std::uint32_t{b[3]});
  if (m == 0) return 0.0;  // the exponent byte is ignored then
  // getflt: the mantissa's midpoint (a half away from zero), scaled.
  const double d = (static_cast<double>(m) + 0.5 - (m < 0 ? 1 : 0)) * (1.0 / 0x7fffffff);
  // ldexp by a multiplication: 2^e for e in [-128, 127] is a normal double
  // and d is at least 2^-32 in magnitude, so the product is exact, as
  // ldexp's is (a frozen octree's million objects have ten reals each).
  const int e = static_cast<std::int8_t>(b[4]);
  return d * std::bit_cast<double>(static_cast<std::uint64_t>(1023 + e) << 52);
}

}  // namespace parser

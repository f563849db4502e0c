#include "parser/binary_objects.h"

#include <cmath>
#include <cstring>
#include <optional>

namespace parser {

void BinaryCursor::fail(const std::string& what) const { throw SceneError(rad::FileLoc{name_}, what); }

void BinaryCursor::require(std::size_t n) {
  if (n > remaining()) truncated();
}

void BinaryCursor::skip(std::size_t n) {
  require(n);
  pos_ += n;
}

std::int64_t BinaryCursor::integer(int size) {
  require(static_cast<std::size_t>(size));
  // The first byte carries the sign; the rest follow most significant first.
  auto r = static_cast<std::int64_t>(static_cast<std::int8_t>(bytes_[pos_++]));
  for (int k = 1; k < size; ++k) r = static_cast<std::int64_t>(static_cast<std::uint64_t>(r) << 8) | bytes_[pos_++];
  return r;
}

std::string_view BinaryCursor::string() {
  const auto* start = bytes_.data() + pos_;
  const void* nul = std::memchr(start, 0, remaining());
  if (!nul) truncated();
  const auto n = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - start);
  pos_ += n + 1;
  return {reinterpret_cast<const char*>(start), n};
}

double BinaryCursor::real() {
  const std::int64_t mantissa = integer(4);
  const std::int64_t exponent = integer(1);  // present even when the mantissa is 0
  if (mantissa == 0) return 0.0;
  // The mantissa is a fraction of 0x7fffffff, rounded to the middle of its step.
  const double d = (static_cast<double>(mantissa) + (mantissa < 0 ? -0.5 : 0.5)) / 2147483647.0;
  return std::ldexp(d, static_cast<int>(exponent));
}

std::vector<BinaryObject> readBinaryObjects(BinaryCursor& in, int object_size) {
  // The writer's type names, in its order: objects refer to them by index.
  std::vector<std::optional<Type>> types;
  for (;;) {
    const std::string_view name = in.string();
    if (name.empty()) break;
    if (types.size() >= 128) in.fail("too many object types");  // indices are one signed byte
    types.push_back(findType(name));
  }
  std::vector<BinaryObject> objects;
  for (;;) {
    const auto type_index = in.integer(1);
    if (type_index == -1) break;  // the terminator
    if (type_index < 0 || static_cast<std::size_t>(type_index) >= types.size() || !types[static_cast<std::size_t>(type_index)])
      in.fail("reference to unknown object type");
    BinaryObject o;
    o.type = *types[static_cast<std::size_t>(type_index)];
    const std::int64_t modifier = in.integer(object_size);
    if (modifier < -1 || modifier >= static_cast<std::int64_t>(objects.size()))
      in.fail("bad modifier index " + std::to_string(modifier) + " for object " + std::to_string(objects.size()));
    o.modifier = static_cast<std::int32_t>(modifier);
    o.name = std::string(in.string());
    const std::string where = std::string(typeName(o.type)) + " '" + o.name + "'";
    const std::int64_t nstrings = in.integer(2);
    // A binary alias keeps its target's name as its one string.
    const bool strings_ok = o.type == Type::alias ? nstrings == 0 || nstrings == 1
                                                  : typeInfo(o.type).strings.allows(static_cast<std::uint64_t>(nstrings));
    if (nstrings < 0 || !strings_ok)
      in.fail(where + ": bad # string arguments");
    in.require(static_cast<std::size_t>(nstrings));  // each string is at least its NUL
    o.strings.reserve(static_cast<std::size_t>(nstrings));
    for (std::int64_t k = 0; k < nstrings; ++k) o.strings.emplace_back(in.string());
    const std::int64_t nreals = in.integer(2);
    if (nreals < 0 || !typeInfo(o.type).reals.allows(static_cast<std::uint64_t>(nreals)))
      in.fail(where + ": bad # real arguments");
    in.require(static_cast<std::size_t>(nreals) * 5);
    o.reals.reserve(static_cast<std::size_t>(nreals));
    for (std::int64_t k = 0; k < nreals; ++k) o.reals.push_back(in.real());
    objects.push_back(std::move(o));
  }
  return objects;
}

}  // namespace parser

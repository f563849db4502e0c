#pragma once
// Radiance's portable binary encodings (portio.c and sceneio.c), as compiled
// meshes and frozen octrees store them: big-endian signed integers of 1 to 8
// bytes, NUL-terminated strings, reals as a 4-byte mantissa and a 1-byte
// exponent, and object lists (a table of type names, then each object's type
// index, modifier index, name and arguments). Every read is checked against
// what is left of the input, so corrupt counts fail before anything is
// allocated for them.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "parser/error.h"
#include "parser/types.h"

namespace parser {

// Reads one binary input held in memory; errors are SceneErrors naming it
// ("mesh.rtm: truncated mesh file").
class BinaryCursor {
 public:
  // `what` names the kind of input in the truncation message ("mesh file").
  BinaryCursor(std::span<const std::uint8_t> bytes, std::string name, std::string what)
      : bytes_(bytes), name_(std::move(name)), what_(std::move(what)) {}

  const std::string& name() const { return name_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool atEnd() const { return pos_ == bytes_.size(); }

  // A `size`-byte big-endian integer, sign-extended (getint()).
  std::int64_t integer(int size);
  int byte() { return static_cast<int>(integer(1)) & 0xff; }
  // A NUL-terminated string.
  std::string_view string();
  // A real (getflt()).
  double real();
  // Skips n bytes.
  void skip(std::size_t n);
  // Fails unless at least n more bytes follow: for a count read from the
  // input, before anything is sized by it.
  void require(std::size_t n);

  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void truncated() const { fail("truncated " + what_); }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  std::string name_;
  std::string what_;
};

// One object of a binary object list, its modifier an index relative to the
// list's first object (kVoid: void).
struct BinaryObject {
  Type type = Type::polygon;
  std::int32_t modifier = -1;
  std::string name;
  std::vector<std::string> strings;
  std::vector<double> reals;
};

// Reads an object list (readscene()) whose modifier indices are `object_size`
// bytes. Each modifier must be void or an earlier object of the list, and each
// object's argument counts must suit its type.
std::vector<BinaryObject> readBinaryObjects(BinaryCursor& in, int object_size);

}  // namespace parser

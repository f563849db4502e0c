#pragma once
// Reads the statements of one large scene text on several threads, giving
// them back in order exactly as StatementReader would read them one after
// another (same objects, lines, commands and errors).
//
// Where a statement starts depends on everything before it (a quoted string
// may span lines; '#' and '!' only start a comment or a command at the start
// of a statement), so the text cannot simply be cut at line ends. Instead
// each piece is read speculatively from the first line start in it, as if a
// statement began there, resuming at the next line after anything that does
// not read (a count line, the middle of an object). Reading from a position
// always gives the same statements, so once the reading of the piece before
// ends exactly where the speculative reading has a statement start, the rest
// of that piece is right. Where they do not meet, the statements are read
// one at a time from where the previous piece ended until they do. The
// result does not depend on the number of pieces or threads.
//
// Commands are not run here: they come back as statements, in order, for
// the caller to run (their output is a stream of its own).
//
// Usage:
//   ParallelStatements statements(text, StreamOrigin::file("scene.rad"));
//   statements.forEach([&](const ReadStatement& s) { ... });
#include <cstdint>
#include <exception>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "parser/arena.h"
#include "parser/error.h"
#include "parser/reader.h"
#include "parser/types.h"

namespace parser {

// One statement as forEach() gives it. The views last until forEach returns.
struct ReadStatement {
  StatementReader::Kind kind = StatementReader::Kind::comment;
  // Objects.
  Type type = Type::polygon;
  int line = 0;  // the object's first line, or the command's
  std::string_view modifier, name, alias_target;
  std::span<const std::string_view> strings;  // lasting aliases: {alias_target}
  std::span<const double> reals;
  // Commands: the line after '!'.
  std::string_view command;
  // True: the views point into the arenas takeArenas() gives, and last as
  // long as those. False: they last until forEach returns.
  bool lasting = false;
};

class ParallelStatements {
 public:
  // Texts shorter than this are not worth splitting.
  static constexpr std::size_t kMinParallelBytes = std::size_t{1} << 22;

  // Pieces are about this large.
  static constexpr std::size_t kPieceBytes = std::size_t{1} << 21;

  // Reads `text` (which must outlive this object), placed by `origin`, in
  // pieces of about `piece_bytes` (tests make them small).
  ParallelStatements(std::string_view text, StreamOrigin origin, std::size_t piece_bytes = kPieceBytes);
  ~ParallelStatements();
  ParallelStatements(const ParallelStatements&) = delete;
  ParallelStatements& operator=(const ParallelStatements&) = delete;

  // Calls `use` for each statement in order. An error in the text is thrown
  // (as StatementReader throws it) when its turn comes, after the
  // statements before it; exceptions from `use` pass through.
  void forEach(const std::function<void(const ReadStatement&)>& use) const;
  // After forEach: the storage of the statements' names and arguments.
  std::vector<ArenaSet> takeArenas();

 private:
  struct Piece;
  std::string_view text_;
  StreamOrigin origin_;
  std::vector<Piece> pieces_;
};

}  // namespace parser

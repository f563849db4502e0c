#include "parser/parallel_reader.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include <tbb/parallel_for.h>

#include "parser/lexer.h"

namespace parser {

namespace {

constexpr std::size_t kNoStop = std::numeric_limits<std::size_t>::max();

inline bool isSpace(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

// A statement read by a piece; its text and numbers live in the piece's
// arenas.
struct Record {
  StatementReader::Kind kind = StatementReader::Kind::comment;
  bool error = false;  // `error_index` says which
  Type type = Type::polygon;
  int line = 0;
  std::uint32_t error_index = 0;
  std::string_view modifier, name;  // a command's text is `name`
  // An alias's target is its one string.
  const std::string_view* strings = nullptr;
  const double* reals = nullptr;
  std::uint32_t string_count = 0, real_count = 0;
};

}  // namespace

struct ParallelStatements::Piece {
  std::size_t begin = 0, end = 0;  // where the piece's statements start
  int first_line = 1;
  std::vector<std::size_t> starts;  // of records[i], ascending
  std::vector<Record> records;
  ArenaSet arenas;
  std::vector<std::exception_ptr> errors;
  std::size_t stop = kNoStop;  // the first statement start at or after `end`
  int stop_line = 0;

  void record(std::size_t at, StatementReader::Kind kind, const StatementReader& reader) {
    Record r;
    r.kind = kind;
    if (kind == StatementReader::Kind::command) {
      r.line = reader.commandLine();
      r.name = arenas.save(reader.command());
    } else if (kind == StatementReader::Kind::object) {
      const RawObject& o = reader.object();
      r.type = o.type;
      r.line = o.line;
      r.modifier = arenas.save(o.modifier);
      r.name = arenas.save(o.name);
      const std::size_t n = o.type == Type::alias ? 1 : o.string_count;
      if (n > 0) {
        const auto strings = arenas.strings.allocate(n);
        if (o.type == Type::alias)
          strings[0] = arenas.save(o.alias_target);
        else
          for (std::size_t i = 0; i < n; ++i) strings[i] = arenas.save(o.strings[i]);
        r.strings = strings.data();
        r.string_count = static_cast<std::uint32_t>(n);
      }
      if (!o.reals.empty()) {
        const auto reals = arenas.reals.allocate(o.reals.size());
        std::copy(o.reals.begin(), o.reals.end(), reals.begin());
        r.reals = reals.data();
        r.real_count = static_cast<std::uint32_t>(reals.size());
      }
    }
    starts.push_back(at);
    records.push_back(r);
  }

  // Reads from `begin` until a statement would start at or after `end`
  // (speculatively: see the header).
  void read(std::string_view text, const StreamOrigin& origin) {
    records.reserve((end - begin) / 64);
    std::size_t base = begin;
    int line = first_line;
    for (;;) {
      Input in = Input::view(text.substr(base), line);
      StatementReader reader(in, origin);
      for (;;) {
        const int c = peekNonspace(in);
        const std::size_t at = base + in.offset();
        if (c == Input::kEof || at >= end) {
          stop = at;
          stop_line = in.line();
          return;
        }
        const int at_line = in.line();
        StatementReader::Kind kind;
        try {
          kind = reader.next();
        } catch (...) {
          Record r;
          r.error = true;
          r.error_index = static_cast<std::uint32_t>(errors.size());
          errors.push_back(std::current_exception());
          starts.push_back(at);
          records.push_back(r);
          // Try again from the next line; reading from here on is of use
          // only if the statements before were not read in step anyway.
          const std::size_t newline = text.find('\n', at);
          if (newline == std::string_view::npos || newline + 1 >= end) return;  // stop stays kNoStop
          line = at_line + 1 + static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(at),
                                                           text.begin() + static_cast<std::ptrdiff_t>(newline), '\n'));
          base = newline + 1;
          break;
        }
        record(at, kind, reader);
      }
    }
  }

  static ReadStatement statement(const Record& r) {
    ReadStatement s;
    s.kind = r.kind;
    s.type = r.type;
    s.line = r.line;
    s.lasting = true;
    if (r.kind == StatementReader::Kind::command) {
      s.command = r.name;
    } else if (r.kind == StatementReader::Kind::object) {
      s.modifier = r.modifier;
      s.name = r.name;
      if (r.type == Type::alias) s.alias_target = r.strings[0];
      s.strings = std::span<const std::string_view>(r.strings, r.string_count);
      s.reals = std::span<const double>(r.reals, r.real_count);
    }
    return s;
  }
};

ParallelStatements::ParallelStatements(std::string_view text, StreamOrigin origin, std::size_t piece_bytes)
    : text_(text), origin_(std::move(origin)) {
  // Pieces begin at line starts, in increasing order.
  const std::size_t count = std::max<std::size_t>(1, text.size() / std::max<std::size_t>(piece_bytes, 1));
  std::vector<std::size_t> begins{0};
  for (std::size_t k = 1; k < count; ++k) {
    const std::size_t newline = text.find('\n', k * (text.size() / count));
    if (newline == std::string_view::npos) break;
    if (newline + 1 > begins.back() && newline + 1 < text.size()) begins.push_back(newline + 1);
  }
  pieces_.resize(begins.size());
  std::vector<int> newlines(begins.size());
  for (std::size_t k = 0; k < pieces_.size(); ++k) {
    pieces_[k].begin = begins[k];
    pieces_[k].end = k + 1 < begins.size() ? begins[k + 1] : text.size();
  }
  tbb::parallel_for(std::size_t{0}, pieces_.size(), [&](std::size_t k) {
    const auto from = text.begin() + static_cast<std::ptrdiff_t>(pieces_[k].begin);
    newlines[k] = static_cast<int>(std::count(from, text.begin() + static_cast<std::ptrdiff_t>(pieces_[k].end), '\n'));
  });
  for (std::size_t k = 1; k < pieces_.size(); ++k) pieces_[k].first_line = pieces_[k - 1].first_line + newlines[k - 1];
  tbb::parallel_for(std::size_t{0}, pieces_.size(), [&](std::size_t k) {
    pieces_[k].read(text, origin_);
  });
}

ParallelStatements::~ParallelStatements() = default;

std::vector<ArenaSet> ParallelStatements::takeArenas() {
  std::vector<ArenaSet> arenas;
  arenas.reserve(pieces_.size());
  for (Piece& p : pieces_) arenas.push_back(std::move(p.arenas));
  pieces_.clear();
  return arenas;
}

void ParallelStatements::forEach(const std::function<void(const ReadStatement&)>& use) const {
  std::size_t at = 0;
  int line = 1;
  std::size_t k = 0;
  std::vector<std::string_view> strings;
  for (;;) {
    while (at < text_.size() && isSpace(text_[at])) line += text_[at++] == '\n';
    if (at >= text_.size()) return;
    while (pieces_[k].end <= at) ++k;  // the last piece ends at the end of the text
    const Piece& piece = pieces_[k];
    const auto found = std::lower_bound(piece.starts.begin(), piece.starts.end(), at);
    if (found != piece.starts.end() && *found == at) {
      // In step: the rest of this piece is what reading on would give (up
      // to an error, which is then the text's, or to `stop`).
      for (auto i = static_cast<std::size_t>(found - piece.starts.begin()); i < piece.records.size(); ++i) {
        const Record& r = piece.records[i];
        if (r.error) std::rethrow_exception(piece.errors[r.error_index]);
        if (r.kind != StatementReader::Kind::comment) use(piece.statement(r));
      }
      at = piece.stop;
      line = piece.stop_line;
      continue;
    }
    // Out of step: read one statement here.
    Input in = Input::view(text_.substr(at), line);
    StatementReader reader(in, origin_);
    const StatementReader::Kind kind = reader.next();
    ReadStatement s;
    s.kind = kind;
    if (kind == StatementReader::Kind::command) {
      s.line = reader.commandLine();
      s.command = reader.command();
    } else if (kind == StatementReader::Kind::object) {
      const RawObject& o = reader.object();
      s.type = o.type;
      s.line = o.line;
      s.modifier = o.modifier;
      s.name = o.name;
      if (o.type == Type::alias) s.alias_target = o.alias_target;
      strings.assign(o.strings.begin(), o.strings.begin() + static_cast<std::ptrdiff_t>(o.string_count));
      s.strings = strings;
      s.reals = o.reals;
    }
    if (kind != StatementReader::Kind::comment && kind != StatementReader::Kind::end) use(s);
    at += in.offset();
    line = in.line();
  }
}

}  // namespace parser

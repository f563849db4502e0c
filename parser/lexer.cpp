#include "parser/lexer.h"

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>

#include "rad/error.h"

namespace parser {
namespace {

constexpr std::size_t kBufferSize = 1 << 16;

inline bool isSpace(int c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }
inline bool isQuote(int c) { return c == '"' || c == '\''; }

}  // namespace

Input::Input(std::string text) : buf_(text.begin(), text.end()), end_(buf_.size()) {}

Input Input::openFile(const std::string& path, const std::string& display_name) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr)
    throw rad::IoError(rad::FileLoc{display_name},
                       std::string("cannot open file: ") + std::strerror(errno));
  Input in;
  in.file_ = f;
  in.own_file_ = true;
  in.name_ = display_name;
  in.buf_.resize(kBufferSize);
  return in;
}

Input Input::standardInput() {
  Input in;
  in.file_ = stdin;
  in.name_ = "standard input";
  in.buf_.resize(kBufferSize);
  return in;
}

Input::~Input() {
  if (own_file_ && file_ != nullptr) std::fclose(file_);
}

bool Input::refill() {
  if (file_ == nullptr) return false;
  // Keep the last character so that unget() after a refill still works.
  std::size_t keep = 0;
  if (end_ > 0) {
    buf_[0] = buf_[end_ - 1];
    keep = 1;
  }
  const std::size_t n = std::fread(buf_.data() + keep, 1, buf_.size() - keep, file_);
  if (n == 0) {
    if (std::ferror(file_))
      throw rad::IoError(rad::FileLoc{name_}, std::string("read error: ") + std::strerror(errno));
    pos_ = end_ = keep;
    return false;
  }
  pos_ = keep;
  end_ = keep + n;
  return true;
}

bool Input::takePlainWord(std::string& word) {
  for (;;) {
    while (pos_ < end_) {
      const char c = buf_[pos_];
      if (!isSpace(static_cast<unsigned char>(c))) break;
      if (c == '\n') ++line_;
      ++pos_;
    }
    if (pos_ < end_) break;
    if (!refill()) return false;
  }
  std::size_t i = pos_;
  while (i < end_) {
    const char c = buf_[i];
    if (isSpace(static_cast<unsigned char>(c))) break;
    if (isQuote(c)) return false;
    ++i;
  }
  if (i == end_) return false;  // may continue in the next buffer: slow path
  word.assign(buf_.data() + pos_, i - pos_);
  pos_ = i;
  return true;
}

int peekNonspace(Input& in) {
  int c;
  do c = in.get();
  while (isSpace(c));
  if (c != Input::kEof) in.unget();
  return c;
}

bool readWord(Input& in, std::string& word) {
  if (in.takePlainWord(word)) return true;
  word.clear();
  int c;
  do c = in.get();
  while (isSpace(c));
  if (c == Input::kEof) return false;
  int quote = 0;
  // A quote character toggles quoting anywhere in the word and is dropped.
  for (; c != Input::kEof; c = in.get()) {
    if (quote != 0 && c == quote) {
      quote = 0;
    } else if (quote == 0 && isQuote(c)) {
      quote = c;
    } else {
      if (quote == 0 && isSpace(c)) {
        in.unget();
        break;
      }
      word.push_back(static_cast<char>(c));
    }
  }
  return true;
}

void readCommandLine(Input& in, std::string& line) {
  line.clear();
  for (int c = in.get(); c != Input::kEof; c = in.get()) {
    if (c == '\r') {  // old Macintosh line ends count as newlines
      const int d = in.get();
      if (d != '\n' && d != Input::kEof) in.unget();
      c = '\n';
    }
    if (c == '\n' && (line.empty() || line.back() != '\\')) break;
    line.push_back(static_cast<char>(c));
  }
}

void readRestOfLine(Input& in, std::string& text) {
  text.clear();
  for (int c = in.get(); c != Input::kEof; c = in.get()) {
    text.push_back(static_cast<char>(c));
    if (c == '\n') break;
  }
}

bool isIntegerWord(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (!isDigit(s[i])) return false;
  return true;
}

bool isRealWord(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  if (i < n && (s[i] == '-' || s[i] == '+')) ++i;
  std::size_t digits = 0;
  while (i < n && isDigit(s[i])) ++i, ++digits;
  if (i < n && s[i] == '.') {
    ++i;
    while (i < n && isDigit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    return isIntegerWord(s.substr(i));
  }
  return i == n;
}

namespace {

// Exact powers of ten up to 1e22 (all representable in a double).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// Plain decimals with at most 15 significant digits and no exponent: the
// digits form an exact integer m < 2^53 and 10^k is exact, so m / 10^k is one
// correctly rounded operation, the same double strtod gives. Most scene
// numbers take this path; nullopt sends the rest to from_chars.
std::optional<double> fastDecimal(std::string_view s) {
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) negative = s[i++] == '-';
  std::uint64_t m = 0;
  int digits = 0, fraction = 0;
  bool seen_point = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '.' && !seen_point) {
      seen_point = true;
      continue;
    }
    if (!isDigit(c)) return std::nullopt;
    if (m != 0 || c != '0') ++digits;
    if (digits > 15) return std::nullopt;
    m = m * 10 + static_cast<std::uint64_t>(c - '0');
    fraction += seen_point;
  }
  const double v = static_cast<double>(m) / kPow10[fraction > 22 ? 0 : fraction];
  if (fraction > 22) return std::nullopt;
  return negative ? -v : v;
}

}  // namespace

double toReal(std::string_view s) {
  if (const auto fast = fastDecimal(s)) return *fast;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);  // from_chars takes no '+'
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range) {
    // atof gives +-HUGE_VAL or 0 here; keep that behaviour.
    return std::strtod(std::string(s).c_str(), nullptr);
  }
  return v;
}

std::optional<long long> toInteger(std::string_view s) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

void appendWord(std::string& out, std::string_view s) {
  bool has_space = false;
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (isSpace(static_cast<unsigned char>(s[i])))
      has_space = true;
    else if (i > 0 && s[i] == '"' && i + 1 < s.size())
      quote = '\'';
    else if (i > 0 && s[i] == '\'' && i + 1 < s.size())
      quote = '"';
  }
  if (s.empty() || has_space || quote != 0) {
    if (quote == 0) quote = '"';
    out += quote;
    out += s;
    out += quote;
  } else {
    out += s;
  }
}

}  // namespace parser

#include "parser/xform.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>

#include "parser/error.h"
#include "parser/lexer.h"
#include "parser/reader.h"
#include "parser/transform_args.h"
#include "rad/raypath.h"

namespace parser {

// Sums of products use fused multiply-adds in the order a compiler contracts
// a*b + c*d + e*f, as Radiance's own build does, so that our last digits
// match real xform's more often (the conformance tolerance does not need it).
namespace {
inline double dot3(double a0, double b0, double a1, double b1, double a2, double b2) {
  return std::fma(a2, b2, std::fma(a1, b1, a0 * b0));
}
}  // namespace

std::array<double, 3> Transform::vector(const double* v) const {
  return {dot3(v[0], m[0][0], v[1], m[1][0], v[2], m[2][0]), dot3(v[0], m[0][1], v[1], m[1][1], v[2], m[2][1]),
          dot3(v[0], m[0][2], v[1], m[1][2], v[2], m[2][2])};
}

std::array<double, 3> Transform::point(const double* p) const {
  auto r = vector(p);
  r[0] += m[3][0];
  r[1] += m[3][1];
  r[2] += m[3][2];
  return r;
}

namespace {

using Matrix = std::array<std::array<double, 4>, 4>;

Matrix identity() { return Transform{}.m; }

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      r[i][j] = std::fma(a[i][3], b[3][j], std::fma(a[i][2], b[2][j], std::fma(a[i][1], b[1][j], a[i][0] * b[0][j])));
    }
  return r;
}

// atoi: the leading number, garbage ignored, as xform's own conversion.
int lenientInt(const std::string& s) { return std::atoi(s.c_str()); }

void appendG(std::string& out, const char* format, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, v);
  out.append(buf, static_cast<std::size_t>(n));
}
void g18(std::string& out, double v) { appendG(out, " %18.12g", v); }
void g12(std::string& out, double v) { appendG(out, " %12.6g", v); }

// What every recursive invocation (arrays, -f) shares.
struct Shared {
  const std::function<const std::string&()>& read_stdin;
  const CommandContext& ctx;
  std::string& out;
};

class Run {
 public:
  Run(const std::vector<std::string>& av, Shared& shared) : av_(av), sh_(shared) {}
  void main();

 private:
  void argFile(std::size_t fi);
  void array(std::size_t ai);
  void stream(Input& in, const StreamOrigin& origin, const std::string& cwd);
  void command(const StatementReader& reader, const std::string& cwd);
  void object(const StatementReader& reader);
  void addTransform(const RawObject& o);
  void stringsLine(const RawObject& o);

  const std::vector<std::string>& av_;
  Shared& sh_;
  std::size_t xfa_ = 0;  // first transform word
  std::size_t xac_ = 0;  // first file name
  Transform tot_;
  bool reverse_ = false;
  bool invert_ = false;
  bool expand_ = true;
  const std::string* newmod_ = nullptr;
  std::string idprefix_;
  bool have_prefix_ = false;
};

void Run::main() {
  for (std::size_t a = 1; a < av_.size(); ++a)
    if (av_[a] == "-f") return argFile(a);
  for (std::size_t a = 1; a < av_.size(); ++a)
    if (av_[a] == "-a") return array(a);

  std::size_t a = 1;
  for (; a < av_.size(); ++a) {
    const std::string& w = av_[a];
    if (w.size() < 2 || w[0] != '-') break;
    const bool last = a + 1 >= av_.size();
    if (w == "-m" && !last) {
      ++a;
      if (newmod_ == nullptr) newmod_ = &av_[a];
    } else if (w == "-n" && !last) {
      ++a;
      idprefix_ = have_prefix_ ? idprefix_ + "." + av_[a] : av_[a];
      have_prefix_ = true;
    } else if (w == "-c") {
      expand_ = false;
    } else if (w == "-e") {
      expand_ = true;
    } else if (w == "-I") {
      invert_ = !invert_;
    } else {
      break;
    }
  }
  xfa_ = a;
  a += parseTransform(av_, a, tot_);
  reverse_ = tot_.scale < 0;
  if (reverse_) tot_.scale = -tot_.scale;
  if (invert_) reverse_ = !reverse_;
  if (a < av_.size() && av_[a][0] == '-') throw SceneError("command line error at '" + av_[a] + "'");
  xac_ = a;

  std::string& out = sh_.out;
  if (out.size() > sh_.ctx.max_output) throw SceneError("output exceeds " + std::to_string(sh_.ctx.max_output) + " bytes");
  out += '#';
  for (std::size_t i = 0; i < xac_; ++i) {
    out += ' ';
    out += av_[i];
  }
  out += '\n';

  if (xac_ == av_.size()) {
    if (!sh_.read_stdin) throw SceneError("no standard input to read (give xform a file name)");
    Input in(sh_.read_stdin());
    stream(in, StreamOrigin::file("standard input"), sh_.ctx.cwd);
    return;
  }
  for (std::size_t i = xac_; i < av_.size(); ++i) {
    const std::string& name = av_[i];
    if (!sh_.ctx.allow_file_reads) throw SceneError("cannot read \"" + name + "\": reading files is refused");
    // Radiance's xform finds its files along RAYPATH (getpath).
    const std::optional<std::string> found = rad::findOnRaypath(name, sh_.ctx.raypath, sh_.ctx.cwd);
    if (!found) throw rad::IoError("cannot find file \"" + name + "\"");
    std::string path = *found;
    if (path.rfind("./", 0) == 0) path.erase(0, 2);
    // Real xform runs a file's commands in the file's directory.
    std::string dir = sh_.ctx.cwd;
    if (expand_) {
      const auto slash = path.rfind('/');
      if (slash != std::string::npos) dir = joinPath(sh_.ctx.cwd, slash == 0 ? "/" : path.substr(0, slash));
    }
    Input in = Input::openFile(joinPath(sh_.ctx.cwd, path), path);
    stream(in, StreamOrigin::file(path), dir);
  }
}

void Run::array(std::size_t ai) {
  const int n = ai + 1 < av_.size() ? lenientInt(av_[ai + 1]) : 0;
  if (n <= 0) throw SceneError("missing count for -a option");
  // Each copy k is xform with "-a N" replaced by "-i k" and named a<k>, or
  // <name>.<k> when -n is given.
  std::vector<std::string> args = av_;
  std::vector<std::size_t> name_slots;
  std::string oldid;
  for (std::size_t i = 1; i < av_.size(); ++i)
    if (av_[i - 1] == "-n") {
      oldid = av_[i];
      name_slots.push_back(i);
    }
  args[ai] = "-i";
  const bool named = !name_slots.empty();
  if (!named) {
    args.insert(args.begin() + 1, {"-n", ""});
    ai += 2;
    name_slots.push_back(2);
  }
  for (int k = 0; k < n; ++k) {
    std::string id = named ? oldid + "." : std::string("a");
    id += std::to_string(k);
    for (auto slot : name_slots) args[slot] = id;
    args[ai + 1] = std::to_string(k);
    Run(args, sh_).main();
  }
}

void Run::argFile(std::size_t fi) {
  if (fi + 1 >= av_.size() || (av_[fi + 1][0] == '-' && av_[fi + 1].size() > 1))
    throw SceneError("missing file for -f option");
  std::string text;
  const std::string& name = av_[fi + 1];
  if (name == "-") {
    if (!sh_.read_stdin) throw SceneError("no standard input to read for -f -");
    text = sh_.read_stdin();
  } else {
    if (!sh_.ctx.allow_file_reads) throw SceneError("cannot read \"" + name + "\": reading files is refused");
    Input in = Input::openFile(joinPath(sh_.ctx.cwd, name), name);
    for (int c = in.get(); c != Input::kEof; c = in.get()) text.push_back(static_cast<char>(c));
  }
  Input in(text);
  std::vector<std::string> lines;
  std::string line;
  std::size_t count = 0;
  for (;;) {
    if (in.get() == Input::kEof) break;
    in.unget();
    readCommandLine(in, line);
    lines.push_back(line);
    count += !line.empty() && line[0] != '#';
  }
  if (count == 0 && name != "-") throw SceneError("empty argument file \"" + name + "\"");
  int k = 0;
  for (const std::string& l : lines) {
    if (l.empty() || l[0] == '#') {
      sh_.out += l;
      sh_.out += '\n';
      continue;
    }
    std::vector<std::string> args(av_.begin(), av_.begin() + static_cast<std::ptrdiff_t>(fi));
    std::size_t p = 0;
    if (p < l.size() && l[p] == '!') ++p;
    if (l.compare(p, 6, "xform ") == 0) p += 6;
    // Words, with one level of quotes and backslash-newline continuations.
    while (p < l.size()) {
      while (p < l.size() && std::isspace(static_cast<unsigned char>(l[p]))) ++p;
      char quote = 0;
      if (p < l.size() && (l[p] == '"' || l[p] == '\'')) quote = l[p++];
      if (p >= l.size()) break;
      if (l[p] == '\\' && p + 1 < l.size() && l[p + 1] == '\n') {
        p += 2;
        continue;
      }
      std::string w;
      if (quote != 0) {
        while (p < l.size() && l[p] != quote) w += l[p++];
        if (p < l.size()) ++p;
      } else {
        while (p < l.size() && !std::isspace(static_cast<unsigned char>(l[p]))) w += l[p++];
      }
      args.push_back(w);
    }
    for (std::size_t i = fi + 2; i < av_.size(); ++i) args.push_back(av_[i]);
    bool named = false;
    for (std::size_t i = 2; i < args.size(); ++i)
      if (args[i - 1] == "-n") {
        args[i] += "." + std::to_string(k);
        named = true;
        break;
      }
    if (!named) args.insert(args.begin() + 1, {"-n", "i" + std::to_string(k)});
    Run(args, sh_).main();
    ++k;
  }
}

void Run::stream(Input& in, const StreamOrigin& origin, const std::string& cwd) {
  StatementReader reader(in, origin);
  for (;;) {
    if (sh_.out.size() > sh_.ctx.max_output)
      throw SceneError("output exceeds " + std::to_string(sh_.ctx.max_output) + " bytes");
    switch (reader.next()) {
      case StatementReader::Kind::end:
        return;
      case StatementReader::Kind::comment:
        sh_.out += reader.comment();
        break;
      case StatementReader::Kind::command:
        command(reader, cwd);
        break;
      case StatementReader::Kind::object:
        object(reader);
        break;
    }
  }
}

void Run::command(const StatementReader& reader, const std::string& cwd) {
  const std::string& cmd = reader.command();
  if (!expand_) {
    // Copy the command, piping it through an xform with our options.
    std::string& out = sh_.out;
    out += "\n!";
    out += cmd;
    if (xac_ > 1) {
      out += " | ";
      out += av_[0];
      out += " -e";
      for (std::size_t i = 1; i < xac_; ++i)
        if (i >= xfa_ || av_[i] != "-c") {
          out += ' ';
          out += av_[i];
        }
    }
    out += '\n';
    return;
  }
  const Place here = reader.place(reader.commandLine());
  CommandContext ctx = sh_.ctx;
  ctx.cwd = cwd;
  Input in(runCommandAt(here, cmd, ctx));
  // The command's output is read with our transform, as real xform does.
  stream(in, StreamOrigin::commandOutput(here, cmd), cwd);
}

void Run::stringsLine(const RawObject& o) {
  std::string& out = sh_.out;
  out += std::to_string(o.string_count);
  for (std::size_t i = 0; i < o.string_count; ++i) {
    out += ' ';
    appendWord(out, o.strings[i]);
  }
  out += '\n';
}

void Run::addTransform(const RawObject& o) {
  std::string& out = sh_.out;
  // The transform goes after the strings; "-i 1" first unless it starts with
  // -i, so that an earlier -i in the strings does not repeat it.
  const bool reset = xac_ > xfa_ && av_[xfa_] != "-i";
  out += std::to_string(o.string_count + (reset ? 2 : 0) + (xac_ - xfa_));
  for (std::size_t i = 0; i < o.string_count; ++i) {
    out += ' ';
    appendWord(out, o.strings[i]);
  }
  if (reset) out += " -i 1";
  for (std::size_t i = xfa_; i < xac_; ++i) {
    out += ' ';
    out += av_[i];
  }
  out += "\n0\n";
  out += std::to_string(o.reals.size());
  for (double r : o.reals) g18(out, r);
  out += '\n';
}

void Run::object(const StatementReader& reader) {
  const RawObject& o = reader.object();
  const TypeInfo& info = typeInfo(o.type);
  std::string& out = sh_.out;
  const bool modifier = isModifier(o.type);
  out += '\n';
  if (modifier) {
    appendWord(out, o.modifier);
    out += ' ';
    out += info.name;
  } else {
    appendWord(out, newmod_ != nullptr ? *newmod_ : o.modifier);
    out += ' ';
    out += invert_ ? typeName(info.inverse) : info.name;
  }
  out += ' ';
  appendWord(out, have_prefix_ && !modifier ? idprefix_ + "." + o.name : o.name);
  out += '\n';

  const auto& r = o.reals;
  const double s = tot_.scale;
  const auto triple = [&](const std::array<double, 3>& v, const char* lead) {
    out += lead;
    for (double x : v) g18(out, x);
    out += '\n';
  };
  switch (info.xform) {
    case XformKind::alias:
      out += '\t';
      out += o.alias_target;
      out += '\n';
      return;
    case XformKind::copy:
      stringsLine(o);
      out += "0\n";
      out += std::to_string(r.size());
      for (double x : r) g18(out, x);
      out += '\n';
      return;
    case XformKind::add_transform:
      addTransform(o);
      return;
    case XformKind::source: {
      const auto d = tot_.vector(r.data());
      out += "0\n0\n4";
      for (double x : d) g18(out, x);
      g18(out, r[3]);
      out += '\n';
      return;
    }
    case XformKind::sphere: {
      const auto c = tot_.point(r.data());
      out += "0\n0\n4";
      for (double x : c) g18(out, x);
      g18(out, r[3] * s);
      out += '\n';
      return;
    }
    case XformKind::face: {
      out += "0\n0\n" + std::to_string(r.size()) + "\n";
      const std::size_t n = r.size();
      for (std::size_t i = 0; i < n; i += 3) triple(tot_.point(&r[reverse_ ? n - i - 3 : i]), "");
      return;
    }
    case XformKind::cone:
      out += "0\n0\n8\n";
      triple(tot_.point(&r[0]), "");
      triple(tot_.point(&r[3]), "");
      g18(out, r[6] * s);
      g18(out, r[7] * s);
      out += '\n';
      return;
    case XformKind::cylinder:
      out += "0\n0\n7\n";
      triple(tot_.point(&r[0]), "");
      triple(tot_.point(&r[3]), "");
      g18(out, r[6] * s);
      out += '\n';
      return;
    case XformKind::ring: {
      out += "0\n0\n8\n";
      triple(tot_.point(&r[0]), "");
      auto n = tot_.vector(&r[3]);
      // Only -I flips the normal (a mirroring transform already does).
      if (invert_)
        for (double& x : n) x = -x;
      triple(n, "");
      g18(out, r[6] * s);
      g18(out, r[7] * s);
      out += '\n';
      return;
    }
    case XformKind::glow:
      out += "0\n0\n4";
      g18(out, r[0]);
      g18(out, r[1]);
      g18(out, r[2]);
      g18(out, r[3] * s);
      out += '\n';
      return;
    case XformKind::spotlight:
      out += "0\n0\n7";
      for (int i = 0; i < 4; ++i) g18(out, r[i]);
      out += '\n';
      {
        const auto d = tot_.vector(&r[4]);
        appendG(out, "\t%18.12g", d[0]);
        g18(out, d[1]);
        g18(out, d[2]);
        out += '\n';
      }
      return;
    case XformKind::dielectric:
      out += "0\n0\n5";
      for (int i = 0; i < 3; ++i) g12(out, std::pow(r[i], 1.0 / s));
      g12(out, r[3]);
      g12(out, r[4]);
      out += '\n';
      return;
    case XformKind::interface:
      out += "0\n0\n8\n";
      for (int side = 0; side < 2; ++side) {
        for (int i = 0; i < 3; ++i) appendG(out, i == 0 ? "%12.6g" : " %12.6g", std::pow(r[4 * side + i], 1.0 / s));
        g12(out, r[4 * side + 3]);
        out += '\n';
      }
      return;
    case XformKind::mist: {
      out += std::to_string(o.string_count);
      for (std::size_t i = 0; i < o.string_count; ++i) {
        out += ' ';
        if (!have_prefix_) {
          out += o.strings[i];
          continue;
        }
        // Each '>'-separated source name gets the prefix.
        const std::string& src = o.strings[i];
        std::size_t p = 0;
        while (p < src.size()) {
          out += idprefix_;
          out += '.';
          const auto gt = src.find('>', p);
          const std::size_t stop = gt == std::string::npos ? src.size() : gt + 1;
          out.append(src, p, stop - p);
          p = stop;
        }
      }
      out += "\n0\n" + std::to_string(r.size());
      if (r.size() > 2)
        for (int i = 0; i < 3; ++i) g12(out, r[i] / s);
      for (std::size_t i = 3; i < r.size(); ++i) g12(out, r[i]);
      out += '\n';
      return;
    }
    case XformKind::text: {
      stringsLine(o);
      out += "0\n" + std::to_string(r.size()) + "\n";
      triple(tot_.point(&r[0]), "");
      triple(tot_.vector(&r[3]), "");
      const auto d = tot_.vector(&r[6]);
      for (double x : d) g18(out, x);
      for (std::size_t i = 9; i < r.size(); ++i) {
        if (i % 3 == 0) out += '\n';
        g18(out, r[i]);
      }
      out += '\n';
      return;
    }
  }
}

}  // namespace

std::size_t parseTransform(const std::vector<std::string>& av, std::size_t start, Transform& ret) {
  ret = Transform{};
  Matrix xfmat = identity();
  double xfsca = 1.0;
  int icnt = 1;
  const auto flush = [&] {
    if (icnt > 1000) {
      // Huge repeat counts: powers by squaring instead of icnt products (the
      // last digits may then differ from real xform, which loops).
      Matrix power = xfmat;
      double scale = xfsca;
      for (unsigned n = static_cast<unsigned>(icnt); n != 0; n >>= 1) {
        if (n & 1u) {
          ret.m = multiply(ret.m, power);
          ret.scale *= scale;
        }
        power = multiply(power, power);
        scale *= scale;
      }
      icnt = 0;
    }
    while (icnt-- > 0) {
      ret.m = multiply(ret.m, xfmat);
      ret.scale *= xfsca;
    }
  };
  constexpr double kDegree = std::numbers::pi / 180.0;
  const std::vector<std::string_view> words(av.begin() + static_cast<std::ptrdiff_t>(std::min(start, av.size())),
                                            av.end());
  std::vector<TransformStep> steps;
  const std::size_t used = parseTransformSteps(words, steps);
  for (const TransformStep& step : steps) {
    Matrix m4 = identity();
    switch (step.kind) {
      case TransformStep::Kind::kTranslate:
        for (std::size_t k = 0; k < 3; ++k) m4[3][k] = step.values[k];
        break;
      case TransformStep::Kind::kRotate: {
        const double a = step.values[0] * kDegree;
        const double c = std::cos(a), s = std::sin(a);
        const int p = (step.axis + 1) % 3;  // the two axes that turn
        const int q = (step.axis + 2) % 3;
        m4[p][p] = m4[q][q] = c;
        m4[p][q] = s;
        m4[q][p] = -s;
        break;
      }
      case TransformStep::Kind::kScale:
        xfsca *= step.values[0];
        m4[0][0] = m4[1][1] = m4[2][2] = step.values[0];
        break;
      case TransformStep::Kind::kMirror:
        xfsca *= -1.0;
        m4[step.axis][step.axis] = -1.0;
        break;
      case TransformStep::Kind::kRepeat:
        flush();
        icnt = step.count;
        xfmat = identity();
        xfsca = 1.0;
        continue;
    }
    xfmat = multiply(xfmat, m4);
  }
  flush();
  return used;
}

std::string xform(const std::vector<std::string>& argv, const std::function<const std::string&()>& read_stdin,
                  const CommandContext& ctx) {
  std::string out;
  Shared shared{read_stdin, ctx, out};
  Run(argv, shared).main();
  return out;
}

std::string xform(const std::vector<std::string>& argv, const std::string* input, const CommandContext& ctx) {
  std::function<const std::string&()> read;
  if (input != nullptr) read = [input]() -> const std::string& { return *input; };
  return xform(argv, read, ctx);
}

}  // namespace parser

#include "pfilt/options.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <string_view>

#include "rad/error.h"

namespace pfilt {
namespace {

[[noreturn]] void badValue(const std::string& text, const std::string& option) {
  throw rad::FormatError("bad value for " + option + ": \"" + text + "\"");
}

// -e's argument: a multiplier, or f-stops when it carries an explicit sign.
double exposureFactor(const std::string& text, const std::string& option) {
  const bool stops = !text.empty() && (text[0] == '+' || text[0] == '-');
  const double v = parseReal(text, option);
  const double d = stops ? std::pow(2.0, v) : v;
  if (!(d >= 1e-20 && d <= 1e20)) throw rad::FormatError("exposure out of range");
  return d;
}

SizeRequest sizeRequest(SizeRequest prev, const std::string& text, const std::string& option) {
  if (!text.empty() && text[0] == '/') {
    const double f = parseReal(text.substr(1), option);
    if (!(f > 0) || !std::isfinite(f)) badValue(text, option);
    return {0, 1.0 / f};
  }
  const int n = parseInt(text, option);
  if (n < 0) badValue(text, option);
  // 0 keeps Radiance's meaning: not set, i.e. the input size (times the ratio).
  prev.count = n;
  return prev;
}

struct OptionSpec {
  std::string_view name;
  bool takes_argument;
  std::function<void(Options&, const std::string& arg, const std::string& name)> apply;
};

void scaleExposure(Options& o, int channel, double d) {
  for (int i = 0; i < 3; ++i)
    if (channel < 0 || channel == i) o.exposure[i] = static_cast<float>(o.exposure[i] * d);
}

const std::vector<OptionSpec>& optionTable() {
  static const std::vector<OptionSpec> table = {
      {"-x", true, [](Options& o, const std::string& a, const std::string& n) { o.x = sizeRequest(o.x, a, n); }},
      {"-y", true, [](Options& o, const std::string& a, const std::string& n) { o.y = sizeRequest(o.y, a, n); }},
      {"-p", true, [](Options& o, const std::string& a, const std::string& n) { o.output_aspect = parseReal(a, n); }},
      {"-c", false, [](Options& o, const std::string&, const std::string&) { o.correct_aspect = !o.correct_aspect; }},
      {"-e", true, [](Options& o, const std::string& a, const std::string& n) { scaleExposure(o, -1, exposureFactor(a, n)); }},
      {"-er", true, [](Options& o, const std::string& a, const std::string& n) { scaleExposure(o, 0, exposureFactor(a, n)); }},
      {"-eg", true, [](Options& o, const std::string& a, const std::string& n) { scaleExposure(o, 1, exposureFactor(a, n)); }},
      {"-eb", true, [](Options& o, const std::string& a, const std::string& n) { scaleExposure(o, 2, exposureFactor(a, n)); }},
      {"-t", true, [](Options& o, const std::string& a, const std::string&) { o.lamp_type = a; }},
      {"-f", true, [](Options& o, const std::string& a, const std::string&) { o.lamp_table = a; }},
      {"-1", false, [](Options& o, const std::string&, const std::string&) { o.single_pass = true; }},
      {"-2", false, [](Options& o, const std::string&, const std::string&) { o.single_pass = false; }},
      {"-n", true, [](Options& o, const std::string& a, const std::string& n) {
         const int v = parseInt(a, n);
         if (v < 0) badValue(a, n);
         o.star_lines = v / 2;
       }},
      {"-s", true, [](Options& o, const std::string& a, const std::string& n) { o.star_spread = parseReal(a, n); }},
      {"-a", false, [](Options& o, const std::string&, const std::string&) { o.average_hot = !o.average_hot; }},
      {"-h", true, [](Options& o, const std::string& a, const std::string& n) { o.hot_level = parseReal(a, n); }},
      {"-r", true, [](Options& o, const std::string& a, const std::string& n) { o.radius = parseReal(a, n); }},
      {"-m", true, [](Options& o, const std::string& a, const std::string& n) {
         o.threshold = parseReal(a, n);
         // Radiance gives the threshold filter a radius only if none is set yet.
         if (o.radius <= 1e-6) o.radius = 0.6;
       }},
      {"-b", false, [](Options& o, const std::string&, const std::string&) { o.radius = o.threshold = 0.0; }},
  };
  return table;
}

}  // namespace

double parseReal(const std::string& text, const std::string& option) {
  // from_chars rejects a leading '+', which -e uses for stops.
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    badValue(text, option);
  return v;
}

int parseInt(const std::string& text, const std::string& option) {
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) badValue(text, option);
  return v;
}

Options parseOptions(const std::vector<std::string>& argv) {
  Options o;
  size_t i = 1;
  for (; i < argv.size() && !argv[i].empty() && argv[i][0] == '-'; ++i) {
    const std::string& name = argv[i];
    const OptionSpec* spec = nullptr;
    for (const auto& s : optionTable())
      if (s.name == name) spec = &s;
    if (!spec) throw rad::FormatError("unknown option: " + name);
    std::string arg;
    if (spec->takes_argument) {
      if (i + 1 >= argv.size()) throw rad::FormatError("missing argument for " + name);
      arg = argv[++i];
    }
    spec->apply(o, arg, name);
  }
  o.command_line.assign(argv.begin(), argv.begin() + static_cast<long>(std::min(i, argv.size())));
  if (o.command_line.empty()) o.command_line.push_back("pfilt");
  if (argv.size() - i > 1) throw rad::FormatError("bad # file arguments");
  if (i < argv.size()) o.input = argv[i];
  return o;
}

}  // namespace pfilt

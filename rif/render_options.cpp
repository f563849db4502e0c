#include "rif/render_options.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "rif/words.h"

namespace rif {
namespace {

constexpr double kTiny = 1e-6;  // Radiance's FTINY

// The zone's origin and extents (ZONE= E|I xmin xmax ymin ymax zmin zmax).
std::array<double, 3> zoneSize(const Variables& vars) {
  std::array<double, 3> org{}, lim{};
  if (std::sscanf(vars.value(Var::kZone).c_str(), "%*s %lf %lf %lf %lf %lf %lf", &org[0], &lim[0], &org[1],
                  &lim[1], &org[2], &lim[2]) != 6)
    throw badValue(vars, Var::kZone);
  std::array<double, 3> size{};
  for (std::size_t i = 0; i < 3; ++i) {
    size[i] = lim[i] - org[i];
    if (!(size[i] > kTiny)) throw badValue(vars, Var::kZone);
  }
  return size;
}

// C's (int) conversion, kept defined for values an int cannot hold.
int truncated(double v) {
  if (std::isnan(v)) return 0;
  if (v >= 2147483647.0) return std::numeric_limits<int>::max();
  if (v <= -2147483648.0) return std::numeric_limits<int>::min();
  return static_cast<int>(v);
}

void addAmbient(std::string& op, const Variables& vars) {
  const double d = ambientValue(vars);
  const std::string a = format("%.2g", d);
  op += " -av " + a + " " + a + " " + a;
}

// A variable whose value may start with a program name instead of an option.
std::string programOptions(const Variables& vars, Var v, std::string& program, bool keep_program) {
  std::string out;
  if (!vars.defined(v)) return out;
  const std::string& value = vars.value(v);
  if (value[0] != '-') {
    if (!keep_program) program = firstWord(value);
    addArg(out, skipWords(value, 1));
  } else {
    addArg(out, value);
  }
  return out;
}

void lowQuality(const Variables& vars, double cube_size, RenderOptions& r) {
  const std::array<double, 3> siz = zoneSize(vars);
  const double d = cube_size * 3.0 / (siz[0] + siz[1] + siz[2]);
  std::string& op = r.render;
  std::string& po = r.picture;
  switch (vars.letter(Var::kDetail)) {
    case 'L':
      addArg(po, "-ps 16");
      addArg(op, "-dp 64");
      op += formatInt(" -ar %d", truncated(8 * d));
      break;
    case 'M':
      addArg(po, "-ps 8");
      addArg(op, "-dp 128");
      op += formatInt(" -ar %d", truncated(16 * d));
      break;
    case 'H':
      addArg(po, "-ps 4");
      addArg(op, "-dp 256");
      op += formatInt(" -ar %d", truncated(32 * d));
      break;
    default:
      break;
  }
  addArg(po, "-pt .16");
  addArg(op, vars.isTrue(Var::kPenumbras) ? "-ds .4" : "-ds 0");
  addArg(op, "-dt .1 -dc .5 -dr 0 -ss 0 -st .5");
  if (vars.defined(Var::kAmbFile)) op += " -af " + vars.value(Var::kAmbFile);
  r.overture = 0;
  switch (vars.letter(Var::kVariability)) {
    case 'L': addArg(op, "-aa .3 -ad 256"); break;
    case 'M': addArg(op, "-aa .25 -ad 512"); break;
    case 'H': addArg(op, "-aa .2 -ad 1024"); break;
    default: break;
  }
  addArg(op, "-as 0");
  addAmbient(op, vars);
  addArg(op, "-lr 6 -lw .001");
}

// Medium and high quality differ only in their tables.
struct QualityTable {
  std::array<const char*, 3> ps_penumbras, ps_plain, dp;
  std::array<int, 3> ar;        // times cube size over the zone's mean extent
  std::array<double, 3> ms;     // the zone's mean extent over this
  const char* ds_penumbras;
  const char* ds_plain;
  const char* pt;
  const char* direct;
  int extra_bounce;             // high quality renders one bounce more
  std::array<const char*, 3> ambient;
  const char* limits;
};

constexpr QualityTable kMedium = {
    {"-ps 4", "-ps 3", "-ps 2"}, {"-ps 8", "-ps 6", "-ps 4"}, {"-dp 256", "-dp 512", "-dp 1024"},
    {16, 32, 64}, {20., 40., 80.}, "-ds .2 -dj .9", "-ds .3", "-pt .08",
    "-dt .07 -dc .7 -dr 1 -ss 1 -st .1", 0,
    {"-aa .2 -ad 329 -as 42", "-aa .15 -ad 800 -as 128", "-aa .1 -ad 1536 -as 392"}, "-lr 8 -lw 1e-4"};
constexpr QualityTable kHigh = {
    {"-ps 1", "-ps 1", "-ps 1"}, {"-ps 8", "-ps 5", "-ps 3"}, {"-dp 1024", "-dp 2048", "-dp 4096"},
    {32, 64, 128}, {40., 80., 160.}, "-ds .1 -dj .9", "-ds .2", "-pt .04",
    "-dt .04 -dc .9 -dr 3 -ss 16 -st .01", 1,
    {"-aa .125 -ad 512 -as 64", "-aa .1 -ad 1536 -as 768", "-aa .075 -ad 4096 -as 2048"}, "-lr 12 -lw 5e-6"};

int levelIndex(char letter) { return letter == 'L' ? 0 : letter == 'M' ? 1 : letter == 'H' ? 2 : -1; }

void tableQuality(const Variables& vars, double cube_size, const QualityTable& t, RenderOptions& r) {
  const std::array<double, 3> siz = zoneSize(vars);
  const double asz = (siz[0] + siz[1] + siz[2]) / 3.0;
  const double d = cube_size / asz;
  std::string& op = r.render;
  std::string& po = r.picture;
  const bool penumbras = vars.isTrue(Var::kPenumbras);
  const int detail = levelIndex(vars.letter(Var::kDetail));
  if (detail >= 0) {
    const auto i = static_cast<std::size_t>(detail);
    addArg(po, penumbras ? t.ps_penumbras[i] : t.ps_plain[i]);
    addArg(op, t.dp[i]);
    op += formatInt(" -ar %d", truncated(t.ar[i] * d));
    op += format(" -ms %.2g", asz / t.ms[i]);
  }
  addArg(po, t.pt);
  addArg(op, penumbras ? t.ds_penumbras : t.ds_plain);
  addArg(op, t.direct);
  // Radiance adds in int; kept defined at INDIRECT's largest values.
  const int indirect = leadingInt(vars.value(Var::kIndirect));
  const int bounces = indirect > std::numeric_limits<int>::max() - t.extra_bounce ? indirect : indirect + t.extra_bounce;
  r.overture = bounces;
  if (t.extra_bounce != 0 || bounces != 0) op += formatInt(" -ab %d", bounces);
  if (vars.defined(Var::kAmbFile))
    op += " -af " + vars.value(Var::kAmbFile);
  else
    r.overture = 0;
  const int variability = levelIndex(vars.letter(Var::kVariability));
  if (variability >= 0) addArg(op, t.ambient[static_cast<std::size_t>(variability)]);
  addAmbient(op, vars);
  addArg(op, t.limits);
}

// A photon map setting: "file nphotons [bandwidth]" gives " -ap file [bandwidth]".
void addPhotonMap(std::string& op, const std::string& value) {
  addArg(op, "-ap");
  addArg(op, firstWord(value));
  const std::string_view bandwidth = skipWords(value, 2);
  if (leadingInt(bandwidth) > 0) addArg(op, bandwidth);
}

}  // namespace

double ambientValue(const Variables& vars) {
  if (vars.defined(Var::kExposure)) {
    const std::string& e = vars.value(Var::kExposure);
    const double v = leadingReal(e);
    if (e[0] == '+' || e[0] == '-') return .18 / std::pow(2.0, v);
    return .18 / v;
  }
  if (vars.letter(Var::kZone) == 'E') return 10.0;
  if (vars.letter(Var::kZone) == 'I') return .01;
  throw badValue(vars, Var::kZone);
}

RenderOptions renderOptions(const Variables& vars, double cube_size, std::string& renderer,
                            bool keep_renderer) {
  RenderOptions r;
  std::string photon;
  if (vars.defined(Var::kPgMap)) addPhotonMap(photon, vars.value(Var::kPgMap));
  switch (vars.letter(Var::kQuality)) {
    case 'L': lowQuality(vars, cube_size, r); break;
    case 'M': tableQuality(vars, cube_size, kMedium, r); break;
    case 'H': tableQuality(vars, cube_size, kHigh, r); break;
    default: break;
  }
  r.render = photon + r.render;
  if (vars.defined(Var::kPcMap)) addPhotonMap(r.render, vars.value(Var::kPcMap));
  if (vars.defined(Var::kRender)) {
    const std::string& value = vars.value(Var::kRender);
    addArg(r.render, value);
    const std::size_t aa = value.find("-aa ");
    if (aa != std::string::npos && leadingReal(std::string_view(value).substr(aa + 4)) <= kTiny) r.overture = 0;
  }
  r.picture += programOptions(vars, Var::kRpict, renderer, keep_renderer);
  return r;
}

std::string pfiltOptions(const Variables& vars, std::string& pfilt_program) {
  std::string po;
  if (vars.defined(Var::kExposure)) {
    addArg(po, "-1 -e");
    addArg(po, vars.value(Var::kExposure));
  }
  if (vars.letter(Var::kQuality) == 'M') addArg(po, "-r .6");
  if (vars.letter(Var::kQuality) == 'H') addArg(po, "-m .25");
  po += programOptions(vars, Var::kPfilt, pfilt_program, false);
  return po;
}

Resolution resolution(const Variables& vars) {
  Resolution r;
  const char q = vars.letter(Var::kQuality);
  r.multiplier = q == 'M' ? 2 : q == 'H' ? 3 : 1;
  const int n = std::sscanf(vars.value(Var::kResolution).c_str(), "%d %d %lf", &r.x, &r.y, &r.aspect);
  if (n < 1) throw badValue(vars, Var::kResolution);
  // Radiance multiplies in int; kept defined here for absurd sizes.
  const auto times = [&](int v) {
    const long long p = static_cast<long long>(r.multiplier) * v;
    return static_cast<int>(p > 2147483647LL ? 2147483647LL : p < -2147483647LL ? -2147483647LL : p);
  };
  if (n == 1) r.y = r.x;
  if (n < 3) r.aspect = 1.0;
  r.options = formatInt("-x %d", times(r.x)) + formatInt(" -y %d", times(r.y));
  if (n == 3) r.options += format(" -pa %.3f", r.aspect);
  return r;
}

std::string reportOptions(const Variables& vars) {
  if (!vars.defined(Var::kReport)) return {};
  double minutes = 0;
  char file[4096];
  const int n = std::sscanf(vars.value(Var::kReport).c_str(), "%lf %4095s", &minutes, file);
  if (n < 1) throw badValue(vars, Var::kReport);
  std::string out = formatInt(" -t %d", truncated(minutes * 60));
  if (n == 2) out += std::string(" -e ") + file;
  return out;
}

void checkSettings(const Variables& vars) {
  (void)zoneSize(vars);
  (void)ambientValue(vars);
  (void)resolution(vars);
  (void)reportOptions(vars);
}

std::string oconvOptions(const Variables& vars, std::string& program) {
  return programOptions(vars, Var::kOconv, program, false);
}

std::string mkillumOptions(const Variables& vars, int processes, std::string& program) {
  std::string out = processes > 1 ? formatInt(" -n %d", processes) : std::string();
  return out + programOptions(vars, Var::kMkillum, program, false);
}

std::string mkpmapOptions(const Variables& vars, int processes, std::string& program) {
  std::string out = processes > 1 ? formatInt(" -n %d", processes) : std::string();
  return out + programOptions(vars, Var::kMkpmap, program, false);
}

}  // namespace rif

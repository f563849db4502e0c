#include "parser/gensky.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

#include "parser/cie_sky.h"
#include "parser/lexer.h"
#include "parser/solar_position.h"
#include "rad/maths.h"

namespace parser {
namespace {

using rad::kPi;

// The sky types, numbered as skybright.cal's first argument selects them.
enum class SkyType { clear = 1, overcast = 2, uniform = 3, intermediate = 4 };

// Luminous efficacies (lm/W) gensky converts with: the sky's is taken as
// D65's, the sun's as illuminant B's.
constexpr double kSkyEfficacy = 203.0;
constexpr double kSunEfficacy = 208.0;

// Time zones a time may end with, and their standard meridians (degrees
// west). Where gensky's table has a name twice, the first one is the one it
// finds: AST and ADT are Atlantic time, NDT Newfoundland's.
struct Zone {
  std::string_view name;
  double meridian;
};
constexpr Zone kZones[] = {
    {"YST", 135},   {"YDT", 120},   {"PST", 120},  {"PDT", 105},   {"MST", 105}, {"MDT", 90},  {"CST", 90},
    {"CDT", 75},    {"EST", 75},    {"EDT", 60},   {"AST", 60},    {"ADT", 45},  {"NST", 52.5}, {"NDT", 37.5},
    {"GMT", 0},     {"BST", -15},   {"CET", -15},  {"CEST", -30},  {"EET", -30}, {"EEST", -45}, {"GST", -60},
    {"GDT", -75},   {"IST", -82.5}, {"IDT", -97.5}, {"JST", -135}, {"NZST", -180}, {"NZDT", -195},
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

struct Clock {
  double hour = 0;
  bool solar = false;                // '+': local solar time
  std::optional<double> meridian;    // radians west, from a time zone
};

// A time word: [+]hours[.fraction | :minutes][zone].
Clock parseTime(const std::string& word) {
  Clock clock;
  const char* const text = word.c_str();
  const char* p = text;
  clock.solar = *p == '+';
  if (clock.solar) ++p;
  while (isDigit(*p)) ++p;
  if (*p == ':') {
    ++p;
    clock.hour = leadingInt(word) + leadingInt(p) / 60.0;
  } else {
    clock.hour = leadingReal(word);
    if (*p == '.') ++p;
  }
  while (isDigit(*p)) ++p;
  if (*p == '\0') return clock;
  if (clock.solar || !isLetter(*p)) throw SceneError("bad time format: " + std::string(text));
  const std::string_view zone(p);
  for (const Zone& z : kZones) {
    // Letters match in either case (gensky clears bit 5 of each character).
    const bool same = zone.size() == z.name.size() &&
                      std::equal(zone.begin(), zone.end(), z.name.begin(),
                                 [](char a, char b) { return (a & ~0x20) == b; });
    if (same) {
      clock.meridian = z.meridian * (kPi / 180);
      return clock;
    }
  }
  std::string known;
  for (const Zone& z : kZones) {
    known += known.empty() ? "\t" : " ";
    known += z.name;
  }
  throw SceneError("unknown time zone: " + std::string(zone) + "\nKnown time zones:\n" + known);
}

struct Sky {
  // The command line.
  int year = 0;
  int month = 0;  // 0: solar angles given
  int day = 0;
  Clock clock;
  double altitude = 0, azimuth = 0;  // radians; azimuth from south, west positive
  solar::Site site;
  SkyType type = SkyType::clear;
  bool sun = true;
  double zenith = 0;                 // -b or -B value, else computed
  int zenith_given = 0;              // 1: -b radiance, -1: -B irradiance
  double turbidity = 2.45;
  double ground_reflectance = 0.2;
  double solar = 0;                  // -r or -R value, else computed
  int solar_given = 0;               // 1: -r radiance, -1: -R irradiance

  // Computed.
  double sun_dir[3] = {0, 0, 0};
  double ground = 0;
  double zenith_factor = 0;  // F2

  bool overcast() const { return type == SkyType::overcast || type == SkyType::uniform; }
  void compute(GeneratorOutput& out, const std::string& program);
  void print(std::string& text) const;
};

void Sky::compute(GeneratorOutput& out, const std::string& program) {
  std::string& text = out.text;
  if (month != 0) {
    double declination = 0;
    double solar_time = clock.hour;
    if (year != 0) {
      const double days = solar::almanacDays(year, month, day, clock.hour, site);
      const solar::AlmanacSun s = solar::almanacSun(days, site);
      declination = s.declination;
      if (!clock.solar) solar_time = s.solar_time;
    } else {
      const int day_of_year = solar::dayOfYear(month, day);
      declination = solar::declination(day_of_year);
      if (!clock.solar) solar_time = clock.hour + solar::solarTimeOffset(day_of_year, site);
    }
    altitude = solar::altitude(site, declination, solar_time);
    azimuth = solar::azimuth(site, declination, solar_time);
    appendFormat(text, "# Local solar time: %.2f\n", solar_time);
    appendFormat(text, "# Solar altitude and azimuth: %.1f %.1f\n", 180. / kPi * altitude, 180. / kPi * azimuth);
  }
  // The sunny skies' formulas lose their meaning with the sun at the zenith.
  if (!overcast() && altitude > 87. * kPi / 180.) {
    out.warnings.push_back(program + ": warning - sun too close to zenith, reducing altitude to 87 degrees");
    text += "# warning - sun too close to zenith, reducing altitude to 87 degrees\n";
    altitude = 87. * kPi / 180.;
  }
  sun_dir[0] = -std::sin(azimuth) * std::cos(altitude);
  sun_dir[1] = -std::cos(azimuth) * std::cos(altitude);
  sun_dir[2] = std::sin(altitude);

  // Horizontal irradiance / (pi * zenith radiance) of the sky distribution.
  double norm = 1.0;
  switch (type) {
    case SkyType::uniform: norm = 1.0; break;
    case SkyType::overcast: norm = 0.777778; break;  // 7/9: (1 + 2 cos)/3 over the hemisphere
    case SkyType::clear:
      zenith_factor = cie::clearZenithFactor(altitude);
      norm = cie::clearIrradianceFactor(altitude) / zenith_factor / kPi;
      break;
    case SkyType::intermediate:
      zenith_factor = cie::intermediateZenithFactor(altitude);
      norm = cie::intermediateIrradianceFactor(altitude) / zenith_factor / kPi;
      break;
  }
  if (zenith_given == -1) {
    zenith /= norm * kPi;
  } else if (zenith_given == 0) {
    // Zenith luminance (kcd/m2) from the sun's altitude: the overcast fit,
    // or the clear sky's in turbidity; the intermediate sky averages both.
    if (overcast())
      zenith = 8.6 * sun_dir[2] + .123;
    else
      zenith = (1.376 * turbidity - 1.81) * std::tan(altitude) + 0.38;
    if (type == SkyType::intermediate) zenith = (zenith + 8.6 * sun_dir[2] + .123) / 2.0;
    if (zenith < 0.0)
      zenith = 0.0;
    else
      zenith *= 1000.0 / kSkyEfficacy;
  }
  ground = zenith * norm;
  appendFormat(text, "# Ground ambient level: %.1f\n", ground);
  if (!overcast() && sun_dir[2] > 0.0 && (solar_given == 0 || solar > 0.0)) {
    if (solar_given == -1) {
      solar /= 5.98e-5 * sun_dir[2];  // the sun's solid angle (0.5 degrees across) times cos
    } else if (solar_given == 0) {
      solar = 1.5e9 / kSunEfficacy * (1.147 - .147 / std::max(sun_dir[2], .16));
      if (type == SkyType::intermediate) solar *= 0.15;  // gensky's "somewhat subdued" sun
    }
    ground += 6e-5 / kPi * solar * sun_dir[2];
  } else {
    sun = false;
  }
  ground *= ground_reflectance;
}

void Sky::print(std::string& text) const {
  if (sun) {
    text += "\nvoid light solar\n0\n0\n";
    appendFormat(text, "3 %.3e %.3e %.3e\n", solar, solar, solar);
    text += "\nsolar source sun\n0\n0\n";
    appendFormat(text, "4 %f %f %f 0.5\n", sun_dir[0], sun_dir[1], sun_dir[2]);
  }
  text += "\nvoid brightfunc skyfunc\n2 skybr skybright.cal\n0\n";
  if (overcast())
    appendFormat(text, "3 %d %.3e %.3e\n", static_cast<int>(type), zenith, ground);
  else
    appendFormat(text, "7 %d %.3e %.3e %.3e %f %f %f\n", static_cast<int>(type), zenith, ground, zenith_factor,
                 sun_dir[0], sun_dir[1], sun_dir[2]);
}

std::string defaultsText(const Sky& sky) {
  std::string text = "+s\t\t\t\t# Sunny sky with sun\n";
  appendFormat(text, "-g %f\t\t\t# Ground plane reflectance\n", sky.ground_reflectance);
  appendFormat(text, "-t %f\t\t\t# Atmospheric turbidity\n", sky.turbidity);
  appendFormat(text, "-a %f\t\t\t# Site latitude (degrees)\n", sky.site.latitude * (180 / kPi));
  appendFormat(text, "-o %f\t\t\t# Site longitude (degrees)\n", sky.site.longitude * (180 / kPi));
  appendFormat(text, "-m %f\t\t\t# Standard meridian (degrees)\n", sky.site.meridian * (180 / kPi));
  return text;
}

}  // namespace

GeneratorOutput gensky(const std::vector<std::string>& argv) {
  const std::string argv0 = argv.empty() ? "gensky" : argv[0];
  const auto slash = argv0.rfind('/');
  const std::string program = slash == std::string::npos || slash + 1 == argv0.size() ? argv0 : argv0.substr(slash + 1);
  Sky sky;
  GeneratorOutput out;
  if (argv.size() == 2 && argv[1] == "-defaults") {
    out.text = defaultsText(sky);
    return out;
  }
  const SkyStart start = parseSkyStart(argv);
  sky.month = start.month;
  sky.day = start.day;
  sky.altitude = start.altitude;
  sky.azimuth = start.azimuth;
  bool zone_given = false;
  if (sky.month != 0) {
    sky.clock = parseTime(argv[3]);
    if (sky.clock.meridian) {
      sky.site.meridian = *sky.clock.meridian;
      zone_given = true;
    }
  }
  // gensky knows an option by its second character alone.
  for (OptionWords w(argv); w.next();) {
    switch (w.letter()) {
      case 's':
        sky.type = SkyType::clear;
        sky.sun = w.plus();
        break;
      case 'i':
        sky.type = SkyType::intermediate;
        sky.sun = w.plus();
        break;
      case 'c': sky.type = SkyType::overcast; break;
      case 'u': sky.type = SkyType::uniform; break;
      case 'y': sky.year = w.integer(); break;
      case 'r':
      case 'R':
        sky.solar_given = w.letter() == 'R' ? -1 : 1;
        sky.solar = w.real();
        break;
      case 'b':
      case 'B':
        sky.zenith_given = w.letter() == 'B' ? -1 : 1;
        sky.zenith = w.real();
        break;
      case 't': sky.turbidity = w.real(); break;
      case 'g': sky.ground_reflectance = w.real(); break;
      case 'a': sky.site.latitude = w.real() * (kPi / 180); break;
      case 'o': sky.site.longitude = w.real() * (kPi / 180); break;
      case 'm':
        if (zone_given)
          w.skip();  // the time zone wins
        else
          sky.site.meridian = w.real() * (kPi / 180);
        break;
      default: useError("unknown option: " + w.word());
    }
  }
  if (sky.year != 0 && (sky.year < 1950 || sky.year > 2050))
    out.warnings.push_back(program + ": warning - year should be in range 1950-2050");
  if (sky.month != 0 && !sky.clock.solar && std::abs(sky.site.meridian - sky.site.longitude) > 45 * kPi / 180) {
    std::string line = program + ": warning - ";
    appendFormat(line, "%.1f hours btwn. standard meridian and longitude",
                 (sky.site.longitude - sky.site.meridian) * 12 / kPi);
    out.warnings.push_back(line);
  }
  out.text = "# ";
  appendWord(out.text, program);
  for (std::size_t i = 1; i < argv.size(); ++i) {
    out.text += ' ';
    appendWord(out.text, argv[i]);
  }
  out.text += '\n';
  sky.compute(out, program);
  sky.print(out.text);
  return out;
}

}  // namespace parser

#include "parser/gendaylit.h"

#include <array>
#include <cmath>
#include <limits>

#include "parser/cie_sky.h"
#include "parser/solar_position.h"
#include "rad/maths.h"

namespace parser {
namespace {

using rad::kPi;

// Radiance's luminous efficacy of white light (lm/W over 380-780 nm).
constexpr double kWhiteEfficacy = 179.0;
constexpr double kSolarConstant = 1367.0;        // W/m2
constexpr double kSolarConstantLux = 127500.0;   // lx
constexpr double kHalfSunAngle = 0.2665;         // degrees
// The range the Perez parameters are held to.
constexpr double kClearnessMin = 1.0, kClearnessMax = 12.01;
constexpr double kBrightnessMin = 0.01, kBrightnessMax = 0.6;

// Perez et al. 1993, table 1: for each of the eight sky clearness bins, the
// five coefficients a..e of the luminance distribution, each as
// x1 + x2 Z + delta (x3 + x4 Z) with Z the solar zenith angle (bin 1 gives c
// and d other forms, see perezCoefficients). Single precision, as gendaylit
// keeps them.
using BinCoefficients = std::array<std::array<float, 4>, 5>;
constexpr std::array<BinCoefficients, 8> kPerez = {{
    {{{1.3525f, -0.2576f, -0.2690f, -1.4366f},
      {-0.7670f, 0.0007f, 1.2734f, -0.1233f},
      {2.8000f, 0.6004f, 1.2375f, 1.000f},
      {1.8734f, 0.6297f, 0.9738f, 0.2809f},
      {0.0356f, -0.1246f, -0.5718f, 0.9938f}}},
    {{{-1.2219f, -0.7730f, 1.4148f, 1.1016f},
      {-0.2054f, 0.0367f, -3.9128f, 0.9156f},
      {6.9750f, 0.1774f, 6.4477f, -0.1239f},
      {-1.5798f, -0.5081f, -1.7812f, 0.1080f},
      {0.2624f, 0.0672f, -0.2190f, -0.4285f}}},
    {{{-1.1000f, -0.2515f, 0.8952f, 0.0156f},
      {0.2782f, -0.1812f, -4.5000f, 1.1766f},
      {24.7219f, -13.0812f, -37.7000f, 34.8438f},
      {-5.0000f, 1.5218f, 3.9229f, -2.6204f},
      {-0.0156f, 0.1597f, 0.4199f, -0.5562f}}},
    {{{-0.5484f, -0.6654f, -0.2672f, 0.7117f},
      {0.7234f, -0.6219f, -5.6812f, 2.6297f},
      {33.3389f, -18.3000f, -62.2500f, 52.0781f},
      {-3.5000f, 0.0016f, 1.1477f, 0.1062f},
      {0.4659f, -0.3296f, -0.0876f, -0.0329f}}},
    {{{-0.6000f, -0.3566f, -2.5000f, 2.3250f},
      {0.2937f, 0.0496f, -5.6812f, 1.8415f},
      {21.0000f, -4.7656f, -21.5906f, 7.2492f},
      {-3.5000f, -0.1554f, 1.4062f, 0.3988f},
      {0.0032f, 0.0766f, -0.0656f, -0.1294f}}},
    {{{-1.0156f, -0.3670f, 1.0078f, 1.4051f},
      {0.2875f, -0.5328f, -3.8500f, 3.3750f},
      {14.0000f, -0.9999f, -7.1406f, 7.5469f},
      {-3.4000f, -0.1078f, -1.0750f, 1.5702f},
      {-0.0672f, 0.4016f, 0.3017f, -0.4844f}}},
    {{{-1.0000f, 0.0211f, 0.5025f, -0.5119f},
      {-0.3000f, 0.1922f, 0.7023f, -1.6317f},
      {19.0000f, -5.0000f, 1.2438f, -1.9094f},
      {-4.0000f, 0.0250f, 0.3844f, 0.2656f},
      {1.0468f, -0.3788f, -2.4517f, 1.4656f}}},
    {{{-1.0500f, 0.0289f, 0.4260f, 0.3590f},
      {-0.3250f, 0.1156f, 0.7781f, 0.0025f},
      {31.0625f, -14.5000f, -46.1148f, 55.3750f},
      {-7.2312f, 0.4050f, 13.3500f, 0.6234f},
      {1.5000f, -0.6426f, 1.8564f, 0.5636f}}},
}};

// The upper bounds of the first seven clearness bins (the eighth is open).
constexpr std::array<double, 7> kClearnessBins = {1.065, 1.230, 1.500, 1.950, 2.800, 4.500, 6.200};

// Perez et al. 1990's luminous efficacy models, per clearness bin:
// a + b W + c f(Z) + d g(delta) with W the precipitable water (cm).
struct Efficacy {
  std::array<double, 8> a, b, c, d;
};
// Diffuse horizontal: f = cos Z, g = ln delta.
constexpr Efficacy kDiffuseEfficacy = {
    {97.24, 107.22, 104.97, 102.39, 100.71, 106.42, 141.88, 152.23},
    {-0.46, 1.15, 2.96, 5.59, 5.94, 3.83, 1.90, 0.35},
    {12.00, 0.59, -5.53, -13.95, -22.75, -36.15, -53.24, -45.27},
    {-8.91, -3.95, -8.77, -13.90, -23.74, -28.83, -14.03, -7.98}};
// Direct normal: f = exp(5.73 Z - 5), g = delta.
constexpr Efficacy kDirectEfficacy = {
    {57.20, 98.99, 109.83, 110.34, 106.36, 107.19, 105.75, 101.18},
    {-4.55, -3.46, -4.90, -5.84, -3.97, -1.25, 0.77, 1.58},
    {-2.98, -1.21, -1.71, -1.99, -1.75, -1.51, -1.26, -1.10},
    {117.12, 12.38, -8.81, -4.56, -6.16, -26.73, -34.44, -8.29}};

// The bin of a clearness in [1, top), or -1.
int efficacyBin(double clearness, double top) {
  int bin = -1;
  for (int i = 0; i < 8; ++i) {
    const double lo = i == 0 ? 1.0 : kClearnessBins[static_cast<std::size_t>(i - 1)];
    const double hi = i == 7 ? top : kClearnessBins[static_cast<std::size_t>(i)];
    if (clearness >= lo && clearness < hi) bin = i;
  }
  return bin;
}

// A double in single precision, as gendaylit stores some of its values;
// beyond float's range, infinite (a plain conversion would be undefined).
float single(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

// The luminance model's bin (gendaylit looks it up in single precision).
int luminanceBin(float clearness) {
  int bin = 0;
  while (bin < 7 && !(clearness < kClearnessBins[static_cast<std::size_t>(bin)])) ++bin;
  return bin;
}

// The luminance model's five coefficients a..e for a clearness, brightness
// and solar zenith angle (radians).
std::array<double, 5> perezCoefficients(double zenith, double clearness, double brightness) {
  // Perez's correction: intermediate skies are not darker than delta 0.2.
  if (clearness > 1.065 && clearness < 2.8 && brightness < 0.2) brightness = 0.2;
  const int bin = luminanceBin(single(clearness));
  const BinCoefficients& x = kPerez[static_cast<std::size_t>(bin)];
  const auto linear = [&](int i) {
    const auto& t = x[static_cast<std::size_t>(i)];
    return t[0] + t[1] * zenith + brightness * (t[2] + t[3] * zenith);
  };
  std::array<double, 5> c{};
  for (int i = 0; i < 5; ++i) c[static_cast<std::size_t>(i)] = linear(i);
  if (bin == 0) {  // the overcast bin's c and d
    c[2] = std::exp(std::pow(brightness * (x[2][0] + x[2][1] * zenith), x[2][2])) - x[2][3];
    c[3] = -std::exp(brightness * (x[3][0] + x[3][1] * zenith)) + x[3][2] + brightness * x[3][3];
  }
  return c;
}

// Relative luminance at zenith angle `eta` and angle `gamma` from the sun.
double relativeLuminance(const std::array<double, 5>& c, double eta, double gamma) {
  return (1 + c[0] * std::exp(c[1] / std::cos(eta))) *
         (1 + c[2] * std::exp(c[3] * gamma) + c[4] * std::cos(gamma) * std::cos(gamma));
}

double radians(double degrees) { return degrees * (kPi / 180.); }

// What gendaylit computes from: the Perez parameters, or irradiances, or
// illuminances, or a global irradiance.
enum class Input { perez, normal_irradiance, illuminance, horizontal_irradiance, global_irradiance };

// The program stops with its "error sky" (a black sky, status 0).
struct ErrorSky {};

struct Daylight {
  std::string program;
  GeneratorOutput out;

  // The command line.
  int year = 0;
  int month = 0;  // 0: solar angles given
  int day = 0;
  double hour = 0;
  bool solar_time_given = false;
  double altitude = 0, azimuth = 0;
  solar::Site site;
  int cloudy = 0;
  bool sun = true;
  double dew_point = 10.97353115;  // deg C; gives 2 cm of precipitable water
  double ground_reflectance = 0.2;
  int output = 0;                  // 0 visible W, 1 solar W, 2 lumen
  Input input = Input::perez;
  bool warn = true;
  bool colour = false;
  float interval = 0;  // minutes
  // The daylight locus (xd = l1/T^3 + l2/T^2 + l3/T + l4 below and above
  // 7000 K, yd = l9 xd^2 + l10 xd + l11), Berlin's by default.
  std::array<float, 11> locus = {-4.843e9f, 2.5568e6f, 0.24282e3f, 0.23258f, -4.843e9f, 2.5568e6f,
                                 0.24282e3f, 0.23258f,  -1.2848f,   1.7519f,   -0.093786f};

  // State, changed as gendaylit changes it.
  double clearness = 0, brightness = 0;   // epsilon, delta
  double diffuse_irradiance = 0, direct_irradiance = 0, global_irradiance = 0;
  double diffuse_illuminance = 0, direct_illuminance = 0;
  double solar_time = 0;
  double sun_zenith = 0;  // degrees
  double day_number = 0;
  double water = 0;       // precipitable water, cm
  double sun_dir[3] = {0, 0, 0};
  std::array<double, 5> coefficients{};
  double diffuse_norm = 0, solar_radiance = 0, ground = 0;

  void warning(const std::string& line) {
    if (warn) out.warnings.push_back(line);
  }
  [[noreturn]] void errorSky() {
    sun_dir[0] = -std::sin(azimuth) * std::cos(altitude);
    sun_dir[1] = -std::cos(azimuth) * std::cos(altitude);
    sun_dir[2] = std::sin(altitude);
    appendFormat(out.text, "# Local solar time: %.2f\n", solar_time);
    appendFormat(out.text, "# Solar altitude and azimuth: %.1f %.1f\n", altitude * 180 / kPi, azimuth * 180 / kPi);
    out.text += "\nvoid brightfunc skyfunc\n2 skybright perezlum.cal\n0\n";
    appendFormat(out.text, "10 0.00 0.00  0.000 0.000 0.000 0.000 0.000  %f %f %f \n", sun_dir[0], sun_dir[1],
                 sun_dir[2]);
    throw ErrorSky{};
  }

  // Sunrise and sunset in solar hours (the IES declination, in the single
  // precision gendaylit works them out in).
  double halfDay() const {
    const float w = single(-1 * (std::tan(site.latitude) * std::tan(solar::declination(solar::dayOfYear(month, day)))));
    const float root = 1.0f - w * w;
    return (kPi / 2 - std::atan2(static_cast<double>(w), std::sqrt(static_cast<double>(root)))) * 180 / (kPi * 15);
  }
  double sunrise() const { return 12 - halfDay(); }
  double sunset() const { return 12 + halfDay(); }

  void clampParameters() {
    if (clearness < kClearnessMin) clearness = kClearnessMin;
    if (clearness > kClearnessMax) clearness = kClearnessMax - 0.001;
    if (brightness < kBrightnessMin) brightness = kBrightnessMin;
    if (brightness > kBrightnessMax) brightness = kBrightnessMax;
  }
  double eccentricity() const {
    const double day_angle = 2 * kPi * (day_number - 1) / 365;
    return 1.00011 + 0.034221 * std::cos(day_angle) + 0.00128 * std::sin(day_angle) +
           0.000719 * std::cos(2 * day_angle) + 0.000077 * std::sin(2 * day_angle);
  }
  // Kasten's relative air mass; the sun below the horizon counts as on it.
  double airMass() {
    if (sun_zenith > 90) {
      warning("Warning: air mass has reached the maximal value");
      sun_zenith = 90;
    }
    return 1 / (std::cos(sun_zenith * kPi / 180) + 0.15 * std::exp(std::log(93.885 - sun_zenith) * (-1.253)));
  }
  // Z^3 * 1.041, the clearness formula's zenith term.
  double zenithTerm() const {
    return 1.041 * sun_zenith * kPi / 180 * sun_zenith * kPi / 180 * sun_zenith * kPi / 180;
  }
  double skyBrightness() { return diffuse_irradiance * airMass() / (kSolarConstant * eccentricity()); }
  double skyClearness() const {
    return ((diffuse_irradiance + direct_irradiance) / diffuse_irradiance + zenithTerm()) / (1 + zenithTerm());
  }
  double diffuseFromBrightness() { return brightness / airMass() * (kSolarConstant * eccentricity()); }
  double directFromClearness() {
    const double value = diffuseFromBrightness();
    return value * ((clearness - 1) * (1 + zenithTerm()));
  }
  double diffuseEfficacy() {
    clampParameters();
    const int bin = efficacyBin(clearness, kClearnessMax);
    if (bin < 0) {
      std::string line;
      appendFormat(line, "Warning: sky clearness (= %.3f) too high, printing error sky", clearness);
      warning(line);
      errorSky();
    }
    const auto b = static_cast<std::size_t>(bin);
    const Efficacy& e = kDiffuseEfficacy;
    return e.a[b] + e.b[b] * water + e.c[b] * std::cos(sun_zenith * kPi / 180) + e.d[b] * std::log(brightness);
  }
  double directEfficacy() const {
    const int bin = efficacyBin(clearness, 12.1);
    if (bin < 0) return std::numeric_limits<double>::quiet_NaN();  // gendaylit reads an unset bin
    const auto b = static_cast<std::size_t>(bin);
    const Efficacy& e = kDirectEfficacy;
    const double value =
        e.a[b] + e.b[b] * water + e.c[b] * std::exp(5.73 * sun_zenith * kPi / 180 - 5) + e.d[b] * brightness;
    return value < 0 ? 0 : value;
  }

  // gendaylit's checks of a direct and a diffuse value ("illuminance" or
  // "irradiance"): negative ones become 0; none at all with the sun up, or
  // a direct one beyond the solar constant, give the error sky.
  void checkPair(double& direct, double& diffuse, const std::string& what, double solar_constant) {
    if (direct < 0) {
      warning("Warning: direct " + what + " < 0. Using 0.0");
      direct = 0.0;
    }
    if (diffuse < 0) {
      warning("Warning: diffuse " + what + " < 0. Using 0.0");
      diffuse = 0.0;
    }
    if (direct + diffuse == 0 && altitude > 0) {
      warning("Warning: zero " + what + " at sun altitude > 0, printing error sky");
      errorSky();
    }
    if (direct > solar_constant) {
      warning("Warning: direct " + what + " exceeds solar constant");
      errorSky();
    }
  }
  void checkIlluminances() { checkPair(direct_illuminance, diffuse_illuminance, "illuminance", kSolarConstantLux); }
  void checkIrradiances() { checkPair(direct_irradiance, diffuse_irradiance, "irradiance", kSolarConstant); }
  // Illuminances from irradiances through the efficacy models.
  void illuminancesFromIrradiances() {
    diffuse_illuminance = diffuse_irradiance * diffuseEfficacy();
    direct_illuminance = direct_irradiance * directEfficacy();
    checkIlluminances();
  }
  void parametersFromIrradiances() {
    checkIrradiances();
    brightness = skyBrightness();
    clearness = skyClearness();
    clampParameters();
    if (output == 0 || output == 2) illuminancesFromIrradiances();
  }
  // Irradiances from illuminances: start from the solar constants' ratio and
  // apply the efficacy models nine times over.
  void irradiancesFromIlluminances() {
    double last_diffuse = 0.1, last_direct = 0.1;
    diffuse_irradiance = diffuse_illuminance * kSolarConstant / kSolarConstantLux;
    direct_irradiance = direct_illuminance * kSolarConstant / kSolarConstantLux;
    clearness = skyClearness();
    brightness = skyBrightness();
    clampParameters();
    // gendaylit's test whether to go on holds for every clearness and
    // brightness clampParameters() lets through, so it always makes nine.
    const auto go_on = [&] {
      return std::abs(diffuse_irradiance - last_diffuse) > 10 || std::abs(direct_irradiance - last_direct) > 10 ||
             !(clearness < kClearnessMin || clearness > kClearnessMax) ||
             !(brightness < kBrightnessMin || brightness > kBrightnessMax);
    };
    for (int round = 0; round < 9 && go_on(); ++round) {
      last_diffuse = diffuse_irradiance;
      last_direct = direct_irradiance;
      diffuse_irradiance = diffuse_illuminance / diffuseEfficacy();
      const double efficacy = directEfficacy();
      direct_irradiance = efficacy < 0.1 ? 0 : direct_illuminance / efficacy;
      brightness = skyBrightness();
      clearness = skyClearness();
      clampParameters();
    }
  }

  void sunPosition();
  void skyParameters();
  void compute();
  void print();
};

void Daylight::sunPosition() {
  double declination = 0;
  solar_time = hour;
  if (year != 0) {
    const solar::AlmanacSun s = solar::almanacSun(solar::almanacDays(year, month, day, hour, site), site);
    declination = s.declination;
    if (!solar_time_given) solar_time = s.solar_time;
  } else {
    const int day_of_year = solar::dayOfYear(month, day);
    declination = solar::declination(day_of_year);
    if (!solar_time_given) solar_time = hour + solar::solarTimeOffset(day_of_year, site);
  }
  const auto stop = [&](const char* format) {
    std::string line;
    appendFormat(line, format, month, day, hour);
    warning(line);
    altitude = solar::altitude(site, declination, solar_time);
    azimuth = solar::azimuth(site, declination, solar_time);
    errorSky();
  };
  if (interval != 0) {
    // Hourly data stand for an interval: near sunrise and sunset, move the
    // instant to the middle of the part of the interval with the sun up.
    if (interval < 0) throw SceneError("time interval negative");
    const double half = interval / 120;  // single precision, as gendaylit has it
    if (std::abs(sunrise() - solar_time) <= half) {
      solar_time = (solar_time + half + sunrise()) / 2;
      std::string line;
      appendFormat(line, "Solar position corrected at time step %d %d %.3f", month, day, hour);
      warning(line);
    }
    if (std::abs(sunset() - solar_time) < half) {
      solar_time = (solar_time - half + sunset()) / 2;
      std::string line;
      appendFormat(line, "Solar position corrected at time step %d %d %.3f", month, day, hour);
      warning(line);
    }
    if (solar_time < sunrise() - half || solar_time > sunset() + half)
      stop("Warning: sun position too low, printing error sky at %d %d %.3f");
  } else if (solar_time < sunrise() || solar_time > sunset()) {
    stop("Warning: sun altitude below zero at time step %i %i %.2f, printing error sky");
  }
  altitude = solar::altitude(site, declination, solar_time);
  azimuth = solar::azimuth(site, declination, solar_time);
  day_number = solar::dayOfYear(month, day);
}

void Daylight::skyParameters() {
  switch (input) {
    case Input::perez:
      clampParameters();
      diffuse_irradiance = diffuseFromBrightness();
      direct_irradiance = directFromClearness();
      checkIrradiances();
      if (output == 0 || output == 2) illuminancesFromIrradiances();
      break;
    case Input::normal_irradiance:
      parametersFromIrradiances();
      break;
    case Input::illuminance:
      checkIlluminances();
      irradiancesFromIlluminances();
      clampParameters();
      break;
    case Input::horizontal_irradiance:
      if (altitude <= 0) {
        warning("Warning: sun altitude < 0, proceed with irradiance values of zero");
        direct_irradiance = 0;
        diffuse_irradiance = 0;
      } else {
        direct_irradiance = direct_irradiance / std::sin(altitude);
      }
      parametersFromIrradiances();
      break;
    case Input::global_irradiance:
      // Erbs, Klein and Duffie (1982): the diffuse fraction from the
      // clearness index, then as -G.
      if (altitude <= 0) {
        if (global_irradiance > 50)
          warning("Warning: global irradiance higher than 50 W/m^2 while the sun altitude is lower than zero");
        global_irradiance = diffuse_irradiance = direct_irradiance = 0;
      } else {
        const double extraterrestrial = kSolarConstant * eccentricity() * std::sin(altitude);
        if (global_irradiance > extraterrestrial) {
          warning("Warning: global irradiance is higher than the time-dependent solar constant s0");
          global_irradiance = extraterrestrial * 0.999;
        }
        const double kt = global_irradiance / extraterrestrial;
        if (kt <= 0.22)
          diffuse_irradiance = global_irradiance * (1 - 0.09 * kt);
        else if (kt <= 0.8)
          diffuse_irradiance = global_irradiance * (0.9511 - 0.1604 * kt + 4.388 * std::pow(kt, 2) -
                                                    16.638 * std::pow(kt, 3) + 12.336 * std::pow(kt, 4));
        else if (kt < 1)
          diffuse_irradiance = global_irradiance * (0.165);
        direct_irradiance = global_irradiance - diffuse_irradiance;
        appendFormat(out.text, "# erbs_s0, erbs_kt, irr_dir_h, irr_diff: %.3f %.3f %.3f %.3f\n", extraterrestrial,
                     kt, direct_irradiance, diffuse_irradiance);
        out.text += "# WARNING: the -E option is only recommended for a rough estimation!\n";
        direct_irradiance = direct_irradiance / std::sin(altitude);
      }
      parametersFromIrradiances();
      break;
  }
}

void Daylight::compute() {
  if (month != 0) sunPosition();
  if (cloudy == 0 && altitude > 87. * kPi / 180.) {
    warning(program + ": warning - sun too close to zenith, reducing altitude to 87 degrees");
    altitude = 87. * kPi / 180.;
  }
  sun_dir[0] = -std::sin(azimuth) * std::cos(altitude);
  sun_dir[1] = -std::cos(azimuth) * std::cos(altitude);
  sun_dir[2] = std::sin(altitude);
  sun_zenith = 90 - altitude * 180 / kPi;
  skyParameters();

  // Perez's model reaches only [1, 12.01): gendaylit would stop here.
  if (clearness < kClearnessMin || clearness >= kClearnessMax) throw SceneError("epsilon out of range");
  const double zenith = radians(sun_zenith);
  coefficients = perezCoefficients(zenith, clearness, brightness);

  // Integrate the relative luminance times cos over 145 patches of equal
  // weight in eight rings of zenith angle 84, 72, ... 0 degrees.
  constexpr std::array<int, 8> kRingPatches = {30, 30, 24, 24, 18, 12, 6, 1};
  double integral = 0;
  for (int ring = 0; ring < 8; ++ring) {
    const auto theta = static_cast<float>(84 - 12 * ring);
    const int n = kRingPatches[static_cast<std::size_t>(ring)];
    for (int k = 0; k < n; ++k) {
      const auto phi = static_cast<float>(k * (360 / n));
      const double t = radians(theta);
      const double cos_gamma = std::cos(zenith) * std::cos(t) + std::sin(zenith) * std::sin(t) * std::cos(radians(phi));
      const double gamma = cos_gamma > 1 ? 0 : std::acos(cos_gamma);
      const float luminance = single(relativeLuminance(coefficients, t, gamma));
      integral += luminance * std::cos(radians(theta));
    }
  }
  integral *= 2. * kPi / 145.;

  switch (output) {
    case 0: diffuse_norm = diffuse_illuminance / integral / kWhiteEfficacy; break;
    case 1: diffuse_norm = diffuse_irradiance / integral; break;
    case 2: diffuse_norm = diffuse_illuminance / integral; break;
    default: throw SceneError("Wrong output specification.");
  }
  const double sun_solid_angle = 2 * kPi * (1 - std::cos(kHalfSunAngle * kPi / 180));
  if (output == 0)
    solar_radiance = direct_illuminance / sun_solid_angle / kWhiteEfficacy;
  else if (output == 1)
    solar_radiance = direct_irradiance / sun_solid_angle;
  else
    solar_radiance = direct_illuminance / sun_solid_angle;

  // The ground: the zenith radiance times a CIE sky's horizontal factor,
  // plus the sun's share, times the reflectance.
  const double zenith_radiance = relativeLuminance(coefficients, 0.0, zenith) * diffuse_norm;
  // Unset for a clearness that is not a number (gendaylit leaves it so).
  double norm = 0;
  if (clearness == 1) norm = 0.777778;
  if (clearness >= 6) norm = cie::clearIrradianceFactor(altitude) / cie::clearZenithFactor(altitude) / kPi;
  if (clearness > 1 && clearness < 6)
    norm = cie::intermediateIrradianceFactor(altitude) / cie::intermediateZenithFactor(altitude) / kPi;
  ground = zenith_radiance * norm;
  if (sun && clearness > 1) ground += 6.8e-5 / kPi * solar_radiance * sun_dir[2];
  ground *= ground_reflectance;

  if (coefficients[1] > 0) {
    std::string line;
    appendFormat(line, "Warning: positive Perez parameter B (= %lf), printing error sky", coefficients[1]);
    warning(line);
    errorSky();
  }
}

void Daylight::print() {
  std::string& text = out.text;
  appendFormat(text, "# Local solar time: %.2f\n", solar_time);
  appendFormat(text, "# Solar altitude and azimuth: %.1f %.1f\n", altitude * 180 / kPi, azimuth * 180 / kPi);
  appendFormat(text, "# epsilon, delta, atmospheric precipitable water content : %.4f %.4f %.4f \n", clearness,
               brightness, water);
  if (sun) {
    text += "\nvoid light solar\n0\n0\n";
    if (clearness > 1)
      appendFormat(text, "3 %.3e %.3e %.3e\n", solar_radiance, solar_radiance, solar_radiance);
    else
      text += "3 0.0 0.0 0.0\n";
    text += "\nsolar source sun\n0\n0\n";
    appendFormat(text, "4 %f %f %f %f\n", sun_dir[0], sun_dir[1], sun_dir[2], 2 * kHalfSunAngle);
  }
  // Diakite's colour model covers overcast and clear skies only.
  if (colour && clearness < 4.5 && clearness > 1.065) {
    std::string line;
    appendFormat(line, "\twarning: sky clearness(epsilon)= %f ", clearness);
    out.warnings.push_back(line);
    out.warnings.emplace_back("\twarning: intermediate sky!! ");
    out.warnings.emplace_back("\twarning: color model for intermediate sky pending  ");
    out.warnings.emplace_back("\twarning: no color output ! ");
    colour = false;
  }
  const auto& c = coefficients;
  if (colour) {
    text += "\nvoid colorfunc skyfunc\n4 skybright_r skybright_g skybright_b perezlum_c.cal\n0\n";
    appendFormat(text, "22 %.3e %.3e %lf %lf %lf %lf %lf %f %f %f %f", diffuse_norm, ground, c[0], c[1], c[2], c[3],
                 c[4], sun_dir[0], sun_dir[1], sun_dir[2], clearness);
    for (float l : locus) appendFormat(text, " %f", static_cast<double>(l));
    text += '\n';
  } else {
    text += "\nvoid brightfunc skyfunc\n2 skybright perezlum.cal\n0\n";
    appendFormat(text, "10 %.3e %.3e %lf %lf %lf %lf %lf %f %f %f \n", diffuse_norm, ground, c[0], c[1], c[2], c[3],
                 c[4], sun_dir[0], sun_dir[1], sun_dir[2]);
  }
}

std::string defaultsText() {
  const solar::Site site;
  std::string text;
  appendFormat(text, "-g %f\t\t\t# Ground plane reflectance\n", 0.2);
  appendFormat(text, "-t %f\t\t\t# Atmospheric betaturbidity\n", 0.1);
  appendFormat(text, "-a %f\t\t\t# Site latitude (degrees)\n", site.latitude * (180 / kPi));
  appendFormat(text, "-o %f\t\t\t# Site longitude (degrees)\n", site.longitude * (180 / kPi));
  appendFormat(text, "-m %f\t\t\t# Standard meridian (degrees)\n", site.meridian * (180 / kPi));
  return text;
}

// -O's value as gendaylit takes it (atof into an int); -1 for what no int holds.
int outputKind(double value) {
  if (!(value > -2147483649.0 && value < 2147483648.0)) return -1;
  return static_cast<int>(value);
}

void parseOptions(const std::vector<std::string>& argv, Daylight& d) {
  // gendaylit knows an option by its second character alone.
  for (OptionWords w(argv); w.next();) {
    const std::string& word = w.word();
    const auto real = [&] { return w.real(); };
    switch (w.letter()) {
      case 'd':
        d.dew_point = real();
        if (d.dew_point < -40 || d.dew_point > 40) d.dew_point = 10.97353115;
        break;
      case 's':
        d.cloudy = 0;
        d.sun = w.plus();
        break;
      case 'y': d.year = w.integer(); break;
      case 'R': w.value(); break;  // read and not used
      case 'c':
        d.cloudy = w.plus() ? 2 : 1;
        d.sun = false;
        break;
      case 'C':
        if (word[2] == 'I' && word[3] == 'E') {  // -CIE: the CIE daylight locus
          d.locus = {-4.607e9f, 2.9678e6f, 0.09911e3f, 0.244063f, -2.0064e9f, 1.9018e6f,
                     0.24748e3f, 0.23704f, -3.0f, 2.87f, -0.275f};
        } else {
          d.colour = true;
        }
        break;
      case 'l':
        for (int k = 0; k < 4; ++k) {
          d.locus[static_cast<std::size_t>(k)] = single(real());
          d.locus[static_cast<std::size_t>(k + 4)] = d.locus[static_cast<std::size_t>(k)];
        }
        for (int k = 8; k < 11; ++k) d.locus[static_cast<std::size_t>(k)] = single(real());
        break;
      case 't':
      case 'b': w.value(); break;  // accepted, not used by the Perez sky
      case 'w': d.warn = false; break;
      case 'g': d.ground_reflectance = real(); break;
      case 'a': d.site.latitude = real() * (kPi / 180); break;
      case 'o': d.site.longitude = real() * (kPi / 180); break;
      case 'm': d.site.meridian = real() * (kPi / 180); break;
      case 'O': d.output = outputKind(real()); break;
      case 'P':
        d.input = Input::perez;
        d.clearness = real();
        d.brightness = real();
        break;
      case 'W':
        d.input = Input::normal_irradiance;
        d.direct_irradiance = real();
        d.diffuse_irradiance = real();
        break;
      case 'L':
        d.input = Input::illuminance;
        d.direct_illuminance = real();
        d.diffuse_illuminance = real();
        break;
      case 'G':
        d.input = Input::horizontal_irradiance;
        d.direct_irradiance = real();
        d.diffuse_irradiance = real();
        break;
      case 'E':
        d.input = Input::global_irradiance;
        d.global_irradiance = real();
        break;
      case 'i': d.interval = single(real()); break;
      default: useError("unknown option: " + word);
    }
  }
}

}  // namespace

GeneratorOutput gendaylit(const std::vector<std::string>& argv) {
  Daylight d;
  d.program = argv.empty() ? "gendaylit" : argv[0];
  if (argv.size() == 2 && argv[1] == "-defaults") {
    d.out.text = defaultsText();
    return d.out;
  }
  const SkyStart start = parseSkyStart(argv);
  d.month = start.month;
  d.day = start.day;
  d.altitude = start.altitude;
  d.azimuth = start.azimuth;
  if (d.month != 0) {
    d.hour = leadingReal(argv[3]);
    if (d.hour < 0 || d.hour >= 24) useError("bad hour");
    d.solar_time_given = argv[3][0] == '+';
  }
  parseOptions(argv, d);
  if (d.month != 0 && !d.solar_time_given && std::abs(d.site.meridian - d.site.longitude) > 45 * kPi / 180) {
    std::string line = d.program + ": warning: ";
    appendFormat(line, "%.1f hours btwn. standard meridian and longitude", (d.site.longitude - d.site.meridian) * 12 / kPi);
    d.out.warnings.push_back(line);
  }
  d.water = std::exp(0.07 * d.dew_point - 0.075);
  d.out.text.push_back('#');  // empty until now
  for (const std::string& word : argv) {
    d.out.text += ' ';
    d.out.text += word.c_str();
  }
  d.out.text += '\n';
  try {
    d.compute();
    d.print();
  } catch (const ErrorSky&) {
  }
  return d.out;
}

}  // namespace parser

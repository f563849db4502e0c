#include "parser/solar_position.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "rad/maths.h"

namespace parser::solar {
namespace {

using rad::kPi;
constexpr double kDeg = kPi / 180.0;

// Brings an angle into [0, period) by whole periods, the way the generators
// do it (repeated subtraction, so the result is the same to the last bit);
// far-off values are first reduced with fmod so that an absurd year cannot
// keep us looping.
double wrap(double r, double period) {
  if (std::abs(r) > 1e6 * period) r = std::fmod(r, period);
  while (r < 0) r += period;
  while (r >= period) r -= period;
  return r;
}

}  // namespace

int dayOfYear(int month, int day) {
  // Days before the first of each month in a year of 365 days.
  static constexpr std::array<int, 12> kBefore = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  return kBefore.at(static_cast<std::size_t>(month - 1)) + day;
}

double solarTimeOffset(int day_of_year, const Site& site) {
  // The equation of time as two sines (IES Lighting Handbook), plus four
  // minutes per degree between the standard meridian and the site.
  return 0.170 * std::sin((4.0 * kPi / 373.0) * (day_of_year - 80)) -
         0.129 * std::sin((2.0 * kPi / 355.0) * (day_of_year - 8)) +
         (12.0 / kPi) * (site.meridian - site.longitude);
}

double declination(int day_of_year) { return 0.4093 * std::sin((2.0 * kPi / 365.0) * (day_of_year - 81)); }

double altitude(const Site& site, double declination, double solar_time) {
  const double hour_angle = solar_time * (kPi / 12.0);
  return std::asin(std::sin(site.latitude) * std::sin(declination) -
                   std::cos(site.latitude) * std::cos(declination) * std::cos(hour_angle));
}

double azimuth(const Site& site, double declination, double solar_time) {
  const double hour_angle = solar_time * (kPi / 12.0);
  return -std::atan2(std::cos(declination) * std::sin(hour_angle),
                     -std::cos(site.latitude) * std::sin(declination) -
                         std::sin(site.latitude) * std::cos(declination) * std::cos(hour_angle));
}

double almanacDays(int year, int month, int day, double hour, const Site& site) {
  // Whole days since 0h UT, 1 January 1949 (leap years every fourth year,
  // exact over the algorithm's range 1950-2050), then the fraction of this
  // one in universal time.
  int64_t days = dayOfYear(month, day);
  if (month > 2 && (year & 3) == 0) ++days;
  const int64_t years = static_cast<int64_t>(year) - 1949;
  days += years * 365 + years / 4;
  const double universal_hour = hour + site.meridian * (12.0 / kPi);
  // 2432916.5 is the Julian date of 1 January 1949 0h, 2451545 that of
  // noon, 1 January 2000.
  return static_cast<double>(days) + universal_hour * (1.0 / 24.0) + (2432916.5 - 2451545.0);
}

AlmanacSun almanacSun(double days, const Site& site) {
  // Mean longitude and mean anomaly, then the ecliptic longitude and the
  // obliquity of the ecliptic.
  const double mean_longitude = wrap(280.460 * kDeg + 0.9856474 * kDeg * days, 2.0 * kPi);
  const double anomaly = wrap(357.528 * kDeg + 0.9856003 * kDeg * days, 2.0 * kPi);
  const double ecliptic = mean_longitude + 1.915 * kDeg * std::sin(anomaly) + 0.020 * kDeg * std::sin(2.0 * anomaly);
  const double obliquity = 23.439 * kDeg - 4e-7 * kDeg * days;
  const double sin_ecliptic = std::sin(ecliptic);

  AlmanacSun sun;
  // Right ascension against the local mean sidereal time gives the hour angle.
  const double right_ascension = std::atan2(sin_ecliptic * std::cos(obliquity), std::cos(ecliptic));
  const double universal_time = 24.0 * (days - std::floor(days)) + 12.0;
  const double greenwich_sidereal = 6.697375 + 0.0657098242 * days + universal_time;
  const double local_sidereal = greenwich_sidereal - site.longitude * (12.0 / kPi);
  sun.solar_time = wrap(local_sidereal - right_ascension * (12.0 / kPi) + 12.0, 24.0);
  sun.declination = std::asin(std::sin(obliquity) * sin_ecliptic);
  return sun;
}

}  // namespace parser::solar

#pragma once
// Where the sun is, as Radiance's sky generators (gensky, gendaylit) work it
// out: the IES Lighting Handbook's approximations by day of the year, and the
// Astronomical Almanac's algorithm (Michalsky, Solar Energy 40(3), 1988) when
// a year is given. Angles are radians; longitudes and meridians are positive
// west of Greenwich, as these programs take them.
#include <numbers>

namespace parser::solar {

// A site. The defaults are the generators' own (San Francisco).
struct Site {
  double latitude = 0.66;                   // north of the equator
  double longitude = 2.13;                  // west of Greenwich
  double meridian = 120.0 * (std::numbers::pi / 180.0);  // of the standard time, west
};

// Day of the year 1..365 for a month 1..12 and day (February has 28 days).
int dayOfYear(int month, int day);
// Hours to add to standard time to get solar time on that day at that site
// (the equation of time and the longitude's distance from the meridian).
double solarTimeOffset(int day_of_year, const Site& site);
// The sun's declination on that day.
double declination(int day_of_year);
// The sun's altitude and azimuth (from south, positive west) for a
// declination and a solar time in hours.
double altitude(const Site& site, double declination, double solar_time);
double azimuth(const Site& site, double declination, double solar_time);

// The almanac algorithm: days from noon UT, 1 January 2000, of a standard
// time (hours) on a date; and the sun's declination and the solar time
// (hours, 0..24) at that instant.
double almanacDays(int year, int month, int day, double hour, const Site& site);
struct AlmanacSun {
  double declination = 0;
  double solar_time = 0;
};
AlmanacSun almanacSun(double days, const Site& site);

}  // namespace parser::solar

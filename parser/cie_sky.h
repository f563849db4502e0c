#pragma once
// The CIE sky luminance distributions' normalisations that Radiance's sky
// generators use (gensky for its sky, gendaylit for its ground): the
// relative luminance of a clear or intermediate sky at the zenith (F2, the
// divisor in skybright.cal) and fits of the ratio of horizontal irradiance
// to zenith radiance times F2, as functions of the solar altitude (radians).
namespace parser::cie {

// The CIE clear sky's indicatrix and gradation at the zenith, which is
// 0.274 (0.91 + 10 exp(-3 z) + 0.45 cos^2 z) for the sun at zenith angle z.
double clearZenithFactor(double solar_altitude);
// The same for the intermediate sky (Radiance's fit).
double intermediateZenithFactor(double solar_altitude);
// Horizontal irradiance of the sky / (zenith radiance) * F2, fourth-degree
// polynomial fits in (altitude - 45 deg) / 45 deg.
double clearIrradianceFactor(double solar_altitude);
double intermediateIrradianceFactor(double solar_altitude);

}  // namespace parser::cie

#pragma once
// The CIE 1931 2-degree standard colorimetric observer (colour matching
// functions x-bar, y-bar, z-bar), published standard data at 1 nm.
#include <array>

namespace rad {

inline constexpr int kCie1931FirstNm = 360;
inline constexpr int kCie1931LastNm = 830;
inline constexpr int kCie1931Count = kCie1931LastNm - kCie1931FirstNm + 1;

// kCie1931[wavelength - kCie1931FirstNm] = {x-bar, y-bar, z-bar}.
extern const std::array<std::array<double, 3>, kCie1931Count> kCie1931;

}  // namespace rad

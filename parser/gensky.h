#pragma once
// Our gensky (Radiance's program, option for option): a CIE clear,
// intermediate, overcast or uniform sky as a brightfunc over skybright.cal,
// with a sun source for the clear and intermediate skies, for a date and
// time at a site or for given solar angles. The text equals real gensky's.
//
//   gensky month day time [options]     time: 14, 14.5, 14:30, 14:30EDT, +14 (solar)
//   gensky -ang altitude azimuth [options]
//   gensky -defaults
//   options: +s -s +i -i -c -u  -g refl  -b zenith | -B irradiance
//            -r radiance | -R irradiance  -t turbidity  -a lat -o lon -m meridian  -y year
#include <string>
#include <vector>

#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written (its last path component goes into
// the output's header). Throws UsageError for a command line gensky answers
// with its usage, SceneError for a bad time or time zone.
GeneratorOutput gensky(const std::vector<std::string>& argv);

}  // namespace parser

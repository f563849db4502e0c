#pragma once
// Our gendaylit (Radiance's program, option for option): the sun and the
// Perez all-weather sky (Perez, Seals and Michalsky, Solar Energy 50(3),
// 1993) as a brightfunc over perezlum.cal, normalised to the diffuse
// horizontal value given, for a date and time at a site or for given solar
// angles. The text equals real gendaylit's.
//
//   gendaylit month day hour [options] | -ang altitude azimuth [options]
//   sky: -W direct-normal diffuse-horizontal (W/m2) | -G direct-horizontal
//        diffuse-horizontal (W/m2) | -L direct-normal diffuse-horizontal (lux)
//        | -E global-horizontal (W/m2) | -P epsilon delta
//   options: -O 0|1|2 (visible W, solar W, lumen) +s -s -c +c -g refl -a -o -m
//            -y year -i minutes -d dewpoint -w -C -CIE -l l1..l7
#include <string>
#include <vector>

#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written (it goes into the header and the
// warnings as it is). Throws UsageError for a command line gendaylit answers
// with its usage, SceneError for the other errors it stops on.
GeneratorOutput gendaylit(const std::vector<std::string>& argv);

}  // namespace parser

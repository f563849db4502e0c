#pragma once
// Our genprism (Radiance's program, option for option): a polygon in the
// z = 0 plane, given on the command line ("N x1 y1 .. xN yN"), in a file or
// on standard input ("-"), extruded along a vector (-l, default 0 0 1), with
// its end caps (-e leaves them out), its closing side (-c leaves it out) and
// its edges optionally rounded with cylinders and spheres (-r radius). The
// text is real genprism's, digit for digit.
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written. Throws GeneratorFailure with the
// real program's message (its usage, "genprism: not enough vertices", ...);
// its warning about non-numerical data in a vertex file is a warning.
GeneratorOutput genprism(const std::vector<std::string>& argv, const GeneratorInput& in);

}  // namespace parser

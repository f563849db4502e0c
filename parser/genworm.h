#pragma once
// Our genworm (Radiance's program, option for option): a worm along the
// curve (x(t), y(t), z(t)) with radius r(t), t from 0 to 1 in nseg steps,
// as nseg cones or cylinders joined by nseg + 1 spheres. The functions are
// expressions of the function language, with -e definitions and -f files.
// The text is real genworm's, digit for digit.
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written. Throws GeneratorFailure with the
// real program's message (its usage, "genworm: cannot find file 'f.cal'"),
// SceneError for an error in the expressions; warnings of the evaluation
// ("Division by zero") are warnings.
GeneratorOutput genworm(const std::vector<std::string>& argv, const GeneratorInput& in);

}  // namespace parser

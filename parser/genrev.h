#pragma once
// Our genrev (Radiance's program, option for option): the surface of
// revolution about the z axis of the curve (z(t), r(t)), t from 0 to 1 in
// nseg steps, as cones, cups, cylinders, tubes and rings; -s smooths it with
// a Phong texfunc (rev.cal's rev_dx, rev_dy, rev_dz) interpolating the
// normals. The functions are expressions of the function language, with -e
// definitions and -f files. The text is real genrev's, digit for digit.
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written. Throws GeneratorFailure with the
// real program's message, SceneError for an error in the expressions;
// warnings of the evaluation are warnings.
GeneratorOutput genrev(const std::vector<std::string>& argv, const GeneratorInput& in);

}  // namespace parser

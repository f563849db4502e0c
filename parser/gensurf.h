#pragma once
// Our gensurf (Radiance's program, option for option): the parametric
// surface (x(s,t), y(s,t), z(s,t)), s and t from 0 to 1 in m and n steps, as
// quadrilaterals and triangles (or a Wavefront .OBJ mesh with -o); z, or all
// three coordinates, may come from a data file of (m+1)*(n+1) or m*n values
// instead; valid(s,t) <= 0 cuts holes; -s smooths with Phong texfuncs
// (surf.cal) or OBJ normals; -i turns the normals over. The functions are
// expressions of the function language, with -e definitions and -f files.
// The text is real gensurf's, digit for digit.
#include <string>
#include <vector>

#include "parser/gen_input.h"
#include "parser/generator.h"

namespace parser {

// argv[0] is the program name as written. Throws GeneratorFailure with the
// real program's message (its usage, "height.dat: bad number of data
// points", ...), SceneError for an error in the expressions; warnings of
// the evaluation are warnings.
GeneratorOutput gensurf(const std::vector<std::string>& argv, const GeneratorInput& in);

}  // namespace parser

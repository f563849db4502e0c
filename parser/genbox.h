#pragma once
// Our genbox (Radiance's program; scene-format.md §8): a box as six
// quadrilaterals, optionally inward (-i), bevelled (-b) or with rounded
// edges and corners as cylinders and spheres (-r). Output is byte for byte
// what real genbox writes.
#include <string>
#include <vector>

namespace parser {

// argv[0] is the program name. Throws SceneError on bad arguments.
std::string genbox(const std::vector<std::string>& argv);

}  // namespace parser

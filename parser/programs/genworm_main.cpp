// genworm: Radiance's genworm (parser/genworm.h).
#include "parser/genworm.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) { return parser::runInputGenerator("genworm", parser::genworm, argc, argv); }

// genprism: Radiance's genprism (parser/genprism.h).
#include "parser/genprism.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) { return parser::runInputGenerator("genprism", parser::genprism, argc, argv); }

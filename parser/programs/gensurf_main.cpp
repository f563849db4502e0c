// gensurf: Radiance's gensurf (parser/gensurf.h).
#include "parser/gensurf.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) { return parser::runInputGenerator("gensurf", parser::gensurf, argc, argv); }

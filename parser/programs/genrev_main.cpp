// genrev: Radiance's genrev (parser/genrev.h).
#include "parser/genrev.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) { return parser::runInputGenerator("genrev", parser::genrev, argc, argv); }

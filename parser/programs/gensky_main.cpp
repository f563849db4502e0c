// gensky: Radiance's gensky (parser/gensky.h).
#include "parser/gensky.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) {
  return parser::runGenerator("gensky", parser::gensky,
                              "Usage: gensky month day time [options]\n"
                              "   Or: gensky -ang altitude azimuth [options]\n"
                              "   Or: gensky -defaults\n",
                              argc, argv);
}

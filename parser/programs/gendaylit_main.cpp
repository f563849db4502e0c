// gendaylit: Radiance's gendaylit (parser/gendaylit.h).
#include "parser/gendaylit.h"
#include "parser/programs/generator_main.h"

int main(int argc, char** argv) {
  return parser::runGenerator(
      "gendaylit", parser::gendaylit,
      "Usage: gendaylit month day hour [options]   (hour: decimal, +hour for solar time)\n"
      "   Or: gendaylit -ang altitude azimuth [options]\n"
      "   Or: gendaylit -defaults\n"
      "The sky, one of:\n"
      "  -W direct_normal diffuse_horizontal   irradiances, W/m2\n"
      "  -G direct_horizontal diffuse_horizontal   irradiances, W/m2\n"
      "  -L direct_normal diffuse_horizontal   illuminances, lux\n"
      "  -E global_horizontal   irradiance, W/m2 (Erbs's diffuse fraction)\n"
      "  -P epsilon delta   Perez's sky clearness and brightness\n"
      "Options: -O 0|1|2 (visible W/m2/sr, solar W/m2/sr, cd/m2)  -s  -g reflectance\n"
      "  -a latitude -o longitude -m meridian (degrees, west positive)  -y year\n"
      "  -i minutes  -d dew_point  -w  -C  -CIE  -l l1 .. l7\n",
      argc, argv);
}

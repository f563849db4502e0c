#pragma once
// The options rad derives from a .rif's settings (Radiance's rad.c:
// renderopts and its low/medium/high quality tables, pfiltopts, the
// resolution and report settings, oconv's and mkillum's options). Every
// string here is built as rad builds it, each option word preceded by a
// space, so that the commands print character for character as rad's.
#include <string>

#include "rif/variables.h"

namespace rif {

struct RenderOptions {
  std::string render;   // the rendering options (-dp ... -lw, then render=)
  std::string picture;  // -ps and -pt, then the rpict= options
  // Bounces of the overture run that fills the ambient file before each view
  // (medium and high quality with AMBFILE and indirect light); 0: none.
  int overture = 0;
};

// `cube_size` is the octree cube's size (rad's getoctcube), which scales the
// ambient resolution -ar to the zone. `renderer` is the program: rpict= may
// name another one (its first word when that is not an option); unless
// `keep_renderer` the program word replaces `renderer`.
// Throws badValue for a ZONE without six numbers or with an empty extent,
// and for a ZONE neither E nor I without EXPOSURE.
RenderOptions renderOptions(const Variables& vars, double cube_size, std::string& renderer,
                            bool keep_renderer);

// The -av value: 0.18 over the exposure (a multiplier, or ±stops), else 10
// outdoors (ZONE E) and 0.01 indoors (ZONE I).
double ambientValue(const Variables& vars);

// pfilt's options (-1 -e EXP, -r .6 at medium quality, -m .25 at high, then
// pfilt=); pfilt= may name the program as its first word.
std::string pfiltOptions(const Variables& vars, std::string& pfilt_program);

struct Resolution {
  int x = 512, y = 512;  // the final picture's (RESOLUTION)
  double aspect = 1.0;
  int multiplier = 1;    // rendered at multiplier times: 1, 2, 3 for L, M, H
  std::string options;   // "-x N -y N" (with "-pa A" when RESOLUTION gives it)
};
// Throws badValue when RESOLUTION does not start with a number.
Resolution resolution(const Variables& vars);

// " -t seconds" and " -e file" from REPORT (minutes [file]); empty without it.
std::string reportOptions(const Variables& vars);

// Checks up front what rad would find bad only on the way (ZONE, EXPOSURE,
// RESOLUTION, REPORT), so that no command runs before a bad value is
// reported.
void checkSettings(const Variables& vars);

// oconv's, mkillum's and mkpmap's options from their variables, which may name
// the program first as rpict= does; mkillum and mkpmap get "-n N" with N > 1
// processes.
std::string oconvOptions(const Variables& vars, std::string& program);
std::string mkillumOptions(const Variables& vars, int processes, std::string& program);
std::string mkpmapOptions(const Variables& vars, int processes, std::string& program);

}  // namespace rif

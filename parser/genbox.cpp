#include "parser/genbox.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "parser/error.h"
#include "parser/gen_input.h"

namespace parser {
namespace {

// One character per vertex code in names (genbox's naming alphabet).
constexpr std::string_view kLetters = "0123456789._ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz";

struct Box {
  std::string material, name;
  double size[3] = {0, 0, 0};
  double bevel = 0;
  bool inward = false;
  std::string out;

  // Vertex code, octal 0abc: bit i (i = 0,1,2 for x,y,z) picks 0 or the size
  // along axis i; bit 3+i moves that coordinate in by the bevel.
  void vertex(int v) {
    for (int i = 0; i < 3; ++i) {
      const bool far = ((v >> i) & 1) != static_cast<int>(inward);
      double x;
      if ((v >> (3 + i)) & 1)
        x = far ? size[i] - bevel : bevel;
      else
        x = far ? size[i] : 0.0;
      char buf[40];
      const int n = std::snprintf(buf, sizeof buf, "\t%18.12g", x);
      out.append(buf, static_cast<std::size_t>(n));
    }
    out += '\n';
  }
  void header(const char* type, std::initializer_list<int> codes) {
    out += '\n';
    out += material;
    out += ' ';
    out += type;
    out += ' ';
    out += name;
    out += '.';
    for (int c : codes) out += kLetters[static_cast<std::size_t>(c)];
    out += "\n0\n0\n";
  }
  void side(int a, int b, int c, int d) {
    header("polygon", {a, b, c, d});
    out += "12\n";
    for (int v : {a, b, c, d}) vertex(v);
  }
  void corner(int a, int b, int c) {
    header("polygon", {a, b, c});
    out += "9\n";
    for (int v : {a, b, c}) vertex(v);
  }
  void edge(int a, int b) {
    header("cylinder", {a, b});
    out += "7\n";
    vertex(a);
    vertex(b);
    radius();
  }
  void ball(int a) {
    header("sphere", {a});
    out += "4\n";
    vertex(a);
    radius();
  }
  void radius() {
    char buf[40];
    const int n = std::snprintf(buf, sizeof buf, "\t%18.12g\n", bevel);
    out.append(buf, static_cast<std::size_t>(n));
  }
};

[[noreturn]] void usage(const std::string& prog) {
  throw SceneError("usage: " + prog + " material name xsize ysize zsize [-i] [-b bevel | -r round [-n nsegs][-s]] [-o]");
}

}  // namespace

std::string genbox(const std::vector<std::string>& av) {
  const std::string prog = av.empty() ? "genbox" : av[0];
  if (av.size() < 6) usage(prog);
  Box box;
  box.material = av[1];
  box.name = av[2];
  for (int i = 0; i < 3; ++i) {
    box.size[i] = std::strtod(av[3 + static_cast<std::size_t>(i)].c_str(), nullptr);
    if (!(box.size[i] > 0.0)) throw SceneError("box sizes must be positive numbers, got '" + av[3 + static_cast<std::size_t>(i)] + "'");
  }
  bool rounded = false, obj_output = false;
  int segments = 1;
  for (std::size_t i = 6; i < av.size(); ++i) {
    const std::string& w = av[i];
    if (w.size() < 2 || w[0] != '-') usage(prog);
    switch (w[1]) {
      case 'o': obj_output = true; break;
      case 'i': box.inward = true; break;
      case 's': break;  // smoothing only matters for the mesh output
      case 'r':
        rounded = true;
        [[fallthrough]];
      case 'b':
        if (i + 1 >= av.size()) usage(prog);
        box.bevel = std::strtod(av[++i].c_str(), nullptr);
        if (!(box.bevel > 0.0)) usage(prog);
        break;
      case 'n':
        if (i + 1 >= av.size()) usage(prog);
        segments = std::atoi(av[++i].c_str());
        if (segments <= 0) usage(prog);
        break;
      default:
        usage(prog);
    }
  }
  // Real genbox turns -r with -i, -o or more than 2 segments into a
  // tessellated mesh (its .OBJ path); we only make the analytic form.
  if ((obj_output || box.inward) && segments == 1) segments = 32;
  if (obj_output || (rounded && segments > 2))
    throw SceneError("tessellated output (-o, or -r with -i or -n > 2) is not supported");

  box.out = commandHeader(av);
  const bool bevelled = box.bevel > 0.0;
  if (bevelled) {  // the six faces, shrunk by the bevel
    box.side(051, 055, 054, 050);
    box.side(064, 066, 062, 060);
    box.side(032, 033, 031, 030);
    box.side(053, 052, 056, 057);
    box.side(065, 061, 063, 067);
    box.side(036, 034, 035, 037);
  }
  if (bevelled && !rounded) {  // flat edges and triangular corners
    box.side(031, 051, 050, 030);
    box.side(060, 062, 032, 030);
    box.side(050, 054, 064, 060);
    box.side(034, 036, 066, 064);
    box.side(037, 057, 056, 036);
    box.side(052, 062, 066, 056);
    box.side(052, 053, 033, 032);
    box.side(057, 067, 063, 053);
    box.side(061, 031, 033, 063);
    box.side(065, 067, 037, 035);
    box.side(055, 051, 061, 065);
    box.side(034, 054, 055, 035);
    box.corner(030, 050, 060);
    box.corner(051, 031, 061);
    box.corner(032, 062, 052);
    box.corner(064, 054, 034);
    box.corner(036, 056, 066);
    box.corner(065, 035, 055);
    box.corner(053, 063, 033);
    box.corner(037, 067, 057);
  }
  if (bevelled && rounded) {  // cylinder edges and sphere corners
    box.edge(070, 071);
    box.edge(070, 074);
    box.edge(070, 072);
    box.edge(073, 071);
    box.edge(073, 072);
    box.edge(073, 077);
    box.edge(075, 071);
    box.edge(075, 074);
    box.edge(075, 077);
    box.edge(076, 072);
    box.edge(076, 074);
    box.edge(076, 077);
    for (int v : {070, 071, 072, 073, 074, 075, 076, 077}) box.ball(v);
  }
  if (!bevelled) {
    box.side(1, 5, 4, 0);
    box.side(4, 6, 2, 0);
    box.side(2, 3, 1, 0);
    box.side(3, 2, 6, 7);
    box.side(5, 1, 3, 7);
    box.side(6, 4, 5, 7);
  }
  return std::move(box.out);
}

}  // namespace parser

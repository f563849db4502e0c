// prism1 and prism2 on analytic cases (test_world.h's brute-force
// intersector): the virtual source a prism's projection makes, the sun
// redirected onto a floor through it, what a view ray sees through one, and
// bad input.
#include "engine/shading/prism.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/shade.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

// bend: a shear along x by A1 of the direction's z part either way through
// the panel, weighted by DzA (the direction to the light a shadow ray is
// after; 0 for other rays); back: a reflection over the panel.
constexpr const char* kPrismCal =
    "bend_coef = .55 + .2 * DzA;\nbend_x = Dx - A1 * abs(Dz);\nback_x = Dx;\nback_z = -Dz;\nhalf = .5;\n";

const std::string kPanel = square("bend", "panel", -50, -50, 50, 50, 1);

TEST(Prism, ProjectionShearsTheSourceAlongTheRedirection) {
  FunctionFiles files;
  files.write("p.cal", kPrismCal);
  const World w("void light l 0 0 3 10 10 10\nl sphere bulb 0 0 4 .2 .1 3 .1\n"
                "void prism1 bend 5 bend_coef bend_x Dy Dz p.cal 0 1 .5\n" + kPanel);
  const auto e = w.engine(files.options());
  const auto& sources = e.lightSources().sources;
  ASSERT_EQ(sources.size(), 2u);
  const LightSource& v = sources[1];
  EXPECT_TRUE(v.flags & kSrcVirtual);
  EXPECT_EQ(v.parent, 0);
  // p' = p + (p.n - offset) h, h = (A1, 0, 0) for rays going down.
  EXPECT_NEAR(v.location_world.x(), .2 + 2 * .5, 1e-9);
  EXPECT_NEAR(v.location_world.y(), .1, 1e-9);
  EXPECT_NEAR(v.location_world.z(), 3, 1e-9);
  // Without relays, no image.
  RenderOptions o = files.options();
  o.virtual_relays = 0;
  EXPECT_EQ(w.engine(o).lightSources().sources.size(), 1u);
}

TEST(Prism, SunRedirectedOntoTheFloorUnderThePanel) {
  FunctionFiles files;
  files.write("p.cal", kPrismCal);
  const double k = .5;
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic floor 0 0 5 .5 .5 .5 0 0\n" +
                "void prism1 bend 5 bend_coef bend_x Dy Dz p.cal 0 1 .5\n" + kPanel +
                square("floor", "ground", -50, -50, 50, 50, 0));
  const auto e = w.engine(files.options());
  // The real sun is behind the panel; its image through it comes from
  // (k, 0, 1), the coefficient with DzA = 1 (the sun straight up).
  const double cosine = 1 / std::sqrt(1 + k * k);
  const double expected = .5 * 1e4 * solidAngle(0.5) / kPi * cosine * .75;
  expectColor(traceOnce(e, ray({0, 0, .5}, {0, 0, -1})), expected, expected, expected, 1e-5);
}

TEST(Prism, ViewRaysGoOnInEachRedirection) {
  FunctionFiles files;
  files.write("p.cal", kPrismCal);
  // A glow above the panel: a view ray going up through prism2 sees it with
  // the first coefficient (.55, DzA = 0) and, reflected back down, the black
  // below with the second.
  const World w("void glow g 0 0 4 2 3 4 0\n" + square("g", "sky", -50, -50, 50, 50, 5, false) +
                "void prism2 bend 9 bend_coef bend_x Dy Dz half back_x Dy back_z p.cal 0 1 .5\n" + kPanel);
  const auto e = w.engine(files.options());
  expectColor(traceOnce(e, ray({0, 0, 0}, {0, 0, 1})), .55 * 2, .55 * 3, .55 * 4, 1e-6);
  const World single("void glow g 0 0 4 2 3 4 0\n" + square("g", "sky", -50, -50, 50, 50, 5, false) +
                     "void prism2 bend 9 half Dx Dy back_z half back_x Dy Dz p.cal 0 1 .5\n" + kPanel);
  // Now the first turns back (black below) and the second goes on: .5.
  expectColor(traceOnce(single.engine(files.options()), ray({0, 0, 0}, {0, 0, 1})), 1, 1.5, 2, 1e-6);
}

TEST(Prism, BadInputNamesTheObject) {
  FunctionFiles files;
  files.write("p.cal", kPrismCal);
  const auto message = [&](const std::string& text) -> std::string {
    try {
      (void)World(text).engine(files.options());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string missing = message("void prism1 p 5 c dx dy dz nofile.cal 0 0\n");
  EXPECT_NE(missing.find("prism1 'p'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nofile.cal"), std::string::npos) << missing;
  const std::string undefined = message("void prism2 q 9 bend_coef bend_x Dy Dz nothing Dx Dy Dz p.cal 0 1 .5\n");
  EXPECT_NE(undefined.find("prism2 'q'"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("nothing"), std::string::npos) << undefined;
  EXPECT_NE(message("void prism2 r 5 a b c d p.cal 0 0\n").find("prism2 'r'"), std::string::npos);
}

}  // namespace
}  // namespace engine

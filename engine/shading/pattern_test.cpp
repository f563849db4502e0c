// Patterns, textures and mixtures on analytic cases: a floor under a
// distant sun, seen straight down, where the diffuse value is known in
// closed form and each pattern scales or bends it by a known amount.
#include "engine/shading/pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/test_world.h"
#include "parser/error.h"
#include "rad/error.h"

namespace engine {
namespace {

using namespace test_world;

const double kOmega = solidAngle(0.5);
// A grey plastic of reflectance .5 under the sun straight above.
const double kDiffuse = .5 * 1e4 * kOmega / kPi;

rad::Color downAt(const RayEngine& e, double x, double y) { return traceOnce(e, ray({x, y, 1}, {0, 0, -1})); }

std::string litFloor(const std::string& material_modifier, const std::string& patterns) {
  return kSun + sunAt({0, 0, 1}) + patterns + material_modifier + " plastic p 0 0 5 .5 .5 .5 0 0\n" +
         square("p", "floor", -10, -10, 10, 10, 0);
}

TEST(Pattern, BrightfuncScalesTheMaterialColour) {
  const FunctionFiles files;
  const World w(litFloor("stripes", "void brightfunc stripes 2 if(Px,1,.25) .\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 1, 0), kDiffuse, kDiffuse, kDiffuse);
  expectColor(downAt(e, -1, 0), .25 * kDiffuse, .25 * kDiffuse, .25 * kDiffuse);
}

TEST(Pattern, ColorfuncSeesPointsThroughItsTransform) {
  const FunctionFiles files;
  // World (5, 3) is (2, 1.5) in the function's coordinates (scaled by 2, then moved by 1 along x).
  const World w(litFloor("c", "void colorfunc c 10 Px Py 1 . -s 2 -t 1 0 0\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 5, 3), 2 * kDiffuse, 1.5 * kDiffuse, kDiffuse);
}

TEST(Pattern, FunctionFileAndRealArguments) {
  const FunctionFiles files;
  files.write("wall.cal", "{ a checker of side A1 }\nchecker = if(sin(PI*Px/A1)*sin(PI*Py/A1), A2, A3);\n");
  const World w(litFloor("chk", "void brightfunc chk 2 checker wall.cal\n0\n3 2 1 .1\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 1, 1), kDiffuse, kDiffuse, kDiffuse);
  expectColor(downAt(e, 3, 1), .1 * kDiffuse, .1 * kDiffuse, .1 * kDiffuse);
  expectColor(downAt(e, -1, -1), kDiffuse, kDiffuse, kDiffuse);
}

TEST(Pattern, ChainsMultiplyAndAPatternMayComeBeforeTheMaterial) {
  const FunctionFiles files;
  // a modifies b modifies the material; c sits between the material and the floor.
  const std::string scene = kSun + sunAt({0, 0, 1}) +
                            "void brightfunc a 2 .5 .\n0\n0\n"
                            "a colorfunc b 4 1 .5 .25 .\n0\n0\n"
                            "b plastic p 0 0 5 .5 .5 .5 0 0\n"
                            "p brightfunc c 2 .8 .\n0\n0\n" +
                            square("c", "floor", -10, -10, 10, 10, 0);
  const World w(scene);
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 0, 0), .4 * kDiffuse, .2 * kDiffuse, .1 * kDiffuse);
}

TEST(Pattern, TexfuncTiltsTheNormal) {
  const FunctionFiles files;
  const World w(litFloor("t", "void texfunc t 4 .5 0 0 .\n0\n0\n"));
  const auto e = w.engine(files.options());
  // The normal (0,0,1)+(.5,0,0), normalised, meets the sun at cos = 1/sqrt(1.25).
  const double v = kDiffuse / std::sqrt(1.25);
  expectColor(downAt(e, 0, 0), v, v, v, 1e-5);
}

TEST(Pattern, MixfuncMixesTwoMaterials) {
  const FunctionFiles files;
  const std::string scene = kSun + sunAt({0, 0, 1}) +
                            "void plastic red 0 0 5 .8 0 0 0 0\n"
                            "void plastic blue 0 0 5 0 0 .4 0 0\n"
                            "void mixfunc m 4 red blue if(Px,1,.25) .\n0\n0\n" +
                            square("m", "floor", -10, -10, 10, 10, 0);
  const World w(scene);
  const auto e = w.engine(files.options());
  const double unit = 1e4 * kOmega / kPi;
  expectColor(downAt(e, 1, 0), .8 * unit, 0, 0);
  expectColor(downAt(e, -1, 0), .25 * .8 * unit, 0, .75 * .4 * unit);
}

TEST(Pattern, MixfuncOfPatternsMixesTheirColours) {
  const FunctionFiles files;
  const World w(litFloor("m", "void brightfunc dark 2 .2 .\n0\n0\n"
                              "void colorfunc warm 4 1 .5 0 .\n0\n0\n"
                              "void mixfunc m 4 dark warm .5 .\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 0, 0), .6 * kDiffuse, .35 * kDiffuse, .1 * kDiffuse);
}

TEST(Pattern, ALightSourcePatternShapesItsEmission) {
  const FunctionFiles files;
  const Vec3 sun = Vec3(1, 0, 1).normalized();
  const std::string scene = "void brightfunc dist 2 Dz*Dz .\n0\n0\n"
                            "dist light sunl 0 0 3 1e4 1e4 1e4\n" +
                            sunAt(sun) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                            square("p", "floor", -10, -10, 10, 10, 0);
  const World w(scene);
  const auto e = w.engine(files.options());
  const double v = kDiffuse * sun.z() * .5;  // the shadow ray's Dz is 1/sqrt(2)
  expectColor(downAt(e, 0, 0), v, v, v);
}

TEST(Pattern, ComponentsOfAMixtureAddUpToItsTotal) {
  const FunctionFiles files;
  const Vec3 sun = Vec3(1, 0, 1).normalized();
  const std::string scene = kSun + sunAt(sun) +
                            "void plastic red 0 0 5 .8 0 0 0 0\n"
                            "void mirror shiny 0 0 3 .5 .5 .5\n"
                            "void glow sky 0 0 4 1 1 1 0\n"
                            "void mixfunc m 4 red shiny .3 .\n0\n0\n" +
                            square("m", "floor", -10, -10, 10, 10, 0) + square("sky", "ceiling", -1, -1, 1, 1, 5, false);
  const World w(scene);
  const auto e = w.engine(files.options());
  Sampler s(0, 0);
  const Components c = e.traceComponents(ray({0, 0, 1}, {0, 0, -1}), s);
  const double unit = 1e4 * kOmega / kPi;
  expectColor(c.radiance[static_cast<std::size_t>(ComponentId::direct)], .3 * .8 * unit * sun.z(), 0, 0);
  expectColor(c.radiance[static_cast<std::size_t>(ComponentId::mirror)], .7 * .5, .7 * .5, .7 * .5);
}

TEST(Pattern, UndefinedNamesAreReportedWhenTheSceneLoads) {
  const FunctionFiles files;
  const World w(litFloor("b", "void brightfunc b 2 nosuch .\n0\n0\n"));
  try {
    (void)w.engine(files.options());
    FAIL() << "no error";
  } catch (const parser::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t.rad:3"), std::string::npos) << what;
    EXPECT_NE(what.find("brightfunc 'b'"), std::string::npos) << what;
    EXPECT_NE(what.find("nosuch"), std::string::npos) << what;
  }
}

TEST(Pattern, MissingFunctionFileNamesTheObject) {
  const FunctionFiles files;
  const World w(litFloor("b", "void brightfunc b 2 x missing.cal\n0\n0\n"));
  try {
    (void)w.engine(files.options());
    FAIL() << "no error";
  } catch (const parser::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("brightfunc 'b'"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot find function file \"missing.cal\""), std::string::npos) << what;
  }
}

TEST(Pattern, ConflictingMaterialsInAChainAreRefused) {
  const FunctionFiles files;
  const std::string scene = "void plastic a 0 0 5 .5 .5 .5 0 0\n"
                            "a plastic b 0 0 5 .5 .5 .5 0 0\n" +
                            square("b", "floor", -10, -10, 10, 10, 0);
  const World w(scene);
  EXPECT_THROW((void)w.engine(files.options()), parser::SceneError);
}

TEST(Pattern, ScenesWithoutPatternsNeedNoLibrary) {
  RenderOptions o;
  o.function_path = "/nonexistent";
  const World w(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                square("p", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine(o);
  expectColor(downAt(e, 0, 0), kDiffuse, kDiffuse, kDiffuse);
}

}  // namespace
}  // namespace engine

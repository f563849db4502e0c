// Function materials (plasfunc, metfunc, transfunc, BRTDfunc) on analytic
// cases: a floor under a distant sun straight above (or below), seen
// straight down (or up), where every part of m_brdf.c's sums is known in
// closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

const double kOmega = solidAngle(0.5);
const double kSunLight = 1e4 * kOmega;  // the sun's radiance times its solid angle

std::string floorOf(const std::string& material, const Vec3& sun = {0, 0, 1}) {
  return kSun + sunAt(sun) + material + square("m", "floor", -10, -10, 10, 10, 0);
}

rad::Color seen(const RayEngine& e, const Vec3& from, const Vec3& dir) { return traceOnce(e, ray(from, dir)); }
rad::Color fromAbove(const RayEngine& e) { return seen(e, {0, 0, 1}, {0, 0, -1}); }
rad::Color fromBelow(const RayEngine& e) { return seen(e, {0, 0, -1}, {0, 0, 1}); }

const rad::Color& part(const Components& c, ComponentId id) { return c.radiance[static_cast<std::size_t>(id)]; }

// The message a scene's loading fails with.
std::string loadError(const World& w, const RenderOptions& o) {
  try {
    (void)w.engine(o);
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FunctionMaterial, PlasfuncAddsItsBrdfTowardsTheSourceToTheDiffuse) {
  const FunctionFiles files;
  files.write("f.cal", "spec(x, y, z) = A5;\n");
  const World w(floorOf("void plasfunc m 2 spec f.cal\n0\n5 .5 .5 .5 .2 3\n"));
  const auto e = w.engine(files.options());
  // rdiff = (1 - rspec) C = .4; the specular part 3 rspec is not coloured.
  const double v = kSunLight * (.4 / kPi + 3 * .2);
  expectColor(fromAbove(e), v, v, v);
}

TEST(FunctionMaterial, MetfuncColoursItsSpecularPart) {
  const FunctionFiles files;
  files.write("f.cal", "spec(x, y, z) = A5;\n");
  const World w(floorOf("void metfunc m 2 spec f.cal\n0\n5 .8 .4 .2 .5 2\n"));
  const auto e = w.engine(files.options());
  const auto v = [](double c) { return kSunLight * c * (.5 / kPi + 2 * .5); };
  expectColor(fromAbove(e), v(.8), v(.4), v(.2), 1e-5);
}

TEST(FunctionMaterial, TheBrdfSeesTheSourceInItsOwnCoordinatesAndItsSolidAngle) {
  const FunctionFiles files;
  // -rx 90 turns the function's y axis up: the sun straight above is y = 1.
  files.write("f.cal", "lobe(x, y, z, w) = (1 + y) * w * 1000;\n");
  const World up(floorOf("void plasfunc m 4 lobe f.cal -rx 90\n0\n4 .5 .5 .5 .2\n"));
  const double v = kSunLight * (.4 / kPi + 2 * kOmega * 1000 * .2);
  expectColor(fromAbove(up.engine(files.options())), v, v, v, 1e-5);
  // And -rx -90 makes it y = -1: a brdf of 0 adds nothing.
  const World down(floorOf("void plasfunc m 4 lobe f.cal -rx -90\n0\n4 .5 .5 .5 .2\n"));
  const double d = kSunLight * .4 / kPi;
  expectColor(fromAbove(down.engine(files.options())), d, d, d, 1e-5);
}

TEST(FunctionMaterial, PerturbedNormalDotProductAndColourAreVariables) {
  const FunctionFiles files;
  files.write("f.cal", "vars(x, y, z) = NxP + 10 * CrP + 100 * CgP + 1000 * CbP + 10000 * RdotP;\n");
  const World w(floorOf("void texfunc t 4 .5 0 0 .\n0\n0\n"
                        "t colorfunc c 4 1 .5 .25 .\n0\n0\n"
                        "c plasfunc m 2 vars f.cal\n0\n4 .8 .8 .8 .5\n"));
  const auto e = w.engine(files.options());
  const double nx = .5 / std::sqrt(1.25), nz = 1 / std::sqrt(1.25);  // the perturbed normal
  const double f = nx + 10 * .8 + 100 * .4 + 1000 * .2 + 10000 * nz;
  // The diffuse part is the colour times the pattern's, (1 - rspec) of it.
  const auto v = [&](double c) { return kSunLight * nz * (.5 * c / kPi + f * .5); };
  expectColor(fromAbove(e), v(.8), v(.4), v(.2), 1e-5);
}

TEST(FunctionMaterial, TransfuncTransmitsFromBehindWithItsColour) {
  const FunctionFiles files;
  files.write("f.cal", "tl(x, y, z) = if(-z, 2, 7);\n");
  const std::string m = "void transfunc m 2 tl f.cal\n0\n6 .5 .5 1 .2 .5 .4\n";
  // trans = .5 (1 - .2) = .4, tspec = .4 .4 = .16: the sun below is seen
  // through tdiff = .24 C and the coloured specular 2 tspec C.
  const World below(floorOf(m, {0, 0, -1}));
  const auto t = [](double c) { return kSunLight * c * (.24 / kPi + 2 * .16); };
  expectColor(fromAbove(below.engine(files.options())), t(.5), t(.5), t(1), 1e-5);
  // The sun above: rdiff = (1 - .4 - .2) C and the uncoloured 7 rspec.
  const World above(floorOf(m));
  const auto r = [](double c) { return kSunLight * (.4 * c / kPi + 7 * .2); };
  expectColor(fromAbove(above.engine(files.options())), r(.5), r(.5), r(1), 1e-5);
}

TEST(FunctionMaterial, ABackIsTurnedTowardsTheRayAndHiddenWithoutBv) {
  const FunctionFiles files;
  // Seen from below, the surface is turned over: Rdot > 0 and Nz = -1.
  files.write("f.cal", "b(x, y, z) = if(Rdot, 1, 0) * -Nz * 2;\n");
  const World w(floorOf("void plasfunc m 2 b f.cal\n0\n4 .5 .5 .5 .2\n", {0, 0, -1}));
  const double v = kSunLight * (.4 / kPi + 2 * .2);
  expectColor(fromBelow(w.engine(files.options())), v, v, v);
  RenderOptions hidden = files.options();
  hidden.back_faces_visible = false;
  expectColor(fromBelow(w.engine(hidden)), 0, 0, 0);
}

TEST(FunctionMaterial, ShadowsOfFunctionMaterials) {
  const FunctionFiles files;
  files.write("f.cal", "b(x, y, z) = 1;\ntt = .5;\n");
  // A plastic floor under an occluder at z = .5, seen from below it.
  const auto shaded = [&](const std::string& occluder) {
    const World w(kSun + sunAt({0, 0, 1}) + occluder + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                  square("p", "floor", -10, -10, 10, 10, 0) + square("o", "cover", -10, -10, 10, 10, .5));
    return seen(w.engine(files.options()), {0, 0, .25}, {0, 0, -1});
  };
  const double lit = kSunLight * .5 / kPi;
  // plasfunc and even transfunc stop shadow rays (m_brdf2 always does).
  expectColor(shaded("void plasfunc o 2 b f.cal\n0\n4 .5 .5 .5 0\n"), 0, 0, 0);
  expectColor(shaded("void transfunc o 2 b f.cal\n0\n6 .5 .5 .5 0 1 1\n"), 0, 0, 0);
  // BRTDfunc lets its transmission through.
  expectColor(shaded("void BRTDfunc o 10 tt tt/2 tt/4 tt tt/2 tt/4 0 0 0 f.cal\n0\n9 0 0 0 0 0 0 0 0 0\n"), .5 * lit,
              .25 * lit, .125 * lit, 1e-5);
}

TEST(FunctionMaterial, BrtdfReflectsWithItsExpressionsAndAddsItsDiffuse) {
  const FunctionFiles files;
  // The reflection straight up sees the sun itself.
  const World w(floorOf("void BRTDfunc m 10 .5 .25 .125 0 0 0 0 0 0 .\n0\n9 .2 .2 .2 .7 .7 .7 0 0 0\n"));
  const auto e = w.engine(files.options());
  const double d = kSunLight * .2 / kPi;  // the front's diffuse reflectance
  expectColor(fromAbove(e), .5e4 + d, .25e4 + d, .125e4 + d, 1e-5);
  // capict: the reflection is glass reflection, the diffuse part direct light.
  Sampler s(0, 0);
  const Components c = e.traceComponents(ray({0, 0, 1}, {0, 0, -1}), s);
  expectColor(part(c, ComponentId::glass_reflection), .5e4, .25e4, .125e4, 1e-5);
  expectColor(part(c, ComponentId::direct), d, d, d, 1e-5);
}

TEST(FunctionMaterial, BrtdfFromBehindTransmitsAndUsesItsBackColours) {
  const FunctionFiles files;
  // Rdot and N keep the surface's own orientation, NzP is turned to the ray.
  files.write("f.cal", "td(x, y, z) = 100 * (NzP + 2) * if(-Rdot, 1, 0) * Nz;\n");
  RenderOptions o = files.options();
  o.ambient_value = {.1f, .1f, .1f};
  const World w(floorOf("void BRTDfunc m 10 0 0 0 if(Rdot,.9,.3) CgP 0 td td 0 f.cal\n0\n"
                        "9 .7 .7 .7 .1 .2 .3 .05 .05 .05\n"));
  const auto e = w.engine(o);
  // Seen from below: the sun through the transmission (.3, 1, 0), through
  // the diffuse transmission .05 and the directional part (100, 100, 0);
  // the ambient on the back's reflectance and on the transmission.
  const double td = kSunLight * .05 / kPi, f = kSunLight * 100;
  expectColor(fromBelow(e), 1e4 * .3 + td + f + .01 + .005, 1e4 + td + f + .02 + .005, td + .03 + .005, 1e-5);
  Sampler s(0, 0);
  const Components c = e.traceComponents(ray({0, 0, -1}, {0, 0, 1}), s);
  expectColor(part(c, ComponentId::glass_transmission), 1e4 * .3, 1e4, 0, 1e-5);
  expectColor(part(c, ComponentId::indirect_diffuse), .015, .025, .035, 1e-5);
}

TEST(FunctionMaterial, BrtdfChannelsNamingOneFunctionShareItsValue) {
  const FunctionFiles files;
  files.write("f.cal", "r(x, y, z) = 1;\ng(x, y, z) = 2;\n");
  const World w(floorOf("void BRTDfunc m 10 0 0 0 0 0 0 g r g f.cal\n0\n9 0 0 0 0 0 0 0 0 0\n"));
  const double v = kSunLight;
  expectColor(fromAbove(w.engine(files.options())), 2 * v, v, 2 * v, 1e-5);
}

TEST(FunctionMaterial, ComputeErrorsDropTheSpecularPart) {
  const FunctionFiles files;
  files.write("f.cal", "div(x, y, z) = 1 / (z - 1);\nroot(x, y, z) = sqrt(-z);\n");
  const double d = kSunLight * .4 / kPi;
  for (const char* f : {"div", "root"}) {
    const World w(floorOf(std::string("void plasfunc m 2 ") + f + " f.cal\n0\n4 .5 .5 .5 .2\n"));
    expectColor(fromAbove(w.engine(files.options())), d, d, d);
  }
}

TEST(FunctionMaterial, AmbientTakesTheSpecularShareAndTransmission) {
  const FunctionFiles files;
  files.write("f.cal", "z(x, y, z) = 0;\n");
  RenderOptions o = files.options();
  o.ambient_value = {.1f, .2f, .4f};
  // No source anywhere: only the -av term, on (1 - trans) C in front and
  // trans C behind, the specular share included.
  const World w("void transfunc m 2 z f.cal\n0\n6 .5 .5 1 .2 .5 .4\n" + square("m", "floor", -10, -10, 10, 10, 0));
  const auto e = w.engine(o);
  expectColor(fromAbove(e), .05, .1, .4, 1e-5);
  Sampler s(0, 0);
  const Components c = e.traceComponents(ray({0, 0, 1}, {0, 0, -1}), s);
  expectColor(part(c, ComponentId::indirect_diffuse), .05, .1, .4, 1e-5);
}

TEST(FunctionMaterial, PlasdataGivesItsBrdfTheDataValueAtItsFunctionsCoordinates) {
  const FunctionFiles files;
  files.write("angles.dat", "1\n0 1 3\n1 2 4\n");  // 1, 2, 4 at 0, .5, 1
  files.write("f.cal", "cz(x, y, z) = z;\nspec(v, x, y, z) = v * A5;\n");
  const std::string m = "void plasdata m 4 spec angles.dat f.cal cz\n0\n5 .5 .5 .5 .2 3\n";
  // The sun straight above: the data's last value, 4.
  const World above(floorOf(m));
  const double v = kSunLight * (.4 / kPi + 4 * 3 * .2);
  expectColor(fromAbove(above.engine(files.options())), v, v, v, 1e-5);
  // At z = .75, interpolated between 2 and 4.
  const World slanted(floorOf(m, {std::sqrt(1 - .75 * .75), 0, .75}));
  const double s = kSunLight * .75 * (.4 / kPi + 3 * 3 * .2);
  expectColor(fromAbove(slanted.engine(files.options())), s, s, s, 1e-5);
}

TEST(FunctionMaterial, MetdataInTwoDimensionsColoursItsSpecularPart) {
  const FunctionFiles files;
  files.write("grid.dat", "2\n0 1 2\n0 1 2\n1 2\n3 4\n");
  // Coordinates (1, .5): between 3 and 4; the brdf is the value alone.
  files.write("f.cal", "cx(x, y, z) = z;\ncy(x, y, z, w) = w * 0 + .5;\ng(v) = v;\n");
  const World w(floorOf("void metdata m 5 g grid.dat f.cal cx cy\n0\n4 .8 .4 .2 .5\n"));
  const auto v = [](double c) { return kSunLight * c * (.5 / kPi + 3.5 * .5); };
  expectColor(fromAbove(w.engine(files.options())), v(.8), v(.4), v(.2), 1e-5);
}

TEST(FunctionMaterial, ProblemsAreReportedWhenTheSceneLoads) {
  const FunctionFiles files;
  files.write("f.cal", "five(a, b, c, d, e) = e;\n");
  const auto error = [&](const std::string& m) { return loadError(World(floorOf(m)), files.options()); };
  const std::string five = error("void plasfunc m 2 five f.cal\n0\n4 .5 .5 .5 .2\n");
  EXPECT_NE(five.find("t.rad:3: plasfunc 'm'"), std::string::npos) << five;
  EXPECT_NE(five.find("'five' takes 5 arguments, not 4"), std::string::npos) << five;
  const std::string none = error("void metfunc m 2 nosuch f.cal\n0\n4 .5 .5 .5 .2\n");
  EXPECT_NE(none.find("undefined function 'nosuch'"), std::string::npos) << none;
  const std::string file = error("void transfunc m 2 f missing.cal\n0\n6 .5 .5 .5 .2 .5 .5\n");
  EXPECT_NE(file.find("cannot find function file \"missing.cal\""), std::string::npos) << file;
  const std::string expr = error("void BRTDfunc m 10 x 0 0 0 0 0 0 0 0 .\n0\n9 0 0 0 0 0 0 0 0 0\n");
  EXPECT_NE(expr.find("BRTDfunc 'm'"), std::string::npos) << expr;
  EXPECT_NE(expr.find("undefined variable 'x'"), std::string::npos) << expr;
  const std::string data = error("void transdata m 4 f nothere.dat f.cal x\n0\n6 .5 .5 .5 .2 .5 .5\n");
  EXPECT_NE(data.find("cannot find data file \"nothere.dat\""), std::string::npos) << data;
  files.write("grid.dat", "2\n0 1 2\n0 1 2\n1 2\n3 4\n");
  const std::string coordinates = error("void plasdata m 4 f grid.dat f.cal x\n0\n4 .5 .5 .5 .2\n");
  EXPECT_NE(coordinates.find("plasdata 'm': bad # arguments"), std::string::npos) << coordinates;
}

TEST(FunctionMaterial, IrradianceSeesThroughTransparentBrtdfOnly) {
  const FunctionFiles files;
  RenderOptions o = files.options();
  o.irradiance = true;
  // A view ray through a transparent BRTDfunc reaches the floor below; an
  // opaque one is itself the Lambertian surface (-i).
  const auto value = [&](const std::string& transmission) {
    const World w(kSun + sunAt({0, 0, 1}) + "void plastic p 0 0 5 .5 .5 .5 0 0\n" +
                  "void BRTDfunc o 10 0 0 0 " + transmission + " 0 0 0 .\n0\n9 0 0 0 0 0 0 0 0 0\n" +
                  square("p", "floor", -10, -10, 10, 10, 0) + square("o", "cover", -1, -1, 1, 1, .5));
    return seen(w.engine(o), {0, 0, 1}, {0, 0, -1});
  };
  const rad::Color through = value(".5 .5 .5"), opaque = value("0 0 0");
  // The floor, in the cover's shadow, which passes half of the sun.
  expectColor(through, .5 * kSunLight, .5 * kSunLight, .5 * kSunLight, 1e-5);
  expectColor(opaque, kSunLight, kSunLight, kSunLight, 1e-5);
}

}  // namespace
}  // namespace engine

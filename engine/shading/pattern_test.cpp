// Patterns, textures and mixtures on analytic cases: a floor under a
// distant sun, seen straight down, where the diffuse value is known in
// closed form and each pattern scales or bends it by a known amount.
#include "engine/shading/pattern.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/shading/test_world.h"
#include "parser/error.h"
#include "rad/error.h"
#include "rad/spectrum.h"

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

TEST(Pattern, BrightdataInterpolatesADataFile) {
  const FunctionFiles files;
  files.write("d.dat", "# values at x = 0, 5, 10\n1\n0 10 3\n1 2 4\n");
  const World w(litFloor("bd", "void brightdata bd 4 noop d.dat . Px\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 5, 0), 2 * kDiffuse, 2 * kDiffuse, 2 * kDiffuse);
  expectColor(downAt(e, 7.5, 0), 3 * kDiffuse, 3 * kDiffuse, 3 * kDiffuse);
}

TEST(Pattern, ColordataTakesOneOrThreeArgumentFunctions) {
  const FunctionFiles files;
  files.write("d.dat", "1\n0 10 3\n1 2 4\n");
  files.write("e.dat", "1\n0 10 3\n.5 .5 .5\n");
  files.write("f.cal", "half(x) = x / 2;\n");
  // red(r,g,b) takes the three values; half takes green's own.
  const World w(litFloor("cd", "void colordata cd 8 red half blue d.dat e.dat d.dat f.cal Px\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 5, 0), 2 * kDiffuse, .25 * kDiffuse, 2 * kDiffuse);
}

TEST(Pattern, TexdataPerturbsLikeTexfunc) {
  const FunctionFiles files;
  files.write("x.dat", "1\n-20 20 2\n.5 .5\n");
  files.write("z.dat", "1\n-20 20 2\n0 0\n");
  files.write("t.cal", "dx(x, y, z) = x;\ndy(x, y, z) = y;\ndz(x, y, z) = z;\n");
  const World w(litFloor("t", "void texdata t 8 dx dy dz x.dat z.dat z.dat t.cal Px\n0\n0\n"));
  const auto e = w.engine(files.options());
  const double v = kDiffuse / std::sqrt(1.25);
  expectColor(downAt(e, 0, 0), v, v, v, 1e-5);
}

// A 2x2 picture: bottom row (.25 grey, white), top row (.5 grey, (.5, .25, 1)),
// as RGBE mantissas that Radiance reads as the middle of their step
// ((m + .5) / 256 times the exponent's power of two).
std::string twoByTwo() {
  std::string s = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 2\n";
  const auto px = [&](int r, int g, int b, int e) { s += {char(r), char(g), char(b), char(e)}; };
  px(128, 128, 128, 128), px(64, 32, 128, 129);   // top: .5 grey, (.5 .25 1)
  px(128, 128, 128, 127), px(128, 128, 128, 129); // bottom: .25 grey, white
  return s;
}

TEST(Pattern, ColorpictReadsAPictureAtUV) {
  const FunctionFiles files;
  files.write("p.hdr", twoByTwo());
  const World w(litFloor("cp", "void colorpict cp 7 red green blue p.hdr . Px Py\n0\n0\n"));
  const auto e = w.engine(files.options());
  const auto decoded = [](int m, int e) { return (m + .5) / 256 * std::ldexp(1.0, e - 128); };
  expectColor(downAt(e, 1, 1), decoded(64, 129) * kDiffuse, decoded(32, 129) * kDiffuse, decoded(128, 129) * kDiffuse);
  const double mid = (decoded(128, 127) + decoded(128, 129)) / 2;  // between the bottom pixels' centres
  expectColor(downAt(e, .5, 0), mid * kDiffuse, mid * kDiffuse, mid * kDiffuse);
}

TEST(Pattern, MixpictAndMixdataChooseMaterials) {
  const FunctionFiles files;
  files.write("p.hdr", twoByTwo());
  files.write("d.dat", "1\n0 1 2\n0 1\n");
  const std::string scene = kSun + sunAt({0, 0, 1}) +
                            "void plastic red 0 0 5 .8 0 0 0 0\n"
                            "void plastic blue 0 0 5 0 0 .4 0 0\n"
                            "void mixpict mp 7 red blue grey p.hdr . Px Py\n0\n0\n"
                            "void mixdata md 6 red blue noop d.dat . Px-2\n0\n0\n" +
                            square("mp", "left", -10, -10, 2, 10, 0) + square("md", "right", 2, -10, 10, 10, 0);
  const World w(scene);
  const auto e = w.engine(files.options());
  const double unit = 1e4 * kOmega / kPi;
  // White in the picture (a little over 1): all red. The bottom left
  // pixel's grey is its value, (128.5 / 256) / 2.
  expectColor(downAt(e, 1, 0), .8 * unit, 0, 0, 1e-5);
  const double g = 128.5 / 512;
  expectColor(downAt(e, 0, 0), g * .8 * unit, 0, (1 - g) * .4 * unit, 1e-5);
  // The data rise from 0 to 1 over x - 2 in 0..1.
  expectColor(downAt(e, 2.5, 0), .5 * .8 * unit, 0, .5 * .4 * unit, 1e-5);
}

TEST(Pattern, TextPatternsFollowTheGlyphs) {
  const FunctionFiles files;
  std::ifstream font(CAPICT_SOURCE_DIR "/rad/testdata/radiance/tiny.fnt");
  files.write("tiny.fnt", std::string(std::istreambuf_iterator<char>(font), {}));
  // One 'I' in the unit cell whose upper left corner is (0, 1): its bar is
  // x in (110, 145)/255.
  const std::string place = "0 1 0  1 0 0  0 -1 0";
  const World w(litFloor("bt", "void brighttext bt 3 tiny.fnt . I\n0\n11 " + place + " 1 .2\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, .5, .5), kDiffuse, kDiffuse, kDiffuse);
  expectColor(downAt(e, .2, .5), .2 * kDiffuse, .2 * kDiffuse, .2 * kDiffuse);

  const std::string scene = kSun + sunAt({0, 0, 1}) +
                            "void plastic red 0 0 5 .8 0 0 0 0\n"
                            "void plastic blue 0 0 5 0 0 .4 0 0\n"
                            "void mixtext mt 5 red blue tiny.fnt . I\n0\n9 " + place + "\n" +
                            "void colortext ct 3 tiny.fnt . I\n0\n15 " + place + " 1 .5 .25 .1 .1 .1\n" +
                            "ct plastic q 0 0 5 .5 .5 .5 0 0\n" +
                            square("mt", "left", -10, -10, 0, 10, 0) + square("q", "right", 0, -10, 10, 10, 0);
  const World w2(scene);
  const auto e2 = w2.engine(files.options());
  const double unit = 1e4 * kOmega / kPi;
  expectColor(downAt(e2, .5, .5), kDiffuse, .5 * kDiffuse, .25 * kDiffuse);
  expectColor(downAt(e2, .9, .5), .1 * kDiffuse, .1 * kDiffuse, .1 * kDiffuse);
  expectColor(downAt(e2, -.5, .5), 0, 0, .4 * unit);
}

// A hyperspectral picture of 4 x 2 pixels and 8 samples (780 to 380 nm),
// each pixel's spectrum flat: the left two columns at mantissa 128 and
// exponent 128 ((128.5 / 256), as Radiance reads it), the right two half as
// bright. `resolution` is its resolution line.
std::string flatSpectra(const std::string& resolution = "-Y 2 +X 4") {
  std::string s = "#?RADIANCE\nNCOMP=8\nWAVELENGTH_SPLITS= 780 588 480 380\nFORMAT=Radiance_spectra\n\n" + resolution + "\n";
  for (int row = 0; row < 2; ++row)
    for (int x = 0; x < 4; ++x) {
      s += std::string(8, char(128));
      s += char(x < 2 ? 128 : 127);
    }
  return s;
}

TEST(Pattern, SpecpictTakesEachPixelsSpectrum) {
  const FunctionFiles files;
  files.write("flat.hsr", flatSpectra());
  // v(value, nm): as is; long(value, nm): only the wavelengths above 580 nm.
  files.write("sp.cal", "v(x, nm) = x;\nlong(x, nm) = if(nm - 580, x, 0);\n");
  const std::string scene = kSun + sunAt({0, 0, 1}) +
                            "void specpict all 5 v flat.hsr sp.cal Px Py\n0\n0\n"
                            "all plastic p 0 0 5 .5 .5 .5 0 0\n"
                            "void specpict red 5 long flat.hsr sp.cal Px-10 Py\n0\n0\n"
                            "red plastic q 0 0 5 .5 .5 .5 0 0\n"
                            // rayinit.cal's noop takes the first of the two values, as genssky has it.
                            "void specpict plain 5 noop flat.hsr . Px-30 Py\n0\n0\n"
                            "plain plastic r 0 0 5 .5 .5 .5 0 0\n" +
                            square("p", "left", -10, -10, 5, 10, 0) + square("q", "right", 5, -10, 20, 10, 0) +
                            square("r", "far", 20, -10, 40, 10, 0);
  const World w(scene);
  const auto e = w.engine(files.options());
  // The picture spans u 0..2 (its width over its height) and v 0..1, its
  // pixel centres at u = 0, 2/3, 4/3, 2.
  const double bright = 128.5 / 256;
  const std::vector<float> ones(8, 1.f);
  const rad::Color white = rad::spectrumToRgb(ones, 780, 380);
  // Relative to the largest component (gamut clipping leaves residues near 0).
  const auto expect_scaled = [&](const rad::Color& got, double f, const rad::Color& rgb) {
    const double scale = f * kDiffuse * std::max({rgb[0], rgb[1], rgb[2]});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], f * rgb[c] * kDiffuse, 1e-5 * scale) << c;
  };
  expect_scaled(downAt(e, .3, .5), bright, white);
  expect_scaled(downAt(e, 1.8, .2), bright / 2, white);
  expect_scaled(downAt(e, 1, .5), .75 * bright, white);  // halfway between the middle pixels
  // Samples run from the longest wavelength: 755, 705, 655 and 605 nm are kept.
  const std::vector<float> long_half = {1, 1, 1, 1, 0, 0, 0, 0};
  const rad::Color reddish = rad::spectrumToRgb(long_half, 780, 380);
  ASSERT_GT(reddish[0], 2 * reddish[2]);
  expect_scaled(downAt(e, 10.3, .5), bright, reddish);
  expect_scaled(downAt(e, 31.8, .2), bright / 2, white);
}

TEST(Pattern, SpecpictRefusesWhatRadianceCannotRead) {
  const FunctionFiles files;
  files.write("flipped.hsr", flatSpectra("+Y 2 +X 4"));
  files.write("sp.cal", "v(x, nm) = x;\n");
  const auto error_of = [&](const std::string& pattern) {
    try {
      const World w(litFloor("s", pattern));
      (void)w.engine(files.options());
    } catch (const parser::SceneError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  std::string what = error_of("void specpict s 5 v flipped.hsr sp.cal Px Py\n0\n0\n");
  EXPECT_NE(what.find("specpict 's'"), std::string::npos) << what;
  EXPECT_NE(what.find("must be in the standard orientation"), std::string::npos) << what;
  what = error_of("void specpict s 5 v nosuch.hsr sp.cal Px Py\n0\n0\n");
  EXPECT_NE(what.find("cannot find hyperspectral picture \"nosuch.hsr\""), std::string::npos) << what;
  what = error_of("void specpict s 4 v flipped.hsr sp.cal Px\n0\n0\n");
  EXPECT_NE(what.find("specpict"), std::string::npos) << what;
}

TEST(Pattern, SpectraBecomeRgbFactors) {
  const FunctionFiles files;
  files.write("flat.cal", "one(nm) = 1;\n");
  // Three samples from the longer wavelength down are taken as RGB.
  const World w(litFloor("sp", "void spectrum sp\n0\n0\n5 700 400 .5 .25 1\n"));
  const auto e = w.engine(files.options());
  const rad::Color rgb = rad::spectrumPrimitiveRgb(std::vector<double>{700, 400, .5, .25, 1});
  expectColor(downAt(e, 0, 0), rgb[0] * kDiffuse, rgb[1] * kDiffuse, rgb[2] * kDiffuse);
  // A flat spectral function over the visible band is (nearly) white.
  const World w2(litFloor("sf", "void specfunc sf 2 one flat.cal\n0\n2 380 780\n"));
  const rad::Color c = downAt(w2.engine(files.options()), 0, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i] / kDiffuse, 1.0, 0.05) << i;
}

TEST(Pattern, AComputeErrorLeavesThePatternOut) {
  const FunctionFiles files;
  // 1/0 warns (and gives 0): rpict drops the pattern rather than use the 0.
  const World w(litFloor("b", "void brightfunc b 2 if(Px,1/(Px-Px),.5) .\n0\n0\n"));
  const auto e = w.engine(files.options());
  expectColor(downAt(e, 1, 0), kDiffuse, kDiffuse, kDiffuse);
  expectColor(downAt(e, -1, 0), .5 * kDiffuse, .5 * kDiffuse, .5 * kDiffuse);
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

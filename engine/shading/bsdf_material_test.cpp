// BSDF and aBSDF materials on analytic cases: a floor under a distant sun
// straight above (or below), seen straight down, with Klems files whose
// every value is the same (all Lambertian, so that m_bsdf.c's sums are
// known in closed form), thickness proxies, and load errors.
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

// A Klems file over the quarter basis: each named distribution has every
// value `v` (1/sr); `count` values (41 x 41 is right).
std::string klemsFile(const std::vector<std::pair<std::string, double>>& blocks, int count = 41 * 41) {
  std::string xml =
      "<?xml version='1.0'?>\n<WindowElement><FileType>BSDF</FileType><Optical><Layer>\n"
      "<DataDefinition><IncidentDataStructure>Columns</IncidentDataStructure></DataDefinition>\n"
      "<WavelengthData><Wavelength>Visible</Wavelength>\n";
  for (const auto& [direction, v] : blocks) {
    xml += "<WavelengthDataBlock><WavelengthDataDirection>" + direction +
           "</WavelengthDataDirection><ColumnAngleBasis>LBNL/Klems Quarter</ColumnAngleBasis>"
           "<RowAngleBasis>LBNL/Klems Quarter</RowAngleBasis><ScatteringData>";
    for (int k = 0; k < count; ++k) xml += std::to_string(v) + (k % 41 == 40 ? "\n" : " ");
    xml += "</ScatteringData></WavelengthDataBlock>\n";
  }
  return xml + "</WavelengthData></Layer></Optical></WindowElement>\n";
}

std::string floorOf(const std::string& material, const Vec3& sun = {0, 0, 1}) {
  return kSun + sunAt(sun) + material + square("m", "floor", -10, -10, 10, 10, 0);
}

rad::Color fromAbove(const RayEngine& e) { return traceOnce(e, ray({0.3, 0.2, 1}, {0, 0, -1})); }

RenderOptions direct(const FunctionFiles& f) {
  RenderOptions o = f.options();
  o.ambient_value = {};  // -av 0: the direct part only
  return o;
}

std::string loadError(const World& w, const RenderOptions& o) {
  try {
    (void)w.engine(o);
  } catch (const parser::SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BsdfMaterial, ALambertianFileReflectsAsPlastic) {
  const FunctionFiles files;
  // Reflection Back is Radiance's front (the +z side, facing the sun).
  files.write("matte.xml", klemsFile({{"Reflection Back", 0.5 / kPi}}));
  const World bsdf(floorOf("void BSDF m 6 0 matte.xml 0 1 0 . 0 0\n"));
  const double expected = kSunLight * 0.5 / kPi;
  // The smallest value, less Radiance's perturbation of a few parts in 10^4,
  // is the Lambertian part.
  expectColor(fromAbove(bsdf.engine(direct(files))), expected, expected, expected, 1e-3);
  // The material's front diffuse colour adds to it.
  const World more(floorOf("void BSDF m 6 0 matte.xml 0 1 0 . 0 3 .1 .2 .3\n"));
  const auto v = [&](double c) { return kSunLight * (0.5 + c) / kPi; };
  expectColor(fromAbove(more.engine(direct(files))), v(.1), v(.2), v(.3), 1e-3);
}

TEST(BsdfMaterial, ALambertianFileTransmitsTheSunFromBelow) {
  const FunctionFiles files;
  files.write("diffuser.xml", klemsFile({{"Transmission Back", 0.4 / kPi}}));
  // The sun below: light through the back reaches the viewer above.
  const World w(floorOf("void BSDF m 6 0 diffuser.xml 0 1 0 . 0 0\n", {0, 0, -1}));
  const double expected = kSunLight * 0.4 / kPi;
  expectColor(fromAbove(w.engine(direct(files))), expected, expected, expected, 1e-3);
  // Its ambient part is indirect diffuse, both sides (-av .1 each way).
  RenderOptions o = direct(files);
  o.ambient_value = {0.1f, 0.1f, 0.1f};
  Sampler s(0, 0);
  const RayEngine e = w.engine(o);
  const Components c = e.traceComponents(ray({0.3, 0.2, 1}, {0, 0, -1}), s);
  expectColor(c.radiance[static_cast<std::size_t>(ComponentId::direct)], expected, expected, expected, 1e-3);
  const double ambient = 0.1 * 0.4;  // the transmitted Lambertian part times -av (nothing reflects)
  expectColor(c.radiance[static_cast<std::size_t>(ComponentId::indirect_diffuse)], ambient, ambient, ambient, 1e-3);
}

TEST(BsdfMaterial, ABsdfOfZeroThicknessStopsShadowRaysAndAProxyPassesThem) {
  const FunctionFiles files;
  files.write("diffuser.xml", klemsFile({{"Transmission Back", 0.4 / kPi}, {"Transmission Front", 0.4 / kPi}}));
  // A matte floor under a BSDF ceiling at z = 2 with the sun above: a zero
  // thickness shades it; a proxy lets the sun through, and the view ray.
  const std::string floor = "void plastic f 0 0 5 .5 .5 .5 0 0\n" + square("f", "floor", -10, -10, 10, 10, 0);
  const auto scene = [&](const std::string& thick) {
    return kSun + sunAt({0, 0, 1}) + "void BSDF m 6 " + thick + " diffuser.xml 0 1 0 . 0 0\n" +
           square("m", "ceiling", -10, -10, 10, 10, 2) + floor;
  };
  const auto below = [&](const World& w) { return traceOnce(w.engine(direct(files)), ray({0.3, 0.2, 1}, {0, 0, -1})); };
  expectColor(below(World(scene("0"))), 0, 0, 0);
  const double lit = kSunLight * 0.5 / kPi;
  expectColor(below(World(scene(".1"))), lit, lit, lit, 1e-5);
  // Seen from above, the proxy is invisible too.
  const rad::Color seen = traceOnce(World(scene(".1")).engine(direct(files)), ray({0.3, 0.2, 3}, {0, 0, -1}));
  expectColor(seen, lit, lit, lit, 1e-5);
}

TEST(BsdfMaterial, AnUpVectorAlongTheNormalIsBlack) {
  const FunctionFiles files;
  files.write("matte.xml", klemsFile({{"Reflection Back", 0.5 / kPi}}));
  const World w(floorOf("void BSDF m 6 0 matte.xml 0 0 1 . 0 0\n"));
  expectColor(fromAbove(w.engine(direct(files))), 0, 0, 0);
}

TEST(BsdfMaterial, TheUpVectorAndThicknessComeFromTheFunctionFile) {
  const FunctionFiles files;
  files.write("matte.xml", klemsFile({{"Reflection Back", 0.5 / kPi}}));
  files.write("up.cal", "t = 0; ux = 0; uy = 1; uz = 0;\n");
  const World w(floorOf("void BSDF m 6 t matte.xml ux uy uz up.cal 0 0\n"));
  const double expected = kSunLight * 0.5 / kPi;
  expectColor(fromAbove(w.engine(direct(files))), expected, expected, expected, 1e-3);
}

TEST(BsdfMaterial, ProblemsAreReportedWhenTheSceneLoads) {
  const FunctionFiles files;
  files.write("plain.txt", "void plastic p 0 0 5 1 1 1 0 0\n");
  files.write("short.xml", klemsFile({{"Reflection Back", 0.1}}, 41 * 41 - 1));
  files.write("half.xml", klemsFile({{"Reflection Back", 0.1}}, 145 * 145));
  const auto error = [&](const std::string& m) {
    try {
      return loadError(World(floorOf(m)), files.options());
    } catch (const parser::SceneError& e) {  // the parser's own argument checks
      return std::string(e.what());
    }
  };
  const std::string text = error("void BSDF m 6 0 plain.txt 0 1 0 . 0 0\n");
  EXPECT_NE(text.find("t.rad:3: BSDF 'm'"), std::string::npos) << text;
  EXPECT_NE(text.find("not a BSDF XML file"), std::string::npos) << text;
  const std::string few = error("void aBSDF m 5 short.xml 0 1 0 . 0 0\n");
  EXPECT_NE(few.find("t.rad:3: aBSDF 'm'"), std::string::npos) << few;
  EXPECT_NE(few.find("ScatteringData has 1680 values; its bases (41 x 41) need 1681"), std::string::npos) << few;
  const std::string many = error("void BSDF m 6 0 half.xml 0 1 0 . 0 0\n");
  EXPECT_NE(many.find("more than the 1681 values"), std::string::npos) << many;
  const std::string missing = error("void BSDF m 6 0 nowhere.xml 0 1 0 . 0 0\n");
  EXPECT_NE(missing.find("t.rad:3: BSDF 'm': cannot find BSDF file \"nowhere.xml\""), std::string::npos) << missing;
  const std::string args = error("void BSDF m 5 0 plain.txt 0 1 0 0 0\n");
  EXPECT_NE(args.find("t.rad:3: BSDF 'm': expected at least 6 string arguments"), std::string::npos) << args;
  const std::string reals = error("void BSDF m 6 0 plain.txt 0 1 0 . 0 2 .1 .1\n");
  EXPECT_NE(reals.find("t.rad:3: BSDF 'm'"), std::string::npos) << reals;
  EXPECT_NE(reals.find("arguments"), std::string::npos) << reals;
}

}  // namespace
}  // namespace engine

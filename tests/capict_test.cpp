// capict's guarantees, end to end through the built programs:
//  - every spacing 1 gives tpict's picture for the same seed, byte for byte;
//  - on a scene with no breakable material it gives apict's picture;
//  - its buffers are valid pictures that sum to the composite (exactly in the
//    float EXR, to RGBE precision in the .hdr files);
//  - the same picture whatever the thread count;
//  - capict_sheet makes its contact sheet from the EXR, and refuses what is
//    not capict's EXR.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "engine/shading/components.h"
#include "rad/component_sheet.h"
#include "rad/error.h"
#include "rad/exr.h"
#include "rad/picture.h"
#include "rad/png.h"

namespace {

namespace fs = std::filesystem;

// The buffers' names (the table's literals, so .data() ends in a NUL).
std::vector<const char*> bufferNames() {
  std::vector<const char*> names;
  for (int b = 0; b < engine::kBufferCount; ++b) names.push_back(engine::bufferName(static_cast<engine::BufferId>(b)).data());
  return names;
}
const std::vector<const char*> kBuffers = bufferNames();

class Capict : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("capict_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // Polished plastic (pure specular), glossy metal, a mirror, glass: every component.
    write("room.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .1 .1 .05 0
void metal steel 0 0 5 .8 .8 .8 .9 .08
void mirror chrome 0 0 3 .9 .9 .9
void glass pane 0 0 3 .9 .9 .9
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
red sphere ball 0 0 4 1.3 2 .6 .5
chrome sphere chromeball 0 0 4 2.8 2.6 .5 .4
pane sphere glassball 0 0 4 2.2 1.4 .4 .3
steel polygon plate 0 0 12 2.5 1.5 .01  3.5 1.5 .01  3.5 2.5 .01  2.5 2.5 .01
)");
    // Only emitters and a mirror: no breakable component anywhere.
    write("lights.rad", R"(void light dim 0 0 3 .5 .4 .3
void light bright 0 0 3 30 30 30
void mirror chrome 0 0 3 .9 .9 .9
!genbox dim room 4 4 3 -i
bright sphere bulb 0 0 4 2 3 2 .3
chrome sphere ball 0 0 4 1.6 2 1 .6
)");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  // Runs a renderer in the scratch folder; returns the picture it wrote.
  rad::Picture render(const std::string& program, const std::string& options,
                      const std::string& scene = "room.rad") {
    const fs::path out = dir_ / ("out_" + std::to_string(count_++) + ".hdr");
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(RENDER_BIN) + "/" +
                            program + "' -vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x 72 -y 56 " +
                            options + " " + scene + " > '" + out.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return rad::readPictureFile(out.string());
  }

  fs::path dir_;
  int count_ = 0;
};

std::vector<rad::Rgbe> bytes(const rad::Picture& p) {
  std::vector<rad::Rgbe> b;
  for (const auto& c : p.pixels) b.push_back(rad::encodeRgbe(c));
  return b;
}

TEST_F(Capict, EverySpacingOneEqualsTpict) {
  const rad::Picture t = render("tpict", "");
  const rad::Picture c = render("capict", "-ps 1 -psa 1 -pss 1 -psg 1 -psr 1");
  ASSERT_EQ(t.pixels.size(), c.pixels.size());
  EXPECT_TRUE(bytes(t) == bytes(c));
}

// Patterns, a texture and mixtures of materials (whose sides fill splits of
// their own at a first hit) keep the guarantee.
TEST_F(Capict, EverySpacingOneEqualsTpictWithPatterns) {
  write("patterned.rad", R"(void colorfunc checker 4 c c c p.cal
0
0
checker plastic floor 0 0 5 .9 .8 .7 .03 .05
void texfunc wavy 4 dx 0 0 p.cal
0
0
wavy metal steel 0 0 5 .8 .8 .9 .9 .06
void plastic wall 0 0 5 .6 .6 .6 0 0
void mirror chrome 0 0 3 .9 .9 .9
void glass pane 0 0 3 .9 .9 .9
void mixfunc mix 4 steel chrome m p.cal
0
0
void mixfunc mix2 4 pane wall m p.cal
0
0
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
floor polygon carpet 0 0 12 0 0 .01  4 0 .01  4 4 .01  0 4 .01
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
mix sphere ball 0 0 4 1.3 2 .6 .5
mix2 sphere ball2 0 0 4 2.7 2.4 .5 .4
)");
  write("p.cal", "c = if(sin(PI*Px*3)*sin(PI*Py*3), .9, .2);\ndx = .2*sin(Pz*30);\nm = .5 + .5*sin(Pz*12);\n");
  const rad::Picture t = render("tpict", "-ab 1 -aa 0 -ad 64", "patterned.rad");
  const rad::Picture c = render("capict", "-ab 1 -aa 0 -ad 64 -ps 1 -psa 1 -pss 1 -psg 1 -psr 1", "patterned.rad");
  ASSERT_EQ(t.pixels.size(), c.pixels.size());
  EXPECT_TRUE(bytes(t) == bytes(c));
}

TEST_F(Capict, NoBreakableMaterialEqualsApict) {
  const rad::Picture a = render("apict", "-ps 6 -pt .1", "lights.rad");
  const rad::Picture c = render("capict", "-ps 6 -pt .1", "lights.rad");
  ASSERT_EQ(a.pixels.size(), c.pixels.size());
  EXPECT_TRUE(bytes(a) == bytes(c));
  // And adaptive sampling did interpolate (the test would be void otherwise).
  const rad::Picture t = render("tpict", "", "lights.rad");
  EXPECT_FALSE(bytes(t) == bytes(c));
}

// A fine checker under perfectly smooth light (-av alone): capict
// interpolates the light, not the patterned radiance, so with -psa 16 the
// checker stays as sharp as tpict's (the light is the same everywhere, so
// the pictures agree to the RGBE rounding of the same values, under 1%),
// where interpolating the radiance would smear every square across 16 pixels.
TEST_F(Capict, FineTextureStaysSharpUnderALargeAmbientSpacing) {
  write("checker.rad", R"(void colorfunc checker 4 c c c c.cal
0
0
void plastic wall 0 0 5 .8 .8 .8 0 0
checker plastic floor 0 0 5 1 1 1 0 0
!genbox wall room 4 4 3 -i
floor polygon carpet 0 0 12 0 0 .01  4 0 .01  4 4 .01  0 4 .01
)");
  write("c.cal", "c = if(sin(PI*(Px+.13)*3)*sin(PI*(Py+.07)*3), .9, .1);\n");
  const std::string options = "-ab 0 -av .5 .5 .5 -vp 2 .3 2.6 -vd 0 .6 -1 ";
  const rad::Picture t = render("tpict", options, "checker.rad");
  const rad::Picture c = render("capict", options + "-psa 16 -pta 1", "checker.rad");
  ASSERT_EQ(t.pixels.size(), c.pixels.size());
  double lo = 1e30, hi = 0, worst = 0;
  for (std::size_t i = 0; i < t.pixels.size(); ++i) {
    const double a = t.pixels[i][1], b = c.pixels[i][1];
    lo = std::min(lo, a), hi = std::max(hi, a);
    worst = std::max(worst, std::abs(a - b) / std::max(a, 1e-6));
  }
  EXPECT_GT(hi / lo, 8.0) << "the checker is not in the picture";
  EXPECT_LT(worst, 0.01);
}

// Function materials split as the README says: their ambient parts are
// indirect diffuse, their parts towards the sources direct, BRTDfunc's
// reflection glass reflection and what is seen through it glass
// transmission. Every spacing 1 still gives tpict's picture, with the
// ambient calculation too (uncached: capict fills an irradiance cache in
// another order), and the breakable buffers hold their share.
// A Klems file over the quarter basis (41 patches): on the matrix diagonal
// (the through and mirror patches) `peak`, elsewhere `haze`, for both sides.
std::string quarterKlems(double t_peak, double t_haze, double r_peak, double r_haze) {
  std::string xml =
      "<WindowElement><Optical><Layer><DataDefinition><IncidentDataStructure>Columns</IncidentDataStructure>"
      "</DataDefinition><WavelengthData><Wavelength>Visible</Wavelength>\n";
  for (const char* d : {"Transmission Front", "Transmission Back", "Reflection Front", "Reflection Back"}) {
    const bool t = d[0] == 'T';
    xml += std::string("<WavelengthDataBlock><WavelengthDataDirection>") + d +
           "</WavelengthDataDirection><ColumnAngleBasis>LBNL/Klems Quarter</ColumnAngleBasis><RowAngleBasis>"
           "LBNL/Klems Quarter</RowAngleBasis><ScatteringData>\n";
    for (int o = 0; o < 41; ++o)
      for (int i = 0; i < 41; ++i)
        xml += std::to_string(o == i ? (t ? t_peak : r_peak) : (t ? t_haze : r_haze)) + (i == 40 ? "\n" : " ");
    xml += "</ScatteringData></WavelengthDataBlock>\n";
  }
  return xml + "</WavelengthData></Layer></Optical></WindowElement>\n";
}

// BSDF and aBSDF (issue 16): their sampled reflection is indirect_glossy and
// their ambient part indirect_diffuse, breakable; with every spacing 1
// capict equals tpict.
TEST_F(Capict, BsdfMaterialsEverySpacingOneEqualsTpict) {
  write("pane.xml", quarterKlems(3.0, 0.01, 0.8, 0.0));
  write("diffuser.xml", quarterKlems(0.6, 0.1, 0.05, 0.08));
  write("bsdf.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .1 .1 0 0
void light panel 0 0 3 20 20 20
void BSDF pane 6 0 pane.xml 0 0 1 . 0 3 .02 .02 .02
void aBSDF apane 5 pane.xml 0 0 1 . 0 0
void BSDF diffuser 6 0 diffuser.xml 0 0 1 . 0 9 .01 .01 .01 .02 .02 .02 .01 .01 .01
void BSDF proxy 6 .05 diffuser.xml 0 0 1 . 0 0
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
red sphere ball 0 0 4 1.2 2.2 .4 .4
pane polygon window 0 0 12 .3 3.2 .2  1.5 3.2 .2  1.5 3.2 1.8  .3 3.2 1.8
apane polygon awindow 0 0 12 1.6 3.2 .2  2.4 3.2 .2  2.4 3.2 1.8  1.6 3.2 1.8
diffuser polygon panel2 0 0 12 2.5 3.2 .2  3.7 3.2 .2  3.7 3.2 1.8  2.5 3.2 1.8
proxy polygon veil 0 0 12 .5 1.2 .1  1.5 1.2 .1  1.5 1.2 1.2  .5 1.2 1.2
)");
  for (const std::string& ambient :
       {std::string("-ab 0 -av .05 .05 .05 -st .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0 -st .05 -ss 2")}) {
    const rad::Picture t = render("tpict", ambient, "bsdf.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe bsdf.exr", "bsdf.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    for (const char* buffer : {"indirect_diffuse", "indirect_glossy"}) {
      double sum = 0;
      for (const auto& p : rad::readExrFile((dir_ / "bsdf.exr").string(), buffer).pixels) sum += p[1];
      EXPECT_GT(sum, 0.0) << buffer << " " << ambient;
    }
  }
}

// Tensor-tree BSDFs (TensorTree3 and TensorTree4, tests/data/tensor) split
// as Klems ones: sampled reflection indirect_glossy, the ambient part
// indirect_diffuse; every spacing 1 still gives tpict's picture.
TEST_F(Capict, TensorTreeBsdfEverySpacingOneEqualsTpict) {
  const fs::path data = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "tensor";
  for (const char* f : {"frosted_tt3.xml", "aniso_tt4.xml", "lambert_tt3.xml"})
    fs::copy_file(data / f, dir_ / f, fs::copy_options::overwrite_existing);
  write("trees.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .1 .1 0 0
void light panel 0 0 3 20 20 20
void BSDF frosted 6 0 frosted_tt3.xml 0 0 1 . 0 3 .02 .02 .02
void BSDF lenticular 6 0 aniso_tt4.xml 0 0 1 . 0 0
void BSDF matte 6 0 lambert_tt3.xml 0 0 1 . 0 0
void BSDF proxy 6 .05 aniso_tt4.xml 0 0 1 . 0 0
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
red sphere ball 0 0 4 1.2 2.2 .4 .4
frosted polygon window 0 0 12 .3 3.2 .2  1.5 3.2 .2  1.5 3.2 1.8  .3 3.2 1.8
lenticular polygon panel2 0 0 12 2.5 3.2 .2  3.7 3.2 .2  3.7 3.2 1.8  2.5 3.2 1.8
matte polygon board 0 0 12 1.6 3.2 .2  2.4 3.2 .2  2.4 3.2 1.8  1.6 3.2 1.8
proxy polygon veil 0 0 12 .5 1.2 .1  1.5 1.2 .1  1.5 1.2 1.2  .5 1.2 1.2
)");
  for (const std::string& ambient :
       {std::string("-ab 0 -av .05 .05 .05 -st .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0 -st .05 -ss 2")}) {
    const rad::Picture t = render("tpict", ambient, "trees.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe trees.exr", "trees.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    for (const char* buffer : {"indirect_diffuse", "indirect_glossy"}) {
      double sum = 0;
      for (const auto& p : rad::readExrFile((dir_ / "trees.exr").string(), buffer).pixels) sum += p[1];
      EXPECT_GT(sum, 0.0) << buffer << " " << ambient;
    }
  }
}

// antimatter: a wall with holes (one showing its reveals as the wall), a
// ball cut open and its cut face, a cut of the cut, and the eye inside an
// antimatter sphere (capict resumes each first hit with the ray's clipping
// state, and at the cut face itself).
TEST_F(Capict, AntimatterEverySpacingOneEqualsTpict) {
  write("am.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .2 .1 .04 .05
void glass pane 0 0 3 .8 .8 .8
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
wall polygon screen 0 0 12 .5 2.8 0  3.5 2.8 0  3.5 2.8 2.5  .5 2.8 2.5
void antimatter hole 2 void wall 0 0
!genbox hole h1 .6 .3 .8 | xform -t .7 2.65 .7
void antimatter reveal 1 wall 0 0
!genbox reveal h2 .6 .3 .8 | xform -t 2.6 2.65 .7
red sphere ball 0 0 4 2 2 .5 .45
pane sphere bubble 0 0 4 1.2 1.6 .4 .3
void antimatter cut 2 red pane 0 0
!genbox cut c .5 .5 .5 | xform -t 2 1.5 .5
void antimatter keep 1 cut 0 0
keep sphere k 0 0 4 2.2 1.7 .8 .15
void antimatter around 1 wall 0 0
around sphere eye 0 0 4 2 .2 1.5 .3
)");
  for (const std::string& ambient : {std::string("-ab 0 -av .05 .05 .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0")}) {
    const rad::Picture t = render("tpict", ambient, "am.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1", "am.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
  }
}

// prism1 and prism2: the lamp's light redirected through panels as virtual
// sources, and what view rays see through them (all in `direct`).
TEST_F(Capict, PrismsEverySpacingOneEqualsTpict) {
  write("pr.cal", R"(bend_coef = .55 + .2 * DzA;
bend_x = Dx - A1 * abs(Dz);
back_y = Dy + A2 * Dz;
back_z = -Dz;
)");
  write("pr.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic red 0 0 5 .7 .2 .1 .04 .05
void light panel 0 0 3 20 20 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
red sphere ball 0 0 4 2.8 2.6 .4 .4
void prism1 shelf 5 bend_coef bend_x Dy Dz pr.cal 0 1 .6
shelf polygon p1 0 0 12 .8 1.2 1.8  2 1.2 1.8  2 2.4 1.8  .8 2.4 1.8
void prism2 split 11 bend_coef bend_x Dy Dz .3 Dx back_y back_z pr.cal -rz 15 0 2 -.4 .2
split polygon p2 0 0 12 2.2 1.6 1.2  3.4 1.6 1.2  3.4 3 1.2  2.2 3 1.2
)");
  for (const std::string& ambient : {std::string("-ab 0 -av .05 .05 .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0")}) {
    const rad::Picture t = render("tpict", ambient, "pr.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1", "pr.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
  }
}

TEST_F(Capict, FunctionMaterialsEverySpacingOneEqualsTpict) {
  write("fm.cal", R"(lobe(x, y, z) = A5 * max(0, x*(Dx + 2*RdotP*NxP) + y*(Dy + 2*RdotP*NyP) + z*(Dz + 2*RdotP*NzP)) ^ A6;
through(x, y, z, w) = if(x*NxP + y*NyP + z*NzP, lobe(x, y, z), A7 * max(0, x*Dx + y*Dy + z*Dz) ^ 8);
coat_r = .08 + .5 * (1 - RdotP) ^ 5;
coat_t = .6 * RdotP * CgP;
glow(x, y, z) = .3 * abs(x*NxP + y*NyP + z*NzP);
up(x, y, z) = z;
scaled(v) = A5 * v;
)");
  write("fm.dat", "1\n-1 1 3\n0 .5 2\n");
  write("fm.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void light panel 0 0 3 20 20 20
void plasfunc pf 2 lobe fm.cal 0 6 .7 .3 .2 .1 3 20
void metfunc mf 4 lobe fm.cal -rz 30 0 6 .8 .7 .5 .6 5 10
void plasdata pd 4 scaled fm.dat fm.cal up 0 5 .3 .6 .4 .2 2
void transfunc tf 2 through fm.cal 0 7 .6 .8 .6 .05 .6 .5 1
void colorfunc tint 4 1 .8 .9 .
0
0
tint BRTDfunc coat 10 coat_r coat_r coat_r coat_t coat_t coat_t glow glow 0 fm.cal 0
9 .05 .05 .05 .1 .1 .1 .04 .04 .04
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
pf sphere ball 0 0 4 1.3 2 .6 .5
mf sphere metball 0 0 4 2.8 2.6 .5 .4
tf polygon veil 0 0 12 .3 3 .1  1.3 3 .1  1.3 3 1.5  .3 3 1.5
coat polygon pane 0 0 12 2.2 1.2 .1  3.4 1.2 .1  3.4 1.2 1.4  2.2 1.2 1.4
pd sphere databall 0 0 4 3.3 2.2 1.2 .3
)");
  for (const std::string& ambient : {std::string("-ab 0 -av .05 .05 .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0")}) {
    const rad::Picture t = render("tpict", ambient, "fm.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe fm.exr", "fm.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    for (const char* buffer : {"indirect_diffuse", "glass_reflection"}) {
      double sum = 0;
      for (const auto& p : rad::readExrFile((dir_ / "fm.exr").string(), buffer).pixels) sum += p[1];
      EXPECT_GT(sum, 0.0) << buffer << " " << ambient;
    }
  }
}

// The anisotropic materials split as their isotropic relatives: their
// ambient parts indirect diffuse, their rough specular rays (reflected and,
// for trans2, transmitted; ashik2's) indirect glossy, their parts towards
// the sources direct; WGMDfunc's mirror and straight-through rays indirect
// specular. Every spacing 1 still gives tpict's picture, with the ambient
// calculation too, and the breakable buffers hold their share.
TEST_F(Capict, AnisotropicMaterialsEverySpacingOneEqualsTpict) {
  write("an.cal", "circ_x = -Py; circ_y = Px; circ_z = 0;\nwob_x = .05*sin(9*Pz); wob_y = 0; wob_z = 0;\n");
  write("an.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void light panel 0 0 3 20 20 20
void metal2 brushed 4 1 0 0 . 0 6 .8 .7 .6 .9 .03 .25
void plastic2 circles 10 circ_x circ_y circ_z an.cal -rz 20 -t 2 2 0 0 6 .5 .3 .2 .2 .05 .2
void texfunc wobble 4 wob_x wob_y wob_z an.cal 0 0
wobble trans2 veil 6 0 0 1 . -rx 30 0 8 .6 .8 .6 .04 .1 .3 .6 .5
void ashik2 satin 8 circ_x circ_y circ_z an.cal -t 2.8 2.6 0 0 8 .2 .2 .3 .4 .4 .3 300 30
void colorfunc blue 4 .5 .7 1 . 0 0
void WGMDfunc wg 13 inherit .3 .04 .2 blue .3 0 0 void 1 0 0 . 0 9 .2 .2 .2 .1 .1 .1 0 0 0
void WGMDfunc chrome 13 void .5 0 0 void 0 0 0 void 0 0 1 . 0 9 .1 .1 .1 0 0 0 0 0 0
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
brushed polygon plate 0 0 12 .5 .5 .01  2 .5 .01  2 2 .01  .5 2 .01
circles ring disc 0 0 8 2 2 .02  0 0 1  0 .8
veil polygon screen 0 0 12 .3 3 .1  1.3 3 .1  1.3 3 1.5  .3 3 1.5
satin sphere ball 0 0 4 2.8 2.6 .5 .4
wg polygon pane 0 0 12 2.2 1.2 .1  3.4 1.2 .1  3.4 1.2 1.4  2.2 1.2 1.4
chrome sphere cball 0 0 4 1 1.2 .4 .3
)");
  for (const std::string& ambient : {std::string("-ab 0 -av .05 .05 .05"), std::string("-ab 1 -aa 0 -ad 32 -as 0")}) {
    const rad::Picture t = render("tpict", ambient, "an.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe an.exr", "an.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    for (const char* buffer : {"indirect_diffuse", "indirect_glossy", "indirect_specular"}) {
      double sum = 0;
      for (const auto& p : rad::readExrFile((dir_ / "an.exr").string(), buffer).pixels) sum += p[1];
      EXPECT_GT(sum, 0.0) << buffer << " " << ambient;
    }
  }
}

// Mist and the global medium (issue 16): the extinction and in-scattering
// along a view ray before its first hit go with the direct pass (they have
// no material coefficient to factor out), the extinction also scales every
// breakable component's coefficient. Every spacing 1 still gives tpict's
// picture, with the eye inside a mist that names its sources (the view rays
// learn it at the mist's boundary), a mist volume seen from outside, a
// mirror and a plastic ball inside them, and the ambient calculation
// (uncached).
TEST_F(Capict, MistEverySpacingOneEqualsTpict) {
  write("mist.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void plastic shiny 0 0 5 .7 .2 .1 .05 .02
void mirror glassy 0 0 3 .8 .8 .8
void spotlight warm 0 0 7 60 50 30 40 0 0 -1
void light bulb_light 0 0 3 30 30 30
!genbox wall room 4 4 3 -i
warm ring spot 0 0 8 1.2 2.6 2.95 0 0 -1 0 .08
bulb_light sphere bulb 0 0 4 3 1.5 2 .08
shiny sphere ball 0 0 4 2.6 2.8 .4 .4
glassy polygon mirror_pane 0 0 12 .2 3.9 .2  3.8 3.9 .2  3.8 3.9 2  .2 3.9 2
void mist fog 1 spot 0 7 .12 .12 .12 .8 .8 .8 .2
!genbox fog fogbox 3.98 3.98 2.98 | xform -t .01 .01 .01
void mist ball_fog 1 bulb 0 6 .5 .35 .2 .9 .9 .9
ball_fog sphere fog_ball 0 0 4 2.8 1.6 1.6 .7
)");
  for (const std::string& options : {std::string("-ab 0 -av .05 .05 .05 -ms .2"),
                                     std::string("-ab 1 -aa 0 -ad 16 -as 0 -me .02 .02 .02 -ma .5 .5 .5")}) {
    const rad::Picture t = render("tpict", options, "mist.rad");
    const rad::Picture c = render("capict", options + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1", "mist.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << options;
  }
}

// dielectric and interface split as glass: their reflection is the
// breakable glass_reflection, what is seen through them glass_transmission
// in the direct pass. A glass of water (dielectric glass, interface between
// glass and water, a textured and tinted water surface), a prism reflecting
// totally and a Hartmann crystal: every spacing 1 still gives tpict's
// picture, with the ambient calculation too (uncached), and the
// reflections are in their buffer.
TEST_F(Capict, DielectricsEverySpacingOneEqualsTpict) {
  write("d.cal", "wave_x = .05*sin(Px*40);\nwave_y = .05*cos(Py*40);\nwave_z = 0;\ntint_g = .6 + .4*sin(Px*20)^2;\n");
  write("d.rad", R"(void plastic wall 0 0 5 .6 .6 .6 0 0
void light panel 0 0 3 20 20 20
void dielectric glass 0 0 5 .85 .9 .88 1.5 0
void interface glasswater 0 0 8 .85 .9 .88 1.5 .6 .8 .9 1.33
void texfunc ripples 4 wave_x wave_y wave_z d.cal
0
0
ripples colorfunc tint 4 1 tint_g 1 d.cal
0
0
tint dielectric water 0 0 5 .6 .8 .9 1.33 0
void dielectric crystal 0 0 5 .6 .8 .95 1.5 20
!genbox wall room 4 4 3 -i
panel polygon lamp 0 0 12 1.5 1.5 2.99  1.5 2.5 2.99  2.5 2.5 2.99  2.5 1.5 2.99
glass cylinder outer 0 0 7 2 2 .01 2 2 1 .4
glass ring bottom 0 0 8 2 2 .01 0 0 -1 0 .4
glass ring rim 0 0 8 2 2 1 0 0 1 .36 .4
glass tube inner 0 0 7 2 2 .7 2 2 1 .36
glasswater tube wet 0 0 7 2 2 .06 2 2 .7 .36
glasswater ring wetbottom 0 0 8 2 2 .06 0 0 1 0 .36
water ring surface 0 0 8 2 2 .7 0 0 1 0 .36
crystal sphere ball 0 0 4 1 2.4 .5 .4
!genprism crystal prism 3 0 0 .3 .3 .6 0 -l 0 0 .7 | xform -rx 90 -t 2.8 2.2 0
)");
  for (const std::string& ambient : {std::string("-ab 0 -av .05 .05 .05"), std::string("-ab 1 -aa 0 -ad 16 -as 0")}) {
    const rad::Picture t = render("tpict", ambient, "d.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe d.exr", "d.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    double sum = 0;
    for (const auto& p : rad::readExrFile((dir_ / "d.exr").string(), "glass_reflection").pixels) sum += p[1];
    EXPECT_GT(sum, 0.0) << ambient;
  }
}

// Every material issue 16 added, together in one scene
// (tests/data/all_materials/all.rad: dielectric, interface, plastic2,
// metal2, trans2, ashik2, WGMDfunc, antimatter, prism1, prism2, mist, BSDF
// and aBSDF): each splits as the README's component table says, and where
// they meet (a spotlight in mist seen beside a glass of water, prisms
// redirecting the lamp onto anisotropic surfaces, a BSDF window reflecting
// them) every spacing 1 still gives tpict's picture byte for byte, direct
// only and with the ambient calculation (uncached), and every breakable
// buffer holds its share.
TEST_F(Capict, AllNewMaterialsTogetherEverySpacingOneEqualsTpict) {
  const fs::path data = fs::path(CAPICT_SOURCE_DIR) / "tests" / "data" / "all_materials";
  for (const char* file : {"all.rad", "all.cal", "quarter_rows.xml"}) fs::copy_file(data / file, dir_ / file);
  for (const std::string& ambient :
       {std::string("-ab 0 -av .05 .05 .05 -st .05"), std::string("-ab 1 -aa 0 -ad 16 -as 0 -st .05")}) {
    const rad::Picture t = render("tpict", ambient, "all.rad");
    const rad::Picture c = render("capict", ambient + " -ps 1 -psa 1 -pss 1 -psg 1 -psr 1 -oe all.exr", "all.rad");
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    EXPECT_TRUE(bytes(t) == bytes(c)) << ambient;
    for (const char* buffer : {"indirect_diffuse", "indirect_specular", "indirect_glossy", "glass_reflection"}) {
      double sum = 0;
      for (const auto& p : rad::readExrFile((dir_ / "all.exr").string(), buffer).pixels) sum += p[1];
      EXPECT_GT(sum, 0.0) << buffer << " " << ambient;
    }
  }
}

// Narrow white plastic strips, 2-3 cells wide, between the corners of the
// indirect pass (spacing 8), against nothing, in front of a mirror (which has
// no breakable component) and in front of glass (which has only its
// reflection): the strips' corners lack their indirect light, and a test
// that looked at corners only filled them with 0. Each strip must keep its
// light: capict's mean over the strips within 1% of tpict's.
TEST_F(Capict, ThinObjectsBetweenCornersKeepTheirComponents) {
  const std::string strips = R"(void plastic white 0 0 5 .8 .8 .8 0 0
void light sunlight 0 0 3 3 3 3
sunlight source sun 0 0 4 .3 -1 .8 5
!genbox white v1 .11 .01 2 | xform -t 1.03 3 .5
!genbox white v2 .135 .01 2 | xform -t 1.47 3 .5
!genbox white v3 .16 .01 2 | xform -t 2.21 3 .5
!genbox white v4 .12 .01 2 | xform -t 2.83 3 .5
!genbox white h1 2.6 .01 .1 | xform -t .7 3 1.02
!genbox white h2 2.6 .01 .13 | xform -t .7 3 .51
)";
  write("strips.rad", strips);
  // The mirror and the glass reflect a wall behind the camera (low enough
  // to leave the strips in the sun).
  const std::string wall = "white polygon wall 0 0 12 -2 -1 -1  -2 -1 2.5  6 -1 2.5  6 -1 -1\n";
  write("mirror.rad", strips + wall + "void mirror chrome 0 0 3 .9 .9 .9\n"
                                      "chrome polygon back 0 0 12 -2 4 -1  6 4 -1  6 4 4  -2 4 4\n");
  write("glass.rad", strips + wall + "void glass pane 0 0 3 .9 .9 .9\n"
                                     "pane polygon back 0 0 12 -2 4 -1  6 4 -1  6 4 4  -2 4 4\n");
  const std::string options = "-ab 0 -av 1 1 1 ";
  const rad::Picture none = render("tpict", options, "strips.rad");
  for (const char* scene : {"strips.rad", "mirror.rad", "glass.rad"}) {
    const rad::Picture t = render("tpict", options, scene);
    const rad::Picture c = render("capict", options, scene);
    ASSERT_EQ(t.pixels.size(), c.pixels.size());
    // The strips' cells: where tpict sees them against nothing (what lies
    // behind them is the same in every scene, so the cells are too).
    double tsum = 0, csum = 0;
    size_t cells = 0;
    for (size_t i = 0; i < t.pixels.size(); ++i) {
      if (rad::brightness(none.pixels[i]) <= 0.f) continue;
      tsum += rad::brightness(t.pixels[i]);
      csum += rad::brightness(c.pixels[i]);
      ++cells;
    }
    ASSERT_GT(cells, 300u) << scene;
    ASSERT_LT(cells, t.pixels.size() / 4) << scene;
    EXPECT_NEAR(csum / tsum, 1.0, 0.01) << scene << ": capict " << csum / cells << ", tpict " << tsum / cells;
  }
}

TEST_F(Capict, BuffersSumToTheComposite) {
  const rad::Picture c = render("capict", "-oc parts -oe all.exr -om map");
  // The EXR holds floats: its composite is the sum of its layers exactly.
  const rad::ExrImage composite = rad::readExrFile((dir_ / "all.exr").string());
  std::vector<rad::ExrImage> layers;
  for (const char* b : kBuffers) layers.push_back(rad::readExrFile((dir_ / "all.exr").string(), b));
  double energy = 0;
  for (size_t i = 0; i < composite.pixels.size(); ++i) {
    rad::Color sum;
    for (const auto& l : layers) sum += l.pixels[i];
    ASSERT_EQ(sum, composite.pixels[i]) << i;
    energy += sum[1];
  }
  EXPECT_GT(energy, 0.0);
  // The .hdr buffers are pictures in their own right, and sum to the output
  // within RGBE precision (each is rounded separately).
  std::vector<rad::Picture> parts;
  for (const char* b : kBuffers) parts.push_back(rad::readPictureFile((dir_ / ("parts_" + std::string(b) + ".hdr")).string()));
  // RGBE keeps 8 bits of mantissa for the largest channel of each pixel, so
  // each picture may be off by one step of its own largest channel.
  auto step = [](const rad::Color& p) { return std::max({p[0], p[1], p[2]}) / 128.f; };
  for (size_t i = 0; i < c.pixels.size(); ++i) {
    rad::Color sum;
    float tolerance = step(c.pixels[i]);
    for (const auto& p : parts) {
      sum += p.pixels[i];
      tolerance += step(p.pixels[i]);
    }
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(sum[k], c.pixels[i][k], tolerance + 1e-6) << i;
  }
  // Every component is present in this scene, and the sample maps say which
  // cells were traced: some, not all, for the adaptive buffers.
  for (const char* b : kBuffers) {
    const rad::Picture m = rad::readPictureFile((dir_ / ("map_" + std::string(b) + "_samples.hdr")).string());
    size_t traced = 0;
    for (const auto& p : m.pixels) traced += p[0] > 0.5f;
    EXPECT_GT(traced, 0u) << b;
    EXPECT_LT(traced, m.pixels.size()) << b;
  }
  double glass = 0;
  for (const auto& p : parts[4].pixels) glass += p[1];
  EXPECT_GT(glass, 0.0) << "glass reflection buffer is empty";
}

TEST_F(Capict, SameWhateverTheThreadCount) {
  const rad::Picture one = render("capict", "-n 1");
  const rad::Picture two = render("capict", "-n 2");
  EXPECT_TRUE(bytes(one) == bytes(two));
}

double meanBrightness(const rad::Picture& p) {
  double sum = 0;
  for (const auto& c : p.pixels) sum += rad::brightness(c);
  return sum / static_cast<double>(p.pixels.size());
}

TEST_F(Capict, NoiseAwareTestsSpareMonteCarloNoise) {
  // -aa 0: the indirect light is Monte Carlo noise from cell to cell, which
  // -pn 3 lets the indirect pass interpolate; with no such noise (-ab 0)
  // -pn changes nothing.
  const std::string mc = "-aa 0 -ab 1 -ad 64 -as 0 ";
  const rad::Picture plain = render("capict", mc + "-om plain");
  const rad::Picture aware = render("capict", mc + "-pn 3 -om aware");
  auto traced = [&](const std::string& prefix, const char* buffer) {
    const rad::Picture map = rad::readPictureFile((dir_ / (prefix + "_" + buffer + "_samples.hdr")).string());
    size_t n = 0;
    for (const auto& c : map.pixels) n += c[0] > 0.5f;
    return n;
  };
  const size_t plain_cells = traced("plain", "indirect_diffuse"), aware_cells = traced("aware", "indirect_diffuse");
  EXPECT_LT(aware_cells, plain_cells * 7 / 10) << plain_cells << " vs " << aware_cells;
  EXPECT_LE(traced("aware", "direct"), traced("plain", "direct"));  // the glass ball shows noise too
  EXPECT_NEAR(meanBrightness(aware) / meanBrightness(plain), 1.0, 0.03);
  // Deterministic still.
  EXPECT_TRUE(bytes(render("capict", mc + "-pn 3 -n 1")) == bytes(render("capict", mc + "-pn 3 -n 2")));
  EXPECT_TRUE(bytes(render("capict", "-ab 0 -pn 3")) == bytes(render("capict", "-ab 0")));
}

TEST_F(Capict, ReportsEachPassWithT) {
  // -t: a line per pass, whose traced-cell counts are the sample maps'.
  const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(RENDER_BIN) +
                          "/capict' -vp 2 .2 1.5 -vd 0 1 -.1 -vh 70 -vv 55 -x 72 -y 56 -t 100 -om rep room.rad"
                          " > out.hdr 2> report";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir_ / "report");
  const std::string report((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(report.find("capict: pass 0 (every cell's coefficients): "), std::string::npos) << report;
  for (const char* buffer : kBuffers) {
    const rad::Picture map = rad::readPictureFile((dir_ / (std::string("rep_") + buffer + "_samples.hdr")).string());
    size_t traced = 0;
    for (const auto& c : map.pixels) traced += c[0] > 0.5f;
    const std::string line = std::string("capict: ") + buffer + " pass: " + std::to_string(traced) + " cells traced (";
    EXPECT_NE(report.find(line), std::string::npos) << line << "\n" << report;
  }
}

TEST_F(Capict, BadOptionsAreRefused) {
  const std::string base = "cd '" + dir_.string() + "' && '" + std::string(RENDER_BIN) + "/capict' ";
  EXPECT_NE(std::system((base + "-psa 0 room.rad > o1 2> e1").c_str()), 0);
  EXPECT_NE(std::system((base + "-pta x room.rad > o2 2> e2").c_str()), 0);
  EXPECT_NE(std::system((base + "-pn -1 room.rad > o3 2> e3").c_str()), 0);
  EXPECT_EQ(fs::file_size(dir_ / "o3"), 0u);
  EXPECT_EQ(fs::file_size(dir_ / "o1"), 0u);
  EXPECT_EQ(fs::file_size(dir_ / "o2"), 0u);
  std::ifstream e2(dir_ / "e2");
  std::string msg((std::istreambuf_iterator<char>(e2)), {});
  EXPECT_NE(msg.find("command line error at '-pta'"), std::string::npos) << msg;
}

// --help and -defaults list what the component table says: each breakable
// component's spacing and threshold options with their defaults, the
// component outputs, and the buffers' names.
TEST_F(Capict, HelpAndDefaultsFollowTheComponentTable) {
  const std::string base = "cd '" + dir_.string() + "' && '" + std::string(RENDER_BIN) + "/capict' ";
  ASSERT_EQ(std::system((base + "-defaults > defaults").c_str()), 0);
  ASSERT_EQ(std::system((base + "--help > help").c_str()), 0);
  const auto slurp = [&](const char* name) {
    std::ifstream in(dir_ / name);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string defaults = "\n" + slurp("defaults"), help = slurp("help");
  for (const engine::ComponentInfo& c : engine::kComponentTable) {
    if (!c.breakable) continue;
    const std::string spacing = "\n" + std::string(c.spacing_option) + " " + std::to_string(c.default_spacing) + " ";
    EXPECT_NE(defaults.find(spacing), std::string::npos) << spacing << " not in -defaults:" << defaults;
    EXPECT_NE(defaults.find("\n" + std::string(c.threshold_option) + " "), std::string::npos) << c.threshold_option;
    const std::string line = std::string(c.spacing_option) + " N " + c.threshold_option + " f";
    EXPECT_NE(help.find(line), std::string::npos) << line << " not in --help";
    EXPECT_NE(help.find(c.description), std::string::npos) << c.description;
  }
  for (const char* option : {"-oc", "-oe", "-om", "-pn"}) {
    EXPECT_NE(defaults.find("\n" + std::string(option) + " "), std::string::npos) << option << " not in -defaults";
    EXPECT_NE(help.find(std::string("  ") + option + " "), std::string::npos) << option << " not in --help";
  }
  for (const char* name : kBuffers) EXPECT_NE(help.find(name), std::string::npos) << name;
}

// The light layers: each breakable buffer's incoming light, of which its
// radiance is a share (the material's coefficient, at most 1 in this scene).
TEST_F(Capict, ExrHasEachComponentsLight) {
  render("capict", "-av .1 .1 .1 -oe all.exr");
  const std::string exr = (dir_ / "all.exr").string();
  for (const engine::ComponentId id : engine::kBreakableComponents) {
    const std::string name(engine::componentName(id));
    const rad::ExrImage radiance = rad::readExrFile(exr, name);
    const rad::ExrImage light = rad::readExrFile(exr, "light." + name);
    size_t lit = 0;
    for (size_t i = 0; i < light.pixels.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const float r = radiance.pixels[i][k], l = light.pixels[i][k];
        ASSERT_GE(l, 0.f) << name << " " << i;
        ASSERT_LE(r, l * 1.0001f + 1e-7f) << name << " " << i;
        if (r > 0) {
          ASSERT_GT(l, 0.f) << name << " " << i;
        }
        lit += k == 1 && r > 0;
      }
    EXPECT_GT(lit, 0u) << name;
  }
  EXPECT_THROW(rad::readExrFile(exr, "light.direct"), rad::FormatError);
}

std::vector<uint8_t> readBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

class CapictSheet : public Capict {
 protected:
  // Runs capict_sheet in the scratch folder; returns its exit status and
  // puts its standard error in `err`.
  int sheet(const std::string& args, std::string& err) {
    const fs::path log = dir_ / "sheet.err";
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(SHEET_BIN) + "/capict_sheet' " + args +
                            " 2> '" + log.string() + "'";
    const int status = std::system(cmd.c_str());
    std::ifstream in(log);
    err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(CapictSheet, ShowsWhatCapictDid) {
  const rad::Picture picture = render("capict", "-av .1 .1 .1 -oe all.exr");
  std::string err;
  ASSERT_EQ(sheet("all.exr sheet.png", err), 0) << err;
  EXPECT_EQ(err, "");
  // The PNG is the library's sheet of the EXR, pixel for pixel.
  const rad::Rgb8Image png = rad::decodePng(readBytes(dir_ / "sheet.png"), "sheet.png");
  const rad::Sheet expected =
      rad::makeComponentSheet(rad::decodeCapictExr(readBytes(dir_ / "all.exr"), "all.exr"));
  EXPECT_EQ(png.width, expected.canvas.width);
  EXPECT_EQ(png.height, expected.canvas.height);
  EXPECT_TRUE(png.rgb == expected.canvas.rgb);
  // Every component is in this scene: the composite, and a light and a
  // sample map for each of the five buffers, at the picture's size.
  EXPECT_TRUE(expected.absent.empty());
  ASSERT_EQ(expected.tiles.size(), 12u);
  for (const rad::SheetTile& t : expected.tiles) {
    EXPECT_EQ(t.width, picture.width);
    EXPECT_EQ(t.height, picture.height);
    if (t.kind == rad::SheetTile::Kind::kSamples) {
      EXPECT_GT(t.traced_fraction, 0.0) << t.buffer;
      EXPECT_LT(t.traced_fraction, 1.0) << t.buffer;
    }
  }
  for (const char* b : kBuffers)
    EXPECT_EQ(std::count_if(expected.tiles.begin(), expected.tiles.end(),
                            [&](const rad::SheetTile& t) { return t.buffer == b; }),
              2)
        << b;
  // -w reduces the tiles.
  ASSERT_EQ(sheet("-w 30 all.exr small.png", err), 0) << err;
  const rad::Rgb8Image small = rad::decodePng(readBytes(dir_ / "small.png"), "small.png");
  EXPECT_LT(small.height, png.height);
}

TEST_F(CapictSheet, BadInputFailsWithoutOutput) {
  const rad::Picture picture = render("capict", "-oc parts");
  rad::LargeBuffer<rad::Color> plain(picture.pixels.begin(), picture.pixels.end());
  rad::writeExrFile((dir_ / "plain.exr").string(), picture.width, picture.height, {{"", plain}});
  std::string err;
  EXPECT_EQ(sheet("parts_direct.hdr out.png", err), 1);
  EXPECT_NE(err.find("capict_sheet: parts_direct.hdr: not a readable OpenEXR file"), std::string::npos) << err;
  EXPECT_EQ(sheet("plain.exr out.png", err), 1);
  EXPECT_NE(err.find("capict_sheet: plain.exr: no samples.NAME channels"), std::string::npos) << err;
  EXPECT_EQ(sheet("missing.exr out.png", err), 2);
  EXPECT_NE(err.find("missing.exr"), std::string::npos) << err;
  EXPECT_EQ(sheet("plain.exr", err), 1);
  EXPECT_NE(err.find("needs an input EXR and an output PNG"), std::string::npos) << err;
  EXPECT_EQ(sheet("-w 0 plain.exr out.png", err), 1);
  EXPECT_NE(err.find("-w needs a whole number"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

}  // namespace

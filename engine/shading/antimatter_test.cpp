// antimatter on analytic cases (test_world.h's brute-force intersector): a
// sun seen through holes it cuts, the material it shows from inside what it
// cuts, capict's resumed first hit, and its bad input.
#include <gtest/gtest.h>

#include <string>

#include "engine/shading/shade.h"
#include "engine/shading/test_world.h"
#include "parser/error.h"

namespace engine {
namespace {

using namespace test_world;

// An axis-aligned box as six outward-facing polygons (genbox's faces).
std::string box(const std::string& mod, const std::string& name, Vec3 a, Vec3 b) {
  std::string s;
  const auto face = [&](const std::string& tag, const std::array<Vec3, 4>& v) {
    s += mod + " polygon " + name + "." + tag + " 0 0 12";
    for (const Vec3& p : v) s += " " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
    s += "\n";
  };
  face("zlo", {Vec3(a.x(), a.y(), a.z()), Vec3(a.x(), b.y(), a.z()), Vec3(b.x(), b.y(), a.z()), Vec3(b.x(), a.y(), a.z())});
  face("zhi", {Vec3(a.x(), a.y(), b.z()), Vec3(b.x(), a.y(), b.z()), Vec3(b.x(), b.y(), b.z()), Vec3(a.x(), b.y(), b.z())});
  face("xlo", {Vec3(a.x(), a.y(), a.z()), Vec3(a.x(), a.y(), b.z()), Vec3(a.x(), b.y(), b.z()), Vec3(a.x(), b.y(), a.z())});
  face("xhi", {Vec3(b.x(), a.y(), a.z()), Vec3(b.x(), b.y(), a.z()), Vec3(b.x(), b.y(), b.z()), Vec3(b.x(), a.y(), b.z())});
  face("ylo", {Vec3(a.x(), a.y(), a.z()), Vec3(b.x(), a.y(), a.z()), Vec3(b.x(), a.y(), b.z()), Vec3(a.x(), a.y(), b.z())});
  face("yhi", {Vec3(a.x(), b.y(), a.z()), Vec3(a.x(), b.y(), b.z()), Vec3(b.x(), b.y(), b.z()), Vec3(b.x(), b.y(), a.z())});
  return s;
}

// Lambertian reflectance r lit by the overhead sun, seen from anywhere.
double sunlit(double r) { return r * 1e4 * solidAngle(0.5) / kPi; }

// A floor with a spherical hole over a lower floor: the view ray and the
// lower floor's shadow ray both go through the hole, elsewhere the upper
// floor hides the lower one from the sun.
const std::string kHoleScene = kSun + sunAt({0, 0, 1}) +
                               "void plastic upper 0 0 5 .5 .5 .5 0 0\n"
                               "void plastic lower 0 0 5 .2 .3 .4 0 0\n"
                               "void antimatter hole 1 upper 0 0\n" +
                               square("upper", "floor", -10, -10, 10, 10, 0) +
                               square("lower", "under", -10, -10, 10, 10, -2) + "hole sphere cut 0 0 4 0 0 0 1\n";

TEST(Antimatter, VoidFirstModifierHoleShowsAndLetsThroughWhatIsBehind) {
  std::string text = kHoleScene;
  text.replace(text.find("hole 1 upper"), 12, "hole 2 void upper");
  const World w(text);
  const auto e = w.engine();
  expectColor(traceOnce(e, ray({0, 0, 5}, {0, 0, -1})), sunlit(.2), sunlit(.3), sunlit(.4));
  // Beside the hole: the upper floor.
  expectColor(traceOnce(e, ray({3, 0, 5}, {0, 0, -1})), sunlit(.5), sunlit(.5), sunlit(.5));
  // Under the upper floor, away from the hole, the lower one is in its shadow.
  expectColor(traceOnce(e, ray({3, 0, -1}, {0, 0, -1})), 0, 0, 0);
}

TEST(Antimatter, PrimaryRayStartingInsideSeesWhatItCuts) {
  const World w(kHoleScene);
  const auto e = w.engine();
  // From inside the hole, the floor there is seen (and is lit: its shadow
  // ray starts with the eye's empty set).
  expectColor(traceOnce(e, ray({0, 0, .5}, {0, 0, -1})), sunlit(.5), sunlit(.5), sunlit(.5));
}

// A sphere whose top half a box of antimatter cuts away: looked into from
// above, the cut face is the sphere's own material when the antimatter
// names it first, the inside of the sphere's lower half when it names void.
std::string cutBall(const std::string& first) {
  return kSun + sunAt({0, 0, 1}) + "void plastic red 0 0 5 .7 .2 .1 0 0\nvoid antimatter cut 2 " + first +
         " red 0 0\nred sphere ball 0 0 4 0 0 0 1\n" + box("cut", "top", {-2, -2, 0}, {2, 2, 2});
}

TEST(Antimatter, CutFaceShowsTheFirstModifierTurnedToTheRay) {
  const World w(cutBall("red"));
  const auto e = w.engine();
  // The box's bottom face faces down; shaded turned round it faces the sun.
  expectColor(traceOnce(e, ray({.3, .2, 5}, {0, 0, -1})), sunlit(.7), sunlit(.2), sunlit(.1));
  // Outside the sphere the same face is not shown (the ray was never inside).
  const rad::Color beside = traceOnce(e, ray({1.5, 0, 5}, {0, 0, -1}));
  expectColor(beside, 0, 0, 0);
}

TEST(Antimatter, VoidCutShowsTheInsideLitThroughTheCut) {
  const World w(cutBall("void"));
  const auto e = w.engine();
  // Straight down to the bottom of the sphere's inside, whose shadow ray goes
  // back up through the cut region, ignoring the sphere's top half.
  expectColor(traceOnce(e, ray({0, 0, 5}, {0, 0, -1})), sunlit(.7), sunlit(.2), sunlit(.1));
}

TEST(Antimatter, CutOfACutRestoresNothingButFreezesTheSet) {
  // Inside `keep`, the box cutting the ball is ignored: a ray entering keep
  // before the box never has the ball cut, so it sees the ball's top.
  const World w(cutBall("red") + "void antimatter keep 2 void cut 0 0\nkeep sphere k 0 0 4 0 0 1.6 .5\n");
  const auto e = w.engine();
  const rad::Color c = traceOnce(e, ray({0, 0, 5}, {0, 0, -1}));
  expectColor(c, sunlit(.7), sunlit(.2), sunlit(.1));  // the top of the ball, lit from straight above
  // Away from keep the cut face is seen, as without it.
  expectColor(traceOnce(e, ray({.6, 0, 5}, {0, 0, -1})), sunlit(.7), sunlit(.2), sunlit(.1));
}

TEST(Antimatter, ResumedFirstHitShadesAsTheWholeRay) {
  for (const char* first : {"red", "void"}) {
    const World w(cutBall(first));
    const auto e = w.engine();
    for (const double x : {0.0, .3, .95, 1.5}) {
      const Ray r = ray({x, .1, 5}, {0, -.1, -1});
      Sampler s(3, 7);
      const auto hit = e.tracePrimary(r, s);
      Sampler t(3, 7);
      const Components whole = e.traceComponents(r, t);
      if (!hit) {
        EXPECT_EQ(rad::brightness(whole.total()), 0) << first << " " << x;
        continue;
      }
      const ComponentSample resumed = e.shadeComponents(*hit, kAllComponents);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(resumed.radiance.total()[c], whole.total()[c]) << first << " " << x;
    }
  }
}

TEST(Antimatter, BadInputNamesTheObject) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      (void)World(text).engine();
    } catch (const parser::SceneError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string undefined = message("void antimatter hole 2 void nothing 0 0\n");
  EXPECT_NE(undefined.find("t.rad:1"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("antimatter 'hole'"), std::string::npos) << undefined;
  EXPECT_NE(undefined.find("undefined modifier 'nothing'"), std::string::npos) << undefined;
  // Defined only after the antimatter: not in force there (lastmod()).
  EXPECT_NE(message("void antimatter hole 1 later 0 0\nvoid plastic later 0 0 5 1 1 1 0 0\n").find("'later'"),
            std::string::npos);
  EXPECT_NE(message("void antimatter hole 0 0 0\n").find("antimatter 'hole': bad # arguments"), std::string::npos);
  // Antimatter naming antimatter first is fine (lastmod() finds an earlier
  // definition, so a chain of them cannot loop).
  EXPECT_EQ(message("void antimatter a 1 void 0 0\nvoid antimatter a 1 a 0 0\n"), "no error");
  EXPECT_NE(message("void antimatter a 1 a 0 0\n").find("undefined modifier 'a'"), std::string::npos);
}

}  // namespace
}  // namespace engine

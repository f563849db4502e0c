#include "engine/shell/recover.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/shell/picture_output.h"
#include "rad/error.h"

namespace engine {
namespace {

class RecoverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("recover_test." + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A 20 x 6 picture as the renderers write it (rows of a ramp, so that
  // every scanline is run-length encoded and differs from the others);
  // its bytes.
  std::string picture(bool xyz = false) {
    rad::View view;
    view.origin_world = rad::Vec3(1, 2, 3);
    std::FILE* f = std::tmpfile();
    {
      rad::ByteOutput out(f, "tmp");
      ScanlineWriter w(out, rendererHeader({"tpict", "-vp", "1", "2", "3"}, view, 1.0, xyz), 20, 6, xyz);
      std::vector<rad::Color> rows(20 * 6);
      for (int i = 0; i < 20 * 6; ++i) rows[i] = rad::Color(0.01f * i, 0.5f, 1.f);
      w.writeRows(rows.data(), 6);
    }
    std::rewind(f);
    std::string bytes;
    for (int c; (c = std::fgetc(f)) != EOF;) bytes.push_back(static_cast<char>(c));
    std::fclose(f);
    return bytes;
  }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(RecoverTest, KeepsCompleteScanlinesOnly) {
  const std::string whole = picture();
  const SalvageResult all = salvagePicture(write("all.hdr", whole), rad::View{}, false, "tpict");
  ASSERT_TRUE(all.picture);
  EXPECT_EQ(all.picture->rows, 6);
  EXPECT_EQ(all.picture->xres, 20);
  EXPECT_EQ(all.picture->yres, 6);
  EXPECT_EQ(all.picture->view.origin_world[0], 1);  // the old picture's view
  EXPECT_EQ(all.picture->view.origin_world[2], 3);
  // Cut one byte short of the end: the last scanline is dropped, the rest
  // are the same pixels.
  const SalvageResult cut =
      salvagePicture(write("cut.hdr", whole.substr(0, whole.size() - 1)), rad::View{}, false, "tpict");
  ASSERT_TRUE(cut.picture);
  EXPECT_EQ(cut.picture->rows, 5);
  for (int i = 0; i < 5 * 20; ++i) EXPECT_EQ(cut.picture->pixels[i], all.picture->pixels[i]) << i;
  // Just the header and resolution: nothing to keep, but a picture to go on.
  const std::size_t res_end = whole.find('\n', whole.find("\n\n") + 2) + 1;
  const SalvageResult none = salvagePicture(write("none.hdr", whole.substr(0, res_end)), rad::View{}, false, "tpict");
  ASSERT_TRUE(none.picture);
  EXPECT_EQ(none.picture->rows, 0);
}

TEST_F(RecoverTest, WarnsWhereRpictWarns) {
  EXPECT_EQ(salvagePicture((dir_ / "missing.hdr").string(), rad::View{}, false, "tpict").warning,
            "cannot open recover file \"" + (dir_ / "missing.hdr").string() + "\"");
  const std::string empty = write("empty.hdr", "");
  const SalvageResult e = salvagePicture(empty, rad::View{}, false, "tpict");
  EXPECT_FALSE(e.picture);
  EXPECT_EQ(e.warning, "bad recover file \"" + empty + "\" - not removed");
  const std::string whole = picture();
  const std::string header_only = write("header.hdr", whole.substr(0, whole.find("\n\n") + 2));
  EXPECT_FALSE(salvagePicture(header_only, rad::View{}, false, "tpict").picture);
}

TEST_F(RecoverTest, RefusesAnotherFormatOrOrder) {
  const std::string rgbe = write("rgbe.hdr", picture(false));
  EXPECT_THROW(salvagePicture(rgbe, rad::View{}, true, "tpict"), rad::FormatError);
  const std::string xyze = write("xyze.hdr", picture(true));
  EXPECT_THROW(salvagePicture(xyze, rad::View{}, false, "tpict"), rad::FormatError);
  EXPECT_TRUE(salvagePicture(xyze, rad::View{}, true, "tpict").picture);
  std::string flipped = picture();
  const std::size_t at = flipped.find("\n\n") + 2;
  flipped.replace(at, flipped.find('\n', at) - at, "+X 20 -Y 6");
  EXPECT_THROW(salvagePicture(write("flip.hdr", flipped), rad::View{}, false, "tpict"), rad::FormatError);
}

}  // namespace
}  // namespace engine

// Bad input for the picture reader: a corpus made by cutting and flipping bytes
// of real pictures (ours, and Radiance's from ../shared when present). Every
// variant must either read or throw FormatError naming the input; truncations
// must always be refused. Run under ASan+UBSan in CI.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "rad/error.h"
#include "rad/picture.h"

namespace {

namespace fs = std::filesystem;
using rad::ByteInput;
using rad::FormatError;

std::vector<uint8_t> fileBytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

// A picture of our own in each scanline encoding: new RLE (wide), flat (narrow).
std::vector<uint8_t> ownPicture(int w, int h) {
  rad::Picture p;
  p.width = w, p.height = h;
  p.pixels.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      p.at(x, y) = rad::Color{x < w / 2 ? 0.5f : 0.01f * x, 0.02f * y, (x * y) % 7 * 0.1f};
  return rad::encodePicture(p, rad::Header{{"#?RADIANCE", "FORMAT=32-bit_rle_rgbe"}});
}

// Old-style runs: a pixel, then a repeat marker for the rest of each line.
std::vector<uint8_t> oldStylePicture(int w, int h) {
  const std::string head =
      "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(h) + " +X " + std::to_string(w) + "\n";
  std::vector<uint8_t> b(head.begin(), head.end());
  for (int y = 0; y < h; ++y) {
    for (uint8_t v : {uint8_t(100 + y), uint8_t(50), uint8_t(20), uint8_t(128)}) b.push_back(v);
    for (uint8_t v : {uint8_t(1), uint8_t(1), uint8_t(1), uint8_t(w - 1)}) b.push_back(v);
  }
  return b;
}

struct Outcome {
  bool ok = false;
  std::string message;
};

Outcome tryRead(const std::vector<uint8_t>& bytes, const std::string& name) {
  ByteInput in(bytes, name);
  try {
    rad::readPicture(in);
    return {true, ""};
  } catch (const FormatError& e) {
    return {false, e.what()};
  }
}

std::vector<std::pair<std::string, std::vector<uint8_t>>> seeds() {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> s = {
      {"own_rle.hdr", ownPicture(40, 12)},
      {"own_flat.hdr", ownPicture(9, 7)},
      {"own_old.hdr", oldStylePicture(30, 6)},
  };
  const fs::path shared = CAPICT_SHARED_DIR;
  for (const char* f : {"radiance-test/encodings/base.hdr", "radiance-test/encodings/flat.hdr",
                        "radiance-test/encodings/oldrle.hdr", "radiance-test/encodings/rot_cw.hdr",
                        "radiance-test/encodings/xyze.hdr"})
    if (fs::exists(shared / f)) s.emplace_back(f, fileBytes(shared / f));
  return s;
}

TEST(CorruptPictures, SeedsReadCleanly) {
  for (const auto& [name, bytes] : seeds()) EXPECT_TRUE(tryRead(bytes, name).ok) << name;
}

TEST(CorruptPictures, EveryTruncationIsRefusedWithTheFileName) {
  for (const auto& [name, bytes] : seeds()) {
    // Every cut point for small seeds, a spread of them for large ones.
    const size_t step = std::max<size_t>(1, bytes.size() / 3000);
    for (size_t cut = 0; cut < bytes.size(); cut += step) {
      const std::vector<uint8_t> part(bytes.begin(), bytes.begin() + cut);
      const Outcome o = tryRead(part, name);
      ASSERT_FALSE(o.ok) << name << " cut at " << cut;
      ASSERT_EQ(o.message.rfind(name + ": ", 0), 0u) << o.message;
    }
  }
}

TEST(CorruptPictures, FlippedBytesNeverCrash) {
  std::mt19937 rng(12345);
  int refused = 0, total = 0;
  for (const auto& [name, bytes] : seeds()) {
    for (int trial = 0; trial < 400; ++trial) {
      std::vector<uint8_t> b = bytes;
      const int flips = 1 + trial % 4;
      for (int k = 0; k < flips; ++k) {
        // Bias toward the header, resolution line and run-length markers.
        const size_t limit = trial % 2 ? std::min<size_t>(b.size(), 600) : b.size();
        const size_t at = rng() % limit;
        b[at] = static_cast<uint8_t>(trial % 3 == 0 ? rng() : b[at] ^ (1u << (rng() % 8)));
      }
      const Outcome o = tryRead(b, name);
      ++total;
      if (!o.ok) {
        ++refused;
        ASSERT_EQ(o.message.rfind(name + ": ", 0), 0u) << o.message;
      }
    }
  }
  // Many flips land in pixel data and still make valid pictures; some must not.
  EXPECT_GT(refused, total / 20);
}

TEST(CorruptPictures, HostileResolutionLines) {
  for (const char* res : {"-Y 2000000000 +X 2000000000", "-Y 70000 +X 70000", "-Y 0 +X 5",
                          "-Y 5 +X", "+Z 5 +W 5", "-Y 5 +X 5 trailing", "-Y 1e9 +X 1"}) {
    const std::string text = std::string("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n") + res + "\n" +
                             std::string(64, '\x80');
    const Outcome o = tryRead(std::vector<uint8_t>(text.begin(), text.end()), "r.hdr");
    EXPECT_FALSE(o.ok) << res;
    EXPECT_EQ(o.message.rfind("r.hdr: ", 0), 0u) << o.message;
  }
}

TEST(CorruptPictures, RunsThatOverrunTheScanline) {
  // A 20-pixel line whose red stream runs 127 long, then a literal of 128.
  for (std::vector<uint8_t> body : {std::vector<uint8_t>{2, 2, 0, 20, 255, 1},
                                    std::vector<uint8_t>{2, 2, 0, 20, 10, 1, 2, 3, 4, 5, 6, 7, 8, 9,
                                                         10, 128, 1}}) {
    const std::string head = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 20\n";
    std::vector<uint8_t> b;
    b.reserve(head.size() + body.size() + 200);
    b.assign(head.begin(), head.end());
    for (uint8_t v : body) b.push_back(v);
    b.resize(b.size() + 200, 1);
    const Outcome o = tryRead(b, "run.hdr");
    EXPECT_FALSE(o.ok);
    EXPECT_NE(o.message.find("overruns the scanline"), std::string::npos) << o.message;
  }
}

}  // namespace

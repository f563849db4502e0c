#include "rad/scanline.h"

#include <gtest/gtest.h>

#include "rad/error.h"

namespace rad {
namespace {

std::vector<Rgbe> redLine(const std::vector<int>& red) {
  std::vector<Rgbe> px(red.size());
  for (size_t i = 0; i < red.size(); ++i) px[i].m[0] = static_cast<uint8_t>(red[i]);
  return px;
}

TEST(Scanline, EncodesTheSpecExampleByteForByte) {
  std::vector<int> red(5, 25);
  for (int v : {51, 76, 102, 102, 128, 128, 128, 153, 153, 153, 153, 153, 153, 179, 204, 230, 230})
    red.push_back(v);
  ASSERT_EQ(red.size(), 22u);
  std::vector<uint8_t> out;
  encodeScanline(redLine(red).data(), 22, out);
  const std::vector<uint8_t> red_stream = {133, 25, 7, 51, 76, 102, 102, 128, 128, 128,
                                           134, 153, 4, 179, 204, 230, 230};
  ASSERT_GE(out.size(), 4 + red_stream.size());
  EXPECT_EQ(std::vector<uint8_t>(out.begin(), out.begin() + 4), (std::vector<uint8_t>{2, 2, 0, 22}));
  EXPECT_EQ(std::vector<uint8_t>(out.begin() + 4, out.begin() + 4 + red_stream.size()), red_stream);
}

TEST(Scanline, ConstantBlackLine) {
  std::vector<Rgbe> px(48);
  std::vector<uint8_t> out;
  encodeScanline(px.data(), 48, out);
  EXPECT_EQ(out, (std::vector<uint8_t>{2, 2, 0, 0x30, 0xB0, 0, 0xB0, 0, 0xB0, 0, 0xB0, 0}));
}

TEST(Scanline, ShortLinesAreFlat) {
  std::vector<Rgbe> px(16);
  std::vector<uint8_t> out;
  encodeScanline(px.data(), 16, out);
  EXPECT_EQ(out.size(), 64u);
  out.clear();
  std::vector<Rgbe> px17(17);
  encodeScanline(px17.data(), 17, out);
  EXPECT_EQ(out[0], 2);
  EXPECT_LT(out.size(), 68u);
}

TEST(Scanline, EncodeDecodeRoundTrip) {
  // Mixed runs, literals and long lines exercise every packet kind.
  for (int len : {17, 100, 300, 1000}) {
    std::vector<Rgbe> px(len);
    for (int i = 0; i < len; ++i)
      for (int c = 0; c < 4; ++c)
        px[i].m[c] = static_cast<uint8_t>((i / (1 + c * 3)) % 7 == 0 ? 9 : (i * 31 + c * 7) % 251);
    std::vector<uint8_t> out;
    encodeScanline(px.data(), len, out);
    ByteInput in(out, "mem");
    std::vector<Rgbe> back(len);
    readScanline(in, back.data(), len, 0);
    EXPECT_EQ(back, px) << len;
    EXPECT_EQ(in.get(), -1) << "decoder must consume exactly the record";
  }
}

TEST(Scanline, ReadsOldStyleRuns) {
  // A pixel, then markers repeating it 3 + 1*256 times, then a last pixel.
  std::vector<uint8_t> bytes = {10, 20, 30, 130, 1, 1, 1, 3, 1, 1, 1, 1, 40, 50, 60, 131};
  ByteInput in(bytes, "mem");
  std::vector<Rgbe> px(261);
  readScanline(in, px.data(), 261, 0);
  for (int i = 0; i < 260; ++i) EXPECT_EQ(px[i].m[0], 10) << i;
  EXPECT_EQ(px[260].m[0], 40);
}

TEST(Scanline, RejectsOverrunsAndTruncation) {
  // Run of 127 in a 20-pixel line.
  std::vector<uint8_t> overrun = {2, 2, 0, 20, 255, 7};
  ByteInput a(overrun, "mem");
  std::vector<Rgbe> px(20);
  EXPECT_THROW(readScanline(a, px.data(), 20, 0), FormatError);
  // Wrong length in the marker.
  std::vector<uint8_t> wrong = {2, 2, 0, 21, 148, 7};
  ByteInput b(wrong, "mem");
  EXPECT_THROW(readScanline(b, px.data(), 20, 0), FormatError);
  // Truncated literal.
  std::vector<uint8_t> cut = {2, 2, 0, 20, 20, 1, 2, 3};
  ByteInput c(cut, "mem");
  EXPECT_THROW(readScanline(c, px.data(), 20, 0), FormatError);
  // Truncated flat line.
  std::vector<uint8_t> flat(30, 100);
  ByteInput d(flat, "mem");
  EXPECT_THROW(readScanline(d, px.data(), 20, 0), FormatError);
}

}  // namespace
}  // namespace rad

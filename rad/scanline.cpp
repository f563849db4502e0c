#include "rad/scanline.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "rad/error.h"

namespace rad {

namespace {
constexpr int kMinEncodedLength = 17;  // writer: shorter lines are flat
constexpr int kMinDecodeLength = 8;    // reader: older writers encoded from 8
constexpr int kMaxEncodedLength = 0x7fff;
constexpr int kMinRun = 4;

[[noreturn]] void corrupt(const ByteInput& in, int scan, const std::string& why) {
  throw FormatError(in.name() + ": scanline " + std::to_string(scan) + ": " + why);
}

void readOldStyle(ByteInput& in, Rgbe* px, int length, int scan, Rgbe first) {
  // `first` is the first pixel, already read; it is never a repeat marker.
  px[0] = first;
  int i = 1;
  int shift = 0;
  while (i < length) {
    Rgbe p;
    if (in.read(p.m, 4) != 4) corrupt(in, scan, "unexpected end of file");
    if (p.m[0] == 1 && p.m[1] == 1 && p.m[2] == 1) {
      if (shift > 24) corrupt(in, scan, "run-length repeat count too large");
      // Excess repeats past the end of the line are ignored, as Radiance does.
      long count = static_cast<long>(p.m[3]) << shift;
      for (; count > 0 && i < length; --count, ++i) px[i] = px[i - 1];
      shift += 8;
    } else {
      px[i++] = p;
      shift = 0;
    }
  }
}
}  // namespace

void readScanline(ByteInput& in, Rgbe* px, int length, int scan) {
  Rgbe first;
  if (in.read(first.m, 4) != 4) corrupt(in, scan, "unexpected end of file");
  const bool adaptive = length >= kMinDecodeLength && length <= kMaxEncodedLength &&
                        first.m[0] == 2 && first.m[1] == 2 && !(first.m[2] & 128);
  if (!adaptive) {
    readOldStyle(in, px, length, scan, first);
    return;
  }
  if (((first.m[2] << 8) | first.m[3]) != length)
    corrupt(in, scan, "run-length scanline length " +
                          std::to_string((first.m[2] << 8) | first.m[3]) + " does not match " +
                          std::to_string(length));
  for (int c = 0; c < 4; ++c) {
    int j = 0;
    while (j < length) {
      const int code = in.get();
      if (code < 0) corrupt(in, scan, "unexpected end of file");
      if (code > 128) {
        const int n = code - 128;
        const int v = in.get();
        if (v < 0) corrupt(in, scan, "unexpected end of file");
        if (j + n > length) corrupt(in, scan, "run overruns the scanline");
        for (int k = 0; k < n; ++k) px[j++].m[c] = static_cast<uint8_t>(v);
      } else {
        if (code == 0) corrupt(in, scan, "empty run-length packet");
        if (j + code > length) corrupt(in, scan, "literal data overruns the scanline");
        for (int k = 0; k < code; ++k) {
          const int v = in.get();
          if (v < 0) corrupt(in, scan, "unexpected end of file");
          px[j++].m[c] = static_cast<uint8_t>(v);
        }
      }
    }
  }
}

void encodeScanline(const Rgbe* px, int length, std::vector<uint8_t>& out) {
  if (length < kMinEncodedLength || length > kMaxEncodedLength) {
    const auto* b = reinterpret_cast<const uint8_t*>(px);
    out.insert(out.end(), b, b + 4 * static_cast<size_t>(length));
    return;
  }
  out.push_back(2);
  out.push_back(2);
  out.push_back(static_cast<uint8_t>(length >> 8));
  out.push_back(static_cast<uint8_t>(length & 255));
  for (int c = 0; c < 4; ++c) {
    auto v = [&](int k) { return px[k].m[c]; };
    int j = 0;
    while (j < length) {
      int beg = j, cnt = 1;
      while (beg < length) {
        cnt = 1;
        while (cnt < 127 && beg + cnt < length && v(beg + cnt) == v(beg)) ++cnt;
        if (cnt >= kMinRun) break;
        beg += cnt;
      }
      if (beg - j > 1 && beg - j < kMinRun) {
        int k = j + 1;
        while (k < beg && v(k) == v(j)) ++k;
        if (k == beg) {
          out.push_back(static_cast<uint8_t>(128 + beg - j));
          out.push_back(v(j));
          j = beg;
        }
      }
      while (j < beg) {
        const int n = std::min(beg - j, 128);
        out.push_back(static_cast<uint8_t>(n));
        for (int k = 0; k < n; ++k) out.push_back(v(j + k));
        j += n;
      }
      if (cnt >= kMinRun) {
        out.push_back(static_cast<uint8_t>(128 + cnt));
        out.push_back(v(beg));
        j = beg + cnt;
      }
    }
  }
}

int64_t minScanlineBytes(int length) {
  // Old-style runs can repeat a pixel 2^24 times with three markers, so four
  // bytes of first pixel plus some markers is the floor for any length.
  if (length <= 1) return 4;
  return 8;
}

}  // namespace rad

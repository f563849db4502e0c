#pragma once
// Scanline records: flat, old-style run length and new-style (adaptive) run
// length, exactly as Radiance reads and writes them.
#include <cstdint>
#include <vector>

#include "rad/byte_io.h"
#include "rad/color.h"

namespace rad {

// Reads one scanline of `length` pixels in whichever of the three encodings it
// uses. Throws FormatError naming the input and `scan` on truncation or corrupt
// runs.
void readScanline(ByteInput& in, Rgbe* pixels, int length, int scan);

// Appends one scanline as Radiance's fwritecolrs does: flat when shorter than 17
// or longer than 32767 pixels, new-style run length otherwise.
void encodeScanline(const Rgbe* pixels, int length, std::vector<uint8_t>& out);

// The fewest bytes any valid encoding of a scanline of `length` pixels can take;
// lets readers reject a declared size far larger than the input before allocating.
int64_t minScanlineBytes(int length);

}  // namespace rad

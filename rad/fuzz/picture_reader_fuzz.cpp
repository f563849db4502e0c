// libFuzzer entry for the Radiance picture reader: any input either reads or
// is refused with FormatError; nothing else may happen (no crash, no other
// exception, no huge allocation).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rad/error.h"
#include "rad/picture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  rad::ByteInput in(std::vector<uint8_t>(data, data + size), "fuzz.hdr");
  try {
    const rad::Picture p = rad::readPicture(in);
    // Writing back what was read must work for anything accepted.
    (void)rad::encodePicture(p, p.header.withoutFormat());
  } catch (const rad::FormatError&) {
  }
  return 0;
}

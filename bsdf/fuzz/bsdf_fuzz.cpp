// libFuzzer entry for the BSDF XML reader: any input either reads or is
// refused with rad::FormatError (no crash, no other exception); what reads
// can be evaluated, sized and sampled in any direction.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bsdf/bsdf_file.h"
#include "rad/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const bsdf::Bsdf b = bsdf::readBsdf(text, "fuzz.xml");
    const bsdf::Dir directions[] = {{0, 0, 1}, {0.6, 0, 0.8}, {0, -0.6, -0.8}, {0.99, 0.1, 0.01}, {0, 0, -1}};
    for (const auto& a : directions)
      for (const auto& c : directions) {
        (void)b.evaluate(a, c);
        (void)b.minSolidAngle(a, c);
      }
    for (const auto& a : directions) {
      double lo = 0, hi = 0;
      b.solidAngleRange(a, lo, hi);
      for (const bool t : {false, true}) {
        (void)b.specularHemispherical(a, t);
        const bsdf::Component* m = t ? b.transmissionFrom(a) : b.reflectionOn(a);
        bsdf::Dir out{};
        double total = 0;
        if (m) (void)m->sample(a, 0.37, 0.5, 0.99, out, total);
      }
    }
  } catch (const rad::FormatError&) {
  }
  return 0;
}

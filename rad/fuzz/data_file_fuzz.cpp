// libFuzzer entry for the data file reader: any input either reads or is
// refused with FormatError (no crash, no other exception, no allocation
// beyond what the input can hold); what reads can be interpolated anywhere.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rad/data_file.h"
#include "rad/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const rad::DataSet d = rad::readDataFile(text, "fuzz.dat");
    static const double kProbes[] = {0.0, 0.5, -3.25, 7.0, 1e9, -1e300};
    for (const double p : kProbes) {
      const std::vector<double> coords(static_cast<size_t>(d.dimensions()), p);
      (void)rad::dataValue(d, coords);
      if (d.dimensions() >= 2) (void)rad::dataVector(d, coords);
    }
  } catch (const rad::FormatError&) {
  }
  return 0;
}

// libFuzzer entry for the font reader and the text layout: any input either
// reads or is refused with FormatError; a font that reads lays out a line of
// every character code in each spacing mode and answers inside tests.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rad/error.h"
#include "rad/font.h"
#include "rad/text_layout.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto font = std::make_shared<const rad::Font>(rad::readFont(text, "fuzz.fnt"));
    std::string all;
    for (int c = 1; c < 256; ++c) all += static_cast<char>(c);
    const std::vector<std::string> lines = {all, "A   B  C", ""};
    static const double kSpacings[] = {0.0, 0.3, -0.2, 1e6, -1e6};
    for (int mode = 0; mode < 6; ++mode) {
      rad::TextPlacement where;
      where.anchor = rad::Vec3(0, 3, 0);
      if (mode > 0) where.spacing = kSpacings[mode - 1];
      const rad::TextLayout layout(font, lines, where);
      for (double x = -0.5; x < 260; x += 0.73)
        for (double y = -0.2; y < 3.2; y += 0.19) (void)layout.inText(rad::Vec3(x, y, 0));
    }
  } catch (const rad::FormatError&) {
  }
  return 0;
}

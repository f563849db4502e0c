#pragma once
// OpenEXR reading and writing for Radiance pictures and their component
// buffers. EXR values are plain floats: callers decide what they mean (ra_exr
// writes absolute radiance, i.e. with the header EXPOSURE undone).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rad/color.h"
#include "rad/header.h"
#include "rad/large_buffer.h"

namespace rad {

enum class ExrPixelType { kHalf, kFloat };

// One RGB layer. The name "" writes the plain channels R, G, B; any other name
// writes "name.R", "name.G", "name.B" (the OpenEXR layer convention).
struct ExrLayer {
  std::string name;
  std::span<const Color> pixels;  // width*height, row 0 at the top
};

// One single-channel buffer (e.g. a "samples" count map), written under its
// name as given.
struct ExrChannel {
  std::string name;
  std::span<const float> values;  // width*height, row 0 at the top
};

struct ExrWriteOptions {
  ExrPixelType type = ExrPixelType::kFloat;  // for the RGB layers
  // Written as the chromaticities attribute (Radiance's standard ones when
  // absent, which is what Radiance RGB means).
  std::optional<Primaries> primaries;
  // Radiance PIXASPECT (pixel height/width); EXR's pixelAspectRatio is its inverse.
  double pixel_aspect = 1.0;
};

// Largest finite half; brighter values are clamped to it rather than becoming
// infinity (light sources in renderings exceed it easily: use float for those).
constexpr float kHalfMax = 65504.f;

// Encodes the layers (at least one; all of width*height) into an EXR file in
// memory, ZIP compressed. Throws FormatError for bad arguments (sizes, duplicate
// or empty channel names).
std::vector<uint8_t> encodeExr(int width, int height, const std::vector<ExrLayer>& layers,
                               const std::vector<ExrChannel>& channels = {},
                               const ExrWriteOptions& options = {});

// encodeExr() then writeFileAtomically(): no partial file on failure; "-" is stdout.
void writeExrFile(const std::string& path, int width, int height,
                  const std::vector<ExrLayer>& layers, const std::vector<ExrChannel>& channels = {},
                  const ExrWriteOptions& options = {});

struct ExrImage {
  int width = 0, height = 0;
  LargeBuffer<Color> pixels;  // row 0 at the top (the data window's top row)
  ExrPixelType stored_type = ExrPixelType::kFloat;  // of the layer's R channel
  std::optional<Primaries> primaries;               // the chromaticities attribute
  double pixel_aspect = 1.0;                        // Radiance sense (height/width)
  std::vector<std::string> channel_names;           // every channel in the file
};

// Decodes an EXR file held in memory; `name` is used in error messages. Reads
// the RGB of `layer` ("" = plain R, G, B). A layer with only a Y channel (a
// grey picture) is read as R = G = B = Y. Throws FormatError naming the file
// for corrupt data or missing channels.
ExrImage decodeExr(const std::vector<uint8_t>& bytes, const std::string& name,
                   const std::string& layer = "");
// Reads a file ("-" is stdin) and decodes it.
ExrImage readExrFile(const std::string& path, const std::string& layer = "");

// One channel of the file by its full name, as floats. Throws FormatError if absent.
std::vector<float> decodeExrChannel(const std::vector<uint8_t>& bytes, const std::string& name,
                                    const std::string& channel);

// The RGB layer names present ("" for plain R, G, B), in channel-name order.
std::vector<std::string> exrRgbLayers(const std::vector<std::string>& channel_names);

}  // namespace rad

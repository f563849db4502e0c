#pragma once
// Component-based adaptive sampling (the paper's §3.4, capict).
//
// Pass 0 traces one primary ray per grid cell for its material coefficients,
// which compositing needs at every cell (cheap: one ray a cell). The later
// passes launch their component rays from a cell's first hit, which they
// make again by re-tracing its primary ray (the same hit, bit for bit).
// Pass 1 samples the direct pass (direct light, emission, mirror reflection,
// glass transmission: the non-breakable components) adaptively, as apict does,
// plus, where the picture has breakable components, AdaptiveTest's surface
// regions and edge samples (without any, the test is exactly apict's).
// Pass 2 samples each breakable component (indirect diffuse, indirect
// specular, indirect glossy, glass reflection) adaptively with its own
// spacing and threshold, on the component's incoming light, i.e. its radiance
// divided by the cell's material coefficient: interpolated light multiplied
// by each cell's own coefficient keeps colour edges sharp (Fig. 4b). Cells a
// pass traced keep their exact radiance, so with every spacing 1 the
// composite equals tpict's picture bit for bit.
#include <array>
#include <string>
#include <vector>

#include "engine/sampling/image_render.h"
#include "engine/shading/components.h"
#include "engine/tracer.h"
#include "rad/color.h"
#include "rad/large_buffer.h"

namespace engine {

struct BufferSampling {
  int spacing = 4;         // cells between traced corners
  double threshold = 0.05; // relative difference that forces sampling (-pt's sense)
};
// Buffers are indexed by BufferId, in compositing order (components.h).

struct ComponentSamplerOptions {
  // Per buffer; the direct pass takes -ps/-pt.
  std::array<BufferSampling, kBufferCount> sampling{};
  // false: only the direct buffer and the composite are kept (the others
  // are added to the composite as they are made), which saves a
  // picture-sized buffer per breakable component when no component output
  // is asked for.
  bool keep_buffers = true;
  // true: keep each breakable component's incoming light as its pass left it
  // (ComponentBuffers::light), for capict -oe's light.NAME layers and the
  // contact sheet made from them.
  bool keep_light = false;
  // k > 0: every pass's test is noise-aware (adaptiveSample): corners must
  // differ by more than k standard deviations of the Monte Carlo noise the
  // tracer reports for them (ComponentSample::variance), so that -aa 0's
  // noise alone does not force sampling. 0: off (the default).
  double noise_multiplier = 0.0;
};

// The defaults of the component table (kComponentTable) for every buffer.
ComponentSamplerOptions defaultComponentSampling();

struct ComponentBuffers {
  int width = 0, height = 0;
  std::array<rad::LargeBuffer<rad::Color>, kBufferCount> radiance;  // row 0 at the top (see keep_buffers)
  std::array<std::vector<std::uint8_t>, kBufferCount> sampled;      // 1 where the pass traced the cell
  std::array<std::size_t, kBufferCount> samples{};                  // cells traced per buffer
  // With keep_light, per breakable buffer: the incoming light (radiance over
  // the cell's coefficient), traced or interpolated; 0 where the cell's
  // material lacks the component. Empty for the direct buffer.
  std::array<rad::LargeBuffer<rad::Color>, kBufferCount> light;
  rad::LargeBuffer<rad::Color> composite;                           // sum of the buffers in order
  // Wall-clock seconds: [0] pass 0 (every cell's coefficients), [1 + b] the
  // pass of buffer b, with its share of compositing (0: not run).
  std::array<double, kBufferCount + 1> pass_seconds{};
};

ComponentBuffers sampleComponents(const ComponentTracer& tracer, const ImageSetup& image,
                                  const ComponentSamplerOptions& options);

}  // namespace engine

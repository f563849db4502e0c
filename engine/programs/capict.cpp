// capict: component-based adaptive sampling (the paper's §3.4). Each material
// component gets its own buffer, adaptive spacing and threshold; the composite
// goes to stdout like rpict's picture, the buffers optionally to files.
// Usage: capict [rpict options] [capict options] scene.rad ... > picture.hdr
//
// Its own options (listed by --help and -defaults): a spacing and a threshold
// for each breakable component (from the component table,
// engine/shading/components.h), -pn, and the component outputs -oc, -oe, -om.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "engine/sampling/component_sampler.h"
#include "engine/shell/interrupts.h"
#include "engine/shell/picture_output.h"
#include "engine/shell/render_session.h"
#include "rad/byte_io.h"
#include "rad/error.h"
#include "rad/options.h"
#include "rad/exr.h"
#include "rad/picture.h"

namespace {

// SIGINT, SIGTERM, SIGHUP: the handler only records the signal; the render
// polls it (engine/sampling/cancel.h). A second signal ends the process at once.
engine::CancelFlag interrupted{0};  // the one global: a signal handler has no other way out
void onInterrupt(int signal_number) {
  if (interrupted.exchange(signal_number) != 0) _exit(engine::kExitSignal);
}

struct CapictOptions {
  engine::ComponentSamplerOptions sampling = engine::defaultComponentSampling();
  std::string components_prefix, exr_path, sample_maps_prefix;
};

void addCapictOptions(rad::OptionParser& p, CapictOptions& o) {
  for (const engine::ComponentInfo& c : engine::kComponentTable) {
    if (!c.breakable) continue;  // the direct pass takes rpict's -ps/-pt
    engine::BufferSampling& s = o.sampling.sampling[engine::index(c.buffer)];
    p.addInt(c.spacing_option, &s.spacing, std::string(c.description) + " sample spacing");
    p.addReal(c.threshold_option, &s.threshold, std::string(c.description) + " sample threshold");
  }
  p.addReal("-pn", &o.sampling.noise_multiplier, "noise allowance (standard deviations, 0 off)");
  p.addString("-oc", &o.components_prefix, "component buffers as prefix_NAME.hdr");
  p.addString("-oe", &o.exr_path, "OpenEXR with a layer per component buffer");
  p.addString("-om", &o.sample_maps_prefix, "sample maps as prefix_NAME_samples.hdr");
}

std::vector<uint8_t> pictureBytes(const rad::Header& header, int w, int h,
                                  const rad::LargeBuffer<rad::Color>& pixels) {
  rad::Picture pic;
  pic.width = w, pic.height = h;
  pic.pixels = pixels;
  return rad::encodePicture(pic, header);
}

// --help: the option lines of the breakable components and the buffer
// names come from the component table.
std::string usage() {
  std::string direct_pass;
  for (const engine::ComponentInfo& c : engine::kComponentTable)
    if (!c.breakable) direct_pass += std::string(direct_pass.empty() ? "" : ", ") + c.description;
  std::string text =
      "capict: component-based adaptive sampling.\n"
      "usage: capict [rpict options] [capict options] scene.rad ... > picture.hdr\n"
      "Pass 1 samples the direct pass (" + direct_pass + ")\n"
      "adaptively with -ps/-pt; pass 2 samples each breakable component on its\n"
      "incoming light with its own spacing and threshold, and multiplies by each\n"
      "cell's own material coefficient. Every spacing 1 gives tpict's picture.\n"
      "A component's threshold is relative to the larger of the component and the\n"
      "cell's direct pass (as -pt judges apict's total), so a weak component is only\n"
      "refined where its differences are a visible share of the pixel.\n";
  for (const engine::ComponentInfo& c : engine::kComponentTable) {
    if (!c.breakable) continue;
    char line[160];
    std::snprintf(line, sizeof line, "  %s N %s f   %-*s(default %d, %g)\n", c.spacing_option, c.threshold_option,
                  19, c.description, c.default_spacing, c.default_threshold);
    text += line;
  }
  text +=
      "  -pn k           noise-aware tests: corners must also differ by more than k\n"
      "                  standard deviations of their Monte Carlo noise (-aa 0's\n"
      "                  ambient estimates); 0 (default) off. Try -pn 3 at -aa 0.\n"
      "  -oc prefix      write each buffer as prefix_NAME.hdr (they sum to the composite)\n"
      "  -oe file.exr    write one EXR: composite, one layer per buffer, light.NAME (a\n"
      "                  breakable buffer's light before the material), samples.NAME maps\n"
      "  -om prefix      write sample maps prefix_NAME_samples.hdr (1 traced, 0 interpolated)\n"
      "Buffers:";
  for (int b = 0; b < engine::kBufferCount; ++b)
    text += std::string(b ? ", " : " ") + std::string(engine::bufferName(static_cast<engine::BufferId>(b)));
  text +=
      ".\n"
      "capict -defaults lists every option with its value; -n N sets the thread count.\n";
  return text;
}

// Samples the components and writes the composite (and the component
// outputs asked for).
void render(engine::RenderSession& session, CapictOptions& opts) {
  const engine::PictureOptions& pic = session.command().picture;
  const engine::ImageSetup& image = session.image();
  opts.sampling.keep_buffers = !opts.components_prefix.empty() || !opts.exr_path.empty();
  opts.sampling.keep_light = !opts.exr_path.empty();
  // Every pass's tiles stop at a signal (cancel.h).
  const engine::CancellableTracer tracer(session.tracer(), session.cancel());
  const engine::ComponentBuffers buffers = engine::sampleComponents(tracer, image, opts.sampling);
  if (pic.report_interval_s > 0) {
    // With -t, where the time went: what bench figures and -ps/-pt tuning need.
    const double cells = static_cast<double>(image.xres) * image.yres;
    std::fprintf(stderr, "capict: pass 0 (every cell's coefficients): %.2f s\n", buffers.pass_seconds[0]);
    for (int b = 0; b < engine::kBufferCount; ++b)
      if (buffers.pass_seconds[1 + b] > 0)
        std::fprintf(stderr, "capict: %s pass: %zu cells traced (%.1f%%), %.2f s\n",
                     std::string(engine::bufferName(static_cast<engine::BufferId>(b))).c_str(), buffers.samples[b],
                     100.0 * buffers.samples[b] / cells, buffers.pass_seconds[1 + b]);
  }

  // The component files first, each complete or not at all.
  const rad::Header header = session.outputHeader();
  if (!opts.components_prefix.empty() || !opts.sample_maps_prefix.empty()) {
    for (int b = 0; b < engine::kBufferCount; ++b) {
      const std::string name(engine::bufferName(static_cast<engine::BufferId>(b)));
      rad::Header h = header;
      h.lines.insert(h.lines.end() - 1, std::string("CAPICT_BUFFER= ") + name);
      if (!opts.components_prefix.empty())
        rad::writeFileAtomically(opts.components_prefix + "_" + name + ".hdr",
                                 pictureBytes(h, image.xres, image.yres, buffers.radiance[b]));
      if (!opts.sample_maps_prefix.empty()) {
        rad::LargeBuffer<rad::Color> map(buffers.sampled[b].size());
        for (size_t i = 0; i < map.size(); ++i) {
          const float v = buffers.sampled[b][i] ? 1.f : 0.f;
          map[i] = rad::Color(v, v, v);
        }
        rad::writeFileAtomically(opts.sample_maps_prefix + "_" + name + "_samples.hdr",
                                 pictureBytes(h, image.xres, image.yres, map));
      }
    }
  }
  if (!opts.exr_path.empty()) {
    std::vector<rad::ExrLayer> layers{{"", buffers.composite}};
    for (int b = 0; b < engine::kBufferCount; ++b)
      layers.push_back({std::string(engine::bufferName(static_cast<engine::BufferId>(b))), buffers.radiance[b]});
    // Each breakable component's light before the material (what its pass
    // interpolated), as the paper's Fig. 4 shows it.
    for (int b = 0; b < engine::kBufferCount; ++b)
      if (!buffers.light[b].empty())
        layers.push_back({"light." + std::string(engine::bufferName(static_cast<engine::BufferId>(b))),
                          buffers.light[b]});
    std::vector<std::vector<float>> maps(engine::kBufferCount);
    std::vector<std::string> names(engine::kBufferCount);
    std::vector<rad::ExrChannel> channels;
    for (int b = 0; b < engine::kBufferCount; ++b) {
      names[b] = "samples." + std::string(engine::bufferName(static_cast<engine::BufferId>(b)));
      maps[b].assign(buffers.sampled[b].begin(), buffers.sampled[b].end());
      channels.push_back({names[b], maps[b]});
    }
    rad::writeExrFile(opts.exr_path, image.xres, image.yres, layers, channels);
  }

  // As apict's, the composite is whole before any row is written; -r/-ro
  // sample every pass again and write the rows still missing (the
  // component files are written whole each time).
  session.writePicture([&](int begin, int end, rad::Color* out, float* depth) {
    std::memcpy(out, buffers.composite.data() + static_cast<size_t>(begin) * image.xres,
                sizeof(rad::Color) * static_cast<size_t>(end - begin) * image.xres);
    if (depth) engine::primaryDepthRows(session.tracer(), image, begin, end, depth);
  });
}

}  // namespace

int main(int argc, char** argv) {
  engine::installInterruptHandler(onInterrupt);
  CapictOptions opts;
  engine::RendererProgram program;
  program.usage = usage();
  program.options = [&](rad::OptionParser& p) { addCapictOptions(p, opts); };
  program.validate = [&](const engine::RenderCommand& cmd) {
    opts.sampling.sampling[engine::index(engine::BufferId::direct)] = {cmd.picture.sample_spacing,
                                                                       cmd.picture.sample_threshold};
    for (const auto& s : opts.sampling.sampling)
      if (s.spacing < 1) throw rad::FormatError("sample spacings must be at least 1");
    if (!(opts.sampling.noise_multiplier >= 0)) throw rad::FormatError("-pn must be 0 or more");
  };
  program.render = [&](engine::RenderSession& session) { render(session, opts); };
  // The process environment is read here only, and passed down.
  return engine::runRenderer(argc, argv, rad::environmentLookup(environ), program, &interrupted);
}

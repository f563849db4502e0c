#include "engine/shell/render_command.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "engine/shading/components.h"
#include "rad/error.h"

namespace engine {

// rpict's -ps/-pt defaults are the direct pass's in the component table.
static_assert(PictureOptions{}.sample_spacing == componentInfo(ComponentId::direct).default_spacing);
static_assert(PictureOptions{}.sample_threshold == componentInfo(ComponentId::direct).default_threshold);

namespace {

// Options rpict lists that the engine does not implement yet: they appear in
// -defaults with rpict's default, and a different value is refused rather
// than silently ignored.
struct Unsupported {
  double pixel_motion = 0.0;       // -pm
  double pixel_dof = 0.0;          // -pd
};

// The global medium's options, checked once parsed.
struct MediumOptions {
  double extinction[3] = {0, 0, 0};  // -me
  double albedo[3] = {0, 0, 0};      // -ma
};

rad::OptionEntry flag(const std::string& name, std::function<void()> set, std::function<bool()> is_set,
                      const std::string& comment) {
  rad::OptionEntry e;
  e.name = name;
  e.apply = [set](std::span<const std::string>) {
    set();
    return 0;
  };
  e.defaults = [=]() -> std::optional<rad::DefaultsLine> {
    if (!is_set()) return std::nullopt;
    return rad::DefaultsLine{name, comment, 4};
  };
  return e;
}

// rpict's -ae/-ai (a modifier name) and -aE/-aI (a file of names): one
// list, of modifiers excluded from the ambient calculation or of the only
// ones included; switching between the two starts the list afresh. Files
// are found along `raypath` (read when the option is applied), as rpict
// finds them.
rad::OptionEntry ambientList(const std::string& name, bool include, bool from_file, RenderOptions& ro,
                             const std::string& raypath) {
  rad::OptionEntry e;
  e.name = name;
  e.apply = [=, &ro, &raypath](std::span<const std::string> words) {
    if (words.size() < 2) return -1;
    const auto kind = include ? RenderOptions::AmbientSet::include : RenderOptions::AmbientSet::exclude;
    if (ro.ambient_set != kind) ro.ambient_set_names.clear();
    ro.ambient_set = kind;
    std::vector<std::string>& list = ro.ambient_set_names;
    if (!from_file) {
      list.push_back(words[1]);
      return 1;
    }
    const std::string what = std::string("ambient ") + (include ? "include" : "exclude") + " file";
    const std::optional<std::string> path = rad::findOnRaypath(words[1], raypath);
    if (!path) throw rad::IoError(rad::FileLoc{words[1]}, "cannot find " + what);
    std::ifstream in(*path);
    if (!in) throw rad::IoError(rad::FileLoc{words[1]}, "cannot open " + what + ": " + std::strerror(errno));
    for (std::string word; in >> word;) list.push_back(word);
    return 1;
  };
  return e;  // not listed by -defaults, as in rpict
}

// A file-name option with no -defaults line (rpict lists none of -z -e -r -ro).
rad::OptionEntry fileOption(const std::string& name, std::function<void(const std::string&)> set) {
  rad::OptionEntry e;
  e.name = name;
  e.apply = [set](std::span<const std::string> words) {
    if (words.size() < 2) return -1;
    set(words[1]);
    return 1;
  };
  return e;
}

}  // namespace

std::string programName(const std::vector<std::string>& argv) {
  if (argv.empty()) return "tpict";
  const auto slash = argv[0].rfind('/');
  return slash == std::string::npos ? argv[0] : argv[0].substr(slash + 1);
}

RenderCommand parseRenderCommand(const std::vector<std::string>& argv, const ExtraOptions& extra,
                                 const rad::EnvironmentLookup& environment) {
  const std::string program = programName(argv);

  RenderCommand cmd;
  PictureOptions& pic = cmd.picture;
  RenderOptions& ro = cmd.render;
  Unsupported unsupported;
  MediumOptions medium;
  double av[3] = {0, 0, 0};

  rad::OptionParser p(program);
  rad::addViewOptions(p, cmd.view);
  p.addInt("-x", &pic.x_max_pixels, "x resolution");
  p.addInt("-y", &pic.y_max_pixels, "y resolution");
  p.add(flag("-pRGB", [&] { pic.output_xyz = false; }, [&] { return !pic.output_xyz; },
             "standard RGB color output"));
  p.add(flag("-pXYZ", [&] { pic.output_xyz = true; }, [&] { return pic.output_xyz; },
             "CIE XYZ color output"));
  p.addReal("-pa", &pic.pixel_aspect, "pixel aspect ratio");
  p.addReal("-pj", &pic.pixel_jitter, "pixel jitter");
  p.addReal("-pm", &unsupported.pixel_motion, "pixel motion");
  p.addReal("-pd", &unsupported.pixel_dof, "pixel depth-of-field");
  p.addInt("-ps", &pic.sample_spacing, "pixel sample");
  p.addReal("-pt", &pic.sample_threshold, "pixel threshold");
  p.addInt("-t", &pic.report_interval_s, "time between reports");
  p.addToggle("-w", &pic.warnings, "warning messages on", "warning messages off");
  p.addToggle("-i", &ro.irradiance, "irradiance calculation on", "irradiance calculation off");
  p.addToggle("-u", &ro.uncorrelated, "uncorrelated random sampling",
              "correlated quasi-Monte Carlo sampling");
  p.addToggle("-bv", &ro.back_faces_visible, "back face visibility on", "back face visibility off");
  p.addReal("-dt", &ro.shadow_threshold, "direct threshold");
  p.addReal("-dc", &ro.shadow_certainty, "direct certainty");
  p.addReal("-dj", &ro.source_jitter, "direct jitter");
  p.addReal("-ds", &ro.source_subdivision, "direct sampling");
  p.addInt("-dr", &ro.virtual_relays, "direct relays");
  p.addInt("-dp", &ro.virtual_pretest_per_sr, "direct pretest density");
  p.addToggle("-dv", &ro.sources_visible, "direct visibility on", "direct visibility off");
  p.addReal("-ss", &ro.specular_sampling, "specular sampling");
  p.addReal("-st", &ro.specular_threshold, "specular threshold");
  p.addReals("-av", std::span<double>(av, 3), "ambient value");
  p.addInt("-aw", &ro.ambient_value_weight, "ambient value weight");
  p.addInt("-ab", &ro.ambient_bounces, "ambient bounces");
  p.addReal("-aa", &ro.ambient_accuracy, "ambient accuracy");
  p.addInt("-ar", &ro.ambient_resolution, "ambient resolution");
  p.addInt("-ad", &ro.ambient_divisions, "ambient divisions");
  p.addInt("-as", &ro.ambient_supersamples, "ambient super-samples");
  p.addString("-af", &ro.ambient_file, "ambient file");
  p.addToggle("-ao", &ro.ambient_ordered_fill, "ambient fill in fixed order",
              "ambient fill in thread order");
  p.add(ambientList("-ae", false, false, ro, cmd.raypath));
  p.add(ambientList("-aE", false, true, ro, cmd.raypath));
  p.add(ambientList("-ai", true, false, ro, cmd.raypath));
  p.add(ambientList("-aI", true, true, ro, cmd.raypath));
  p.addReals("-me", std::span<double>(medium.extinction, 3), "mist extinction coefficient", "%.2e");
  p.addReals("-ma", std::span<double>(medium.albedo, 3), "mist scattering albedo");
  p.addReal("-mg", &ro.medium_eccentricity, "mist scattering eccentricity");
  p.addReal("-ms", &ro.medium_sampling, "mist sampling distance");
  p.addInt("-lr", &ro.max_reflections, "limit reflection");
  p.addReal("-lw", &ro.min_weight, "limit weight", "%.2e");
  p.addInt("-n", &pic.threads, "worker threads (0: all cores)");
  SideFiles& files = cmd.files;
  p.add(fileOption("-z", [&files](const std::string& f) { files.depth_file = f; }));
  p.add(fileOption("-e", [&files](const std::string& f) { files.error_file = f; }));
  p.add(fileOption("-r", [&files](const std::string& f) { files.recover_file = f, files.recover_in_place = false; }));
  p.add(fileOption("-ro", [&files](const std::string& f) { files.recover_file = f, files.recover_in_place = true; }));
  if (extra) extra(p);

  if (environment) cmd.raypath = environment("RAYPATH").value_or(cmd.raypath);
  const rad::ParsedCommandLine parsed = p.parse(argv, environment);
  cmd.request = parsed.request;
  cmd.defaults_text = p.defaultsText();
  cmd.header_words = parsed.options;
  cmd.scene_files = parsed.operands;
  ro.ambient_value = rad::Color(static_cast<float>(av[0]), static_cast<float>(av[1]),
                                static_cast<float>(av[2]));

  auto refuse = [](const char* option) {
    throw rad::FormatError(std::string("option ") + option + " not supported yet");
  };
  if (unsupported.pixel_motion != 0) refuse("-pm");
  if (unsupported.pixel_dof != 0) refuse("-pd");
  for (int i = 0; i < 3; ++i) {
    if (!(medium.extinction[i] >= 0)) throw rad::FormatError("-me: negative extinction coefficient");
    if (!(medium.albedo[i] >= 0 && medium.albedo[i] <= 1)) throw rad::FormatError("-ma: albedo outside 0..1");
  }
  if (!(ro.medium_eccentricity > -1 && ro.medium_eccentricity <= 1))
    throw rad::FormatError("-mg: eccentricity outside (-1, 1]");
  if (!(ro.medium_sampling >= 0)) throw rad::FormatError("-ms: negative sampling distance");
  ro.medium_extinction = rad::Color(static_cast<float>(medium.extinction[0]), static_cast<float>(medium.extinction[1]),
                                    static_cast<float>(medium.extinction[2]));
  ro.medium_albedo = rad::Color(static_cast<float>(medium.albedo[0]), static_cast<float>(medium.albedo[1]),
                                static_cast<float>(medium.albedo[2]));
  if (pic.x_max_pixels <= 0 || pic.y_max_pixels <= 0)
    throw rad::FormatError("-x and -y must be positive");
  if (pic.x_max_pixels > 1 << 15 || pic.y_max_pixels > 1 << 15)
    throw rad::FormatError("-x and -y must be at most 32768");
  if (pic.threads < 0) throw rad::FormatError("-n must be 0 (all cores) or positive");
  return cmd;
}

}  // namespace engine

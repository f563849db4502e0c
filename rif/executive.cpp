#include "rif/executive.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "rif/render_options.h"
#include "rif/views.h"
#include "rif/words.h"

namespace rif {
namespace {

constexpr double kTiny = 1e-6;
constexpr const char* kOvertureOutput = "/dev/null";

bool isSeparator(char c) { return c == '/'; }

// The name with `c` before its suffix (rad's newfname: t.oct -> t0.oct).
std::string insertBeforeSuffix(const std::string& name, char c) {
  std::size_t suffix = std::string::npos;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '.') suffix = i;
    else if (isSeparator(name[i])) suffix = std::string::npos;
  }
  if (suffix == std::string::npos) suffix = name.size();
  return name.substr(0, suffix) + c + name.substr(suffix);
}

class Executive {
 public:
  Executive(Variables& vars, const RunSettings& settings, const Host& host)
      : vars_(vars), settings_(settings), host_(host), renderer_(settings.renderer) {}

  void run() {
    checkFiles();
    setDefaults();
    checkSettings(vars_);
    checkViews();
    if (settings_.show_variables) host_.output(printVariables(vars_));
    buildOctree();
    checkAmbientFile();
    RenderOptions ro = renderOptions(vars_, cubeSize(), renderer_, settings_.renderer_given);
    transferOptions(ro.render);
    render(ro);
  }

 private:
  std::int64_t checkLast(Var v) {
    if (!vars_.defined(v)) return 0;
    std::int64_t last = 0;
    for (const std::string& f : fileWords(vars_.value(v))) {
      if (!f.empty() && (f[0] == '!' || (f[0] == '\\' && f.size() > 1 && f[1] == '!'))) {
        last = std::max<std::int64_t>(last, 1);
        continue;
      }
      const std::int64_t d = host_.file_date(f);
      if (d == 0) {
        const std::string reason = "cannot find file '" + f + "'";
        if (const auto loc = vars_.where(v)) throw rad::FormatError(*loc, reason);
        throw rad::FormatError(reason);
      }
      last = std::max(last, d);
    }
    return last;
  }

  void checkFiles() {
    if (!vars_.defined(Var::kOctree)) {
      vars_.set(Var::kOctree, rootName(settings_.rif_name) + ".oct");
    } else if (vars_.value(Var::kOctree)[0] == '!') {
      throw rad::FormatError(std::string("illegal '") + varInfo(Var::kOctree).name + "' specification");
    }
    octree_ = vars_.value(Var::kOctree);
    octree_date_ = host_.file_date(octree_);
    if (vars_.defined(Var::kIllum)) {
      oct0_ = insertBeforeSuffix(octree_, '0');
      oct1_ = insertBeforeSuffix(octree_, '1');
      oct0_date_ = host_.file_date(oct0_);
      oct1_date_ = host_.file_date(oct1_);
      with_illum_ = true;
    } else {
      oct0_ = oct1_ = octree_;
    }
    scene_date_ = checkLast(Var::kScene);
    if (scene_date_ != 0) scene_date_ = std::max(scene_date_, checkLast(Var::kObjects));
    illum_date_ = checkLast(Var::kIllum);
    if (octree_date_ == 0 && scene_date_ == 0 && illum_date_ == 0)
      throw rad::FormatError("need 'OCTREE' or 'scene' or 'illum'");
    for (const Var v : {Var::kPgMap, Var::kPcMap})
      if (vars_.defined(v) && skipWords(vars_.value(v), 1).empty())
        throw rad::FormatError(std::string("'") + varInfo(v).name + "' missing # photons argument");
    material_date_ = checkLast(Var::kMaterials);
  }

  // The octree cube (rad's getoctcube): from the scene's bounds when only
  // showing commands and the octree is out of date, else from the octree,
  // built first.
  const Cube& cube() {
    if (cube_) return *cube_;
    if (settings_.dry_run && host_.file_date(oct1_) < std::max(scene_date_, illum_date_)) {
      const Bounds b = host_.scene_bounds(fileWords(vars_.value(vars_.defined(Var::kScene) ? Var::kScene : Var::kIllum)));
      double size = 0;
      for (int i = 0; i < 3; ++i) size = std::max(size, b[2 * i + 1] - b[2 * i]);
      Cube c{};
      for (int i = 0; i < 3; ++i) c[i] = (b[2 * i + 1] + b[2 * i] - size) * .5;
      c[3] = size;
      cube_ = c;
    } else {
      buildOctree();
      cube_ = host_.octree_cube(oct1_);
    }
    return *cube_;
  }
  double cubeSize() { return cube()[3]; }

  void setDefaults() {
    if (!vars_.defined(Var::kZone)) {
      const Cube& c = cube();
      std::string z = "E";
      for (int i = 0; i < 3; ++i) z += format(" %g", c[i]) + format(" %g", c[i] + c[3]);
      vars_.set(Var::kZone, z);
    }
    if (!vars_.defined(Var::kEyeSep)) {
      double org[3], lim[3];
      if (std::sscanf(vars_.value(Var::kZone).c_str(), "%*s %lf %lf %lf %lf %lf %lf", &org[0], &lim[0], &org[1],
                      &lim[1], &org[2], &lim[2]) != 6)
        throw badValue(vars_, Var::kZone);
      vars_.set(Var::kEyeSep, format("%f", 0.01 * (lim[0] - org[0] + lim[1] - org[1] + lim[2] - org[2])));
    }
    const std::pair<Var, const char*> defaults[] = {
        {Var::kIndirect, "0"}, {Var::kQuality, "L"}, {Var::kResolution, "512"},
        {Var::kPicture, nullptr}, {Var::kViews, "X"}, {Var::kDetail, "M"},
        {Var::kPenumbras, "F"}, {Var::kVariability, "L"}};
    for (const auto& [v, value] : defaults)
      if (!vars_.defined(v)) vars_.set(v, value != nullptr ? std::string(value) : rootName(settings_.rif_name));
  }

  // Every view's options (a bad UP or ZONE), and -v's view, before any step.
  void checkViews() {
    const int count = static_cast<int>(vars_.assignments(Var::kViews).size());
    int found = 0;
    for (int n = 0; n <= count; ++n)
      if (selectView(vars_, settings_.view, n)) ++found;
    if (found == 0 && settings_.view) throw rad::FormatError("no view '" + *settings_.view + "'");
  }

  void perform(const Step& s, const std::string& failure, const std::vector<std::string>& discard = {}) {
    if (host_.perform(s) != 0) {
      for (const std::string& f : discard) host_.perform(Step{StepKind::kDiscard, "", f, ""});
      throw rad::FormatError(failure);
    }
  }
  void command(const std::string& text, const std::string& failure, const std::vector<std::string>& discard = {}) {
    perform(Step{StepKind::kCommand, text, "", ""}, failure, discard);
  }
  void touch(const std::string& f) { host_.perform(Step{StepKind::kTouch, "touch " + f, f, ""}); }
  void remove(const std::string& f) { host_.perform(Step{StepKind::kRemove, "rm -f " + f, f, ""}); }

  void buildOctree() {
    if (octree_done_) return;
    octree_done_ = true;
    std::string oconv = "oconv";
    const std::string ocopts = oconvOptions(vars_, oconv);
    const std::string materials = vars_.defined(Var::kMaterials) ? " " + vars_.value(Var::kMaterials) : "";
    if (octree_date_ < scene_date_) {
      if (settings_.touch_only && octree_date_ != 0) {
        touch(octree_);
      } else {
        command(oconv + ocopts + materials + " " + vars_.value(Var::kScene) + " > " + octree_,
                "error generating octree (" + octree_ + " removed)", {octree_});
      }
      octree_date_ = std::max(host_.now(), scene_date_);
    }
    if (!with_illum_) oct1_date_ = std::max(octree_date_, material_date_);
    if (oct1_date_ >= octree_date_ && oct1_date_ >= material_date_ && oct1_date_ >= illum_date_) return;
    const std::string& illum = vars_.value(Var::kIllum);
    if (oct0_date_ < scene_date_ || oct0_date_ < illum_date_) {
      if (settings_.touch_only && (oct0_date_ != 0 || oct1_date_ != 0)) {
        if (oct0_date_ != 0) touch(oct0_);
      } else {
        const std::string base = octree_date_ != 0 ? " -i " + octree_ : materials;
        command(oconv + ocopts + base + " " + illum + " > " + oct0_,
                "error generating octree (" + oct0_ + " removed)", {oct0_});
      }
      oct0_date_ = std::max({host_.now(), octree_date_, illum_date_});
    }
    if (settings_.touch_only && oct1_date_ != 0) {
      touch(oct1_);
    } else {
      std::string mkillum = "mkillum";
      const std::string mkopts = mkillumOptions(vars_, settings_.processes, mkillum);
      const std::string temp = host_.temp_name();
      command(mkillum + mkopts + " " + oct0_ + " \"<\" " + illum + " > " + temp, "error running " + mkillum,
              {temp});
      remove(oct0_);
      const std::string base = octree_date_ != 0 ? " -i " + octree_ : materials;
      command(oconv + ocopts + " -f" + base + " " + temp + " > " + oct1_,
              "error generating octree (" + oct1_ + " removed)", {oct1_, temp});
      remove(temp);
    }
    oct1_date_ = std::max(host_.now(), oct0_date_);
  }

  void checkAmbientFile() {
    if (!vars_.defined(Var::kAmbFile)) return;
    const std::string& amb = vars_.value(Var::kAmbFile);
    const std::int64_t d = host_.file_date(amb);
    if (d == 0 || oct1_date_ <= d) return;
    if (settings_.touch_only)
      touch(amb);
    else
      remove(amb);
  }

  // OPTFILE: the rendering options go to the file, one option a line, and the
  // commands read them with @file.
  void transferOptions(std::string& ro) {
    if (ro.size() < 2 || !vars_.defined(Var::kOptFile)) return;
    std::string text;
    for (std::size_t i = 1; i < ro.size(); ++i) {
      const bool option_next = i + 1 < ro.size() && (ro[i + 1] == '@' ||
                               (ro[i + 1] == '-' && i + 2 < ro.size() && std::isalpha(static_cast<unsigned char>(ro[i + 2]))));
      text.push_back(isBlank(ro[i]) && option_next ? '\n' : ro[i]);
    }
    text.push_back('\n');
    host_.write_file(vars_.value(Var::kOptFile), text);
    ro = " @" + vars_.value(Var::kOptFile);
  }

  void render(const RenderOptions& ro) {
    std::string pfilt = "pfilt";
    const std::string pfopts = pfiltOptions(vars_, pfilt);
    const Resolution res = resolution(vars_);
    std::string rep = reportOptions(vars_);
    if (settings_.processes > 1 && isOurRenderer(renderer_)) rep = formatInt(" -n %d", settings_.processes) + rep;
    const std::string& opts = ro.render;
    const std::string& po = ro.picture;
    const std::string picture = vars_.value(Var::kPicture);
    const std::string raw_root = vars_.defined(Var::kRawFile) ? vars_.value(Var::kRawFile) : picture;
    for (int n = 0;; ++n) {
      const std::optional<SelectedView> view = selectView(vars_, settings_.view, n);
      if (!view) break;
      const std::string& vs = view->name;
      const std::string& vw = view->options;
      const std::string picfile = picture + "_" + vs + ".hdr";
      const std::string zopt = vars_.defined(Var::kZFile) ? " -z " + vars_.value(Var::kZFile) + "_" + vs + ".zbf" : "";
      const std::int64_t pic_date = host_.file_date(picfile);
      if (pic_date >= oct1_date_) continue;
      const std::string rawfile = raw_root + "_" + vs + ".unf";
      const std::int64_t raw_date = host_.file_date(rawfile);
      if (settings_.touch_only) {
        if (raw_date != 0) {
          if (raw_date < oct1_date_) touch(rawfile);
        } else if (pic_date != 0 && pic_date < oct1_date_) {
          touch(picfile);
        }
        continue;
      }
      const std::string failure = "error rendering view " + vs;
      if (raw_date >= oct1_date_) {  // an interrupted render: continue it
        command(renderer_ + rep + opts + po + zopt + " -ro " + rawfile + " " + oct1_, failure);
      } else {
        if (ro.overture != 0)
          command(renderer_ + rep + " " + vw + opts + po + " -x 64 -y 64 -ps 1 " + oct1_ + " > " + kOvertureOutput,
                  "error in overture for view " + vs);
        command(renderer_ + rep + " " + vw + " " + res.options + opts + po + zopt + " " + oct1_ + " > " + rawfile,
                failure);
      }
      if (!vars_.defined(Var::kRawFile) || vars_.value(Var::kRawFile) != picture) {
        std::string cmd = pfilt + pfopts;
        if (res.multiplier > 1) cmd += formatInt(" -x /%d", res.multiplier) + formatInt(" -y /%d", res.multiplier);
        command(cmd + " " + rawfile + " > " + picfile, "error filtering view " + vs + " (" + picfile + " removed)",
                {picfile});
      }
      if (vars_.defined(Var::kRawFile)) {
        const std::string kept = vars_.value(Var::kRawFile) + "_" + vs + ".hdr";
        host_.perform(Step{StepKind::kMove, "mv " + rawfile + " " + kept, rawfile, kept});
      } else {
        remove(rawfile);
      }
    }
  }

  Variables& vars_;
  const RunSettings& settings_;
  const Host& host_;
  std::string renderer_;
  std::string octree_, oct0_, oct1_;
  bool with_illum_ = false;
  bool octree_done_ = false;
  std::int64_t octree_date_ = 0, oct0_date_ = 0, oct1_date_ = 0;
  std::int64_t scene_date_ = 0, illum_date_ = 0, material_date_ = 0;
  std::optional<Cube> cube_;
};

}  // namespace

std::string rootName(const std::string& file) {
  // A '.' counts after the last '/' and not as the first character.
  std::size_t dot = std::string::npos, sep = 0;
  for (std::size_t i = 0; i < file.size(); ++i) {
    if (isSeparator(file[i]))
      sep = i;
    else if (file[i] == '.')
      dot = i;
  }
  if (dot != std::string::npos && dot > sep) return file.substr(0, dot);
  return file;
}

bool isOurRenderer(const std::string& program) {
  const std::string base = program.substr(program.find_last_of('/') == std::string::npos ? 0 : program.find_last_of('/') + 1);
  return base == "capict" || base == "apict" || base == "tpict";
}

void runRad(Variables& vars, const RunSettings& settings, const Host& host) {
  Executive(vars, settings, host).run();
}

}  // namespace rif

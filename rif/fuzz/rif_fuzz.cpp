// libFuzzer entry for the .rif reader and everything rad derives from it:
// any text either loads, checks and runs (on a host that runs nothing) or is
// refused with FormatError; never a crash, another exception or a hang.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rad/error.h"
#include "rif/executive.h"
#include "rif/variables.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    rif::Variables vars;
    rif::loadRif(vars, text, "fuzz.rif");
    (void)rif::checkValues(vars);
    (void)rif::printVariables(vars);
    rif::Host host;
    // Every file exists and is older than the octree unless its name starts
    // with 'n' (new), so both the rebuild and the up-to-date paths run.
    host.file_date = [](const std::string& p) -> std::int64_t { return !p.empty() && p[0] == 'n' ? 300 : 100; };
    host.now = [] { return std::int64_t{1000}; };
    host.perform = [](const rif::Step& s) { return s.text.size() % 97 == 0 ? 1 : 0; };
    host.scene_bounds = [](const std::vector<std::string>&) { return rif::Bounds{0, 1, 0, 2, 0, 3}; };
    host.octree_cube = [](const std::string&) { return rif::Cube{0, 0, 0, 3}; };
    host.write_file = [](const std::string&, const std::string&) {};
    host.output = [](const std::string&) {};
    host.warn = [](const std::string&) {};
    host.temp_name = [] { return std::string("ilTEMP"); };
    rif::RunSettings settings;
    settings.rif_name = "fuzz.rif";
    settings.dry_run = size % 2 == 0;
    settings.processes = static_cast<int>(size % 3);
    rif::runRad(vars, settings, host);
  } catch (const rad::FormatError&) {
  }
  return 0;
}

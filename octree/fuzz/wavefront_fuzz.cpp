// libFuzzer entry for the OBJ reader and obj2mesh's conversion: any input
// either compiles into a mesh our .rtm reader reads back, or is refused with
// rad::FormatError; no crash, no other exception.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "octree/mesh_compile.h"
#include "octree/wavefront.h"
#include "parser/error.h"
#include "parser/mesh_file.h"
#include "parser/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const parser::Scene materials =
      parser::parseText("void plastic red 0 0 5 .7 .1 .1 0 0\nvoid plastic blue 0 0 5 .1 .1 .7 0 0\n", "mats.rad");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const octree::Wavefront model = octree::readWavefront(text, "fuzz.obj");
    octree::MeshCompileOptions options;
    options.command_line = "obj2mesh";
    // A large triangle among many splits down to the smallest cube over its
    // whole area (as real obj2mesh does, minutes at -r 16384): keep it small.
    options.resolution = 64;
    std::vector<std::string> warnings;
    const std::string mesh = octree::compileMesh(model, "fuzz.obj", materials, options, warnings);
    try {
      (void)parser::readMeshFile(std::span(reinterpret_cast<const std::uint8_t*>(mesh.data()), mesh.size()), "out.rtm");
    } catch (const parser::SceneError&) {
      std::abort();  // what we write we must read
    }
  } catch (const rad::FormatError&) {
  }
  return 0;
}

// libFuzzer entry for the .rtm reader: any input either decodes into a mesh
// whose triangles index its own vertices and materials, or is refused with
// SceneError; no crash, no other exception, no allocation beyond the input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "parser/error.h"
#include "parser/mesh_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const parser::MeshFile m = parser::readMeshFile(std::span(data, size), "fuzz.rtm");
    for (const auto& t : m.triangles) {
      for (auto v : t.vertex)
        if (v >= m.vertices.size()) std::abort();
      if (t.material >= static_cast<std::int32_t>(m.materials.size())) std::abort();
    }
    for (std::size_t k = 0; k < m.materials.size(); ++k)
      if (m.materials[k].modifier >= static_cast<std::int32_t>(k)) std::abort();
  } catch (const parser::SceneError&) {
  }
  return 0;
}

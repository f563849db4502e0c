#include "bsdf/bsdf_file.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <strings.h>
#include <string>
#include <vector>

#include "bsdf/klems.h"
#include "bsdf/tensor_tree.h"
#include "rad/byte_io.h"
#include "rad/error.h"

namespace bsdf {
namespace {

// A basis may not have more rings than Radiance's MAXLATS allows.
constexpr std::size_t kMaxRings = 46;

struct Reader {
  std::string_view xml;
  const std::string& file;

  int lineOf(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    const auto end = xml.begin() + std::min<std::ptrdiff_t>(offset, static_cast<std::ptrdiff_t>(xml.size()));
    return 1 + static_cast<int>(std::count(xml.begin(), end, '\n'));
  }
  [[noreturn]] void fail(const std::string& what, const pugi::xml_node& at = {}) const {
    throw rad::FormatError(rad::FileLoc{file, at ? lineOf(at.offset_debug()) : 0}, what);
  }
};

bool same(const char* a, const char* b) { return strcasecmp(a, b) == 0; }

// The text of a child element, trimmed ("" when absent).
std::string textOf(const pugi::xml_node& n, const char* child) {
  std::string s = n.child(child).text().get();
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

double numberOf(const Reader& r, const pugi::xml_node& n, const char* what) {
  const std::string s = textOf(n, what);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) r.fail(std::string("bad or missing ") + what, n);
  return v;
}

// load_angle_basis(): a basis the file defines (a standard name is taken as
// the standard basis).
void readBasis(const Reader& r, const pugi::xml_node& node, std::vector<AngleBasis>& bases) {
  const std::string name = textOf(node, "AngleBasisName");
  if (name.empty()) r.fail("AngleBasis without an AngleBasisName", node);
  for (const auto& b : bases)
    if (same(b.name.c_str(), name.c_str())) return;
  AngleBasis b;
  b.name = name;
  for (const pugi::xml_node block : node.children("AngleBasisBlock")) {
    if (b.rings.size() + 1 >= kMaxRings) r.fail("too many latitudes in angle basis '" + name + "'", block);
    const pugi::xml_node bounds = block.child("ThetaBounds");
    const double upper = numberOf(r, bounds, "UpperTheta");
    if (b.rings.empty()) {
      b.rings.push_back({0.0, 0});
    } else if (const double lower = numberOf(r, bounds, "LowerTheta");
               std::abs(lower / b.rings.back().theta_min - 1.0) > 1e-6) {
      r.fail("theta values disagree in angle basis '" + name + "'", block);
    }
    const double nphis = numberOf(r, block, "nPhis");
    auto& ring = b.rings.back();
    if (nphis < 1 || nphis > 100000 || nphis != std::floor(nphis) || (nphis == 1 && ring.theta_min > 1e-6))
      r.fail("illegal phi count in angle basis '" + name + "'", block);
    if (!(upper > ring.theta_min) || upper > 90.0) r.fail("bad UpperTheta in angle basis '" + name + "'", block);
    ring.nphis = static_cast<int>(nphis);
    b.count += ring.nphis;
    b.rings.push_back({upper, 0});
  }
  if (b.rings.size() < 2) r.fail("angle basis '" + name + "' has no AngleBasisBlock", node);
  if (b.rings.back().theta_min < 90.0 - 1e-6) r.fail("angle basis '" + name + "' does not reach 90 degrees", node);
  bases.push_back(std::move(b));
}

const AngleBasis& basisNamed(const Reader& r, const std::vector<AngleBasis>& bases, const pugi::xml_node& block,
                             const char* which) {
  const std::string name = textOf(block, which);
  if (name.empty()) r.fail(std::string("missing ") + which, block);
  for (const auto& b : bases)
    if (same(b.name.c_str(), name.c_str())) return b;
  r.fail(std::string("undefined ") + which + " '" + name + "'", block);
}

// The ScatteringData's numbers: whitespace or a comma between them, exactly
// incident x outgoing of them.
std::vector<float> scatteringData(const Reader& r, const pugi::xml_node& block, int ninc, int nout, bool rows) {
  const pugi::xml_node node = block.child("ScatteringData");
  const char* p = node.text().get();
  const auto total = static_cast<std::size_t>(ninc) * static_cast<std::size_t>(nout);
  // Each value takes at least two characters: refuse before allocating
  // what a short text cannot fill (a file-defined basis may be huge).
  if (total > std::char_traits<char>::length(p) / 2 + 1)
    r.fail("ScatteringData is too short for its bases (" + std::to_string(ninc) + " x " + std::to_string(nout) +
               " values)",
           node ? node : block);
  std::vector<float> values(total, 0.f);
  std::size_t n = 0;
  const auto skip = [&] {
    while (std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (*p == ',') ++p;
    while (std::isspace(static_cast<unsigned char>(*p))) ++p;
  };
  skip();
  while (*p) {
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v)) r.fail("ScatteringData: not a number", node ? node : block);
    if (n == total)
      r.fail("ScatteringData has more than the " + std::to_string(total) + " values its bases (" +
                 std::to_string(ninc) + " x " + std::to_string(nout) + ") need",
             node);
    if (v < 0) v = 0;  // Radiance does not allow negative values
    if (rows) {
      const std::size_t in = n / static_cast<std::size_t>(nout), out = n % static_cast<std::size_t>(nout);
      values[out * static_cast<std::size_t>(ninc) + in] = static_cast<float>(v);
    } else {
      values[n] = static_cast<float>(v);
    }
    ++n;
    p = end;
    skip();
  }
  if (n < total)
    r.fail("ScatteringData has " + std::to_string(n) + " values; its bases (" + std::to_string(ninc) + " x " +
               std::to_string(nout) + ") need " + std::to_string(total),
           node ? node : block);
  return values;
}

// SDloadMtx(): the visible-light Klems matrices.
void readMatrices(const Reader& r, const pugi::xml_node& layer, const pugi::xml_node& definition,
                  const std::string& structure, Bsdf& out) {
  bool rows = false;
  if (same(structure.c_str(), "Rows"))
    rows = true;
  else if (!same(structure.c_str(), "Columns"))
    r.fail("unsupported IncidentDataStructure '" + structure + "'", definition);

  std::vector<AngleBasis> bases = standardBases();
  for (const pugi::xml_node b : definition.children("AngleBasis")) readBasis(r, b, bases);

  bool any = false;
  for (const pugi::xml_node data : layer.children("WavelengthData")) {
    // Only visible light, as grey (Radiance's CIE-X and CIE-Z chroma are not read).
    if (!same(textOf(data, "Wavelength").c_str(), "Visible")) continue;
    for (const pugi::xml_node block : data.children("WavelengthDataBlock")) {
      const std::string direction = textOf(block, "WavelengthDataDirection");
      std::unique_ptr<Component>* slot = nullptr;
      Distribution d{};
      // WINDOW's front is Radiance's back.
      if (same(direction.c_str(), "Transmission Front"))
        slot = &out.tb, d = Distribution::back_transmission;
      else if (same(direction.c_str(), "Transmission Back"))
        slot = &out.tf, d = Distribution::front_transmission;
      else if (same(direction.c_str(), "Reflection Front"))
        slot = &out.rb, d = Distribution::back_reflection;
      else if (same(direction.c_str(), "Reflection Back"))
        slot = &out.rf, d = Distribution::front_reflection;
      else
        r.fail("unknown WavelengthDataDirection '" + direction + "'", block);
      const AngleBasis& incident = basisNamed(r, bases, block, "ColumnAngleBasis");
      const AngleBasis& outgoing = basisNamed(r, bases, block, "RowAngleBasis");
      std::vector<float> values = scatteringData(r, block, incident.count, outgoing.count, rows);
      *slot = std::make_unique<KlemsMatrix>(d, incident, outgoing, std::move(values));
      any = true;
    }
  }
  if (!any) r.fail("no visible-light BSDF matrix (WavelengthData 'Visible')", layer);
}

// SDloadTre(): the Y trees of a tensor-tree file over the Shirley-Chiu
// square (colour trees, CIE-u and CIE-v, not read); a direction given
// twice keeps the last, unknown directions are passed over as Radiance
// passes them.
bool readTrees(const Reader& r, const pugi::xml_node& layer, int ndim, Bsdf& out) {
  bool any = false;
  for (const pugi::xml_node data : layer.children("WavelengthData")) {
    if (!same(textOf(data, "Wavelength").c_str(), "Visible")) continue;
    for (const pugi::xml_node block : data.children("WavelengthDataBlock")) {
      const std::string direction = textOf(block, "WavelengthDataDirection");
      std::unique_ptr<Component>* slot = nullptr;
      Distribution d{};
      // WINDOW's front is Radiance's back.
      if (same(direction.c_str(), "Transmission Front"))
        slot = &out.tb, d = Distribution::back_transmission;
      else if (same(direction.c_str(), "Transmission Back"))
        slot = &out.tf, d = Distribution::front_transmission;
      else if (same(direction.c_str(), "Reflection Front"))
        slot = &out.rb, d = Distribution::back_reflection;
      else if (same(direction.c_str(), "Reflection Back"))
        slot = &out.rf, d = Distribution::front_reflection;
      else
        continue;
      const std::string basis = textOf(block, "AngleBasis");
      if (basis.empty()) r.fail("missing AngleBasis for a tensor tree", block);
      if (!same(basis.c_str(), "LBNL/Shirley-Chiu"))
        r.fail("unsupported angle basis '" + basis + "' for a tensor tree (must be 'LBNL/Shirley-Chiu')", block);
      const pugi::xml_node node = block.child("ScatteringData");
      const std::string_view text = node.text().get();
      if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        r.fail("missing ScatteringData", node ? node : block);
      try {
        *slot = std::make_unique<TensorTree>(TensorTree::parse(text, ndim, d));
      } catch (const TreeError& e) {
        r.fail(e.what(), node);
      }
      any = true;
    }
  }
  return any;
}

}  // namespace

Bsdf readBsdf(std::string_view xml, const std::string& file) {
  const Reader r{xml, file};
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed)
    throw rad::FormatError(rad::FileLoc{file, r.lineOf(parsed.offset)},
                           std::string("not a BSDF XML file: ") + parsed.description());
  const pugi::xml_node root = doc.document_element();
  if (!root || std::string_view(root.name()) != "WindowElement")
    r.fail("top level element is not 'WindowElement'", root);
  if (const pugi::xml_node type = root.child("FileType"); type && textOf(root, "FileType") != "BSDF")
    r.fail("wrong FileType (must be 'BSDF')", type);
  const pugi::xml_node layer = root.child("Optical").child("Layer");
  if (!layer) r.fail("no optical layers", root);

  const pugi::xml_node definition = layer.child("DataDefinition");
  const std::string structure = textOf(definition, "IncidentDataStructure");
  if (structure.empty()) r.fail("missing IncidentDataStructure", definition ? definition : layer);
  Bsdf out;
  out.name = file;
  const bool tree3 = same(structure.c_str(), "TensorTree3");
  if (tree3 || same(structure.c_str(), "TensorTree4")) {
    if (!readTrees(r, layer, tree3 ? 3 : 4, out)) r.fail("no visible-light tensor tree (WavelengthData 'Visible')", layer);
  } else {
    readMatrices(r, layer, definition, structure, out);
  }
  // extract_diffuse(), then the transmitted Lambertian part is shared when
  // only one side has transmission data.
  if (out.rf) out.lamb_rf = out.rf->subtractMinimum();
  if (out.rb) out.lamb_rb = out.rb->subtractMinimum();
  if (out.tf) out.lamb_tf = out.tf->subtractMinimum();
  if (out.tb) {
    out.lamb_tb = out.tb->subtractMinimum();
    if (!out.tf) out.lamb_tf = out.lamb_tb;
  } else if (out.tf) {
    out.lamb_tb = out.lamb_tf;
  }
  for (auto* m : {&out.rf, &out.rb, &out.tf, &out.tb})
    if (*m && (*m)->maxHemispherical() <= .001) m->reset();
  return out;
}

Bsdf readBsdfFile(const std::string& path) {
  rad::ByteInput in = rad::ByteInput::open(path);
  const std::vector<std::uint8_t> bytes = in.readRest();
  return readBsdf(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace bsdf

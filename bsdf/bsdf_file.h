#pragma once
// Reading a BSDF from the XML files LBNL's WINDOW and genBSDF write
// (WindowElement/Optical/Layer), as Radiance's bsdf.c, bsdf_m.c and
// bsdf_t.c read them: tensor trees ("TensorTree3", "TensorTree4" over
// "LBNL/Shirley-Chiu", tensor_tree.h) or Klems matrices over the standard bases ("LBNL/Klems Full", "Half",
// "Quarter") or bases the file defines (AngleBasis blocks), incident data
// in rows or columns, "Visible" wavelength data; the four
// WavelengthDataDirections, with WINDOW's front and back swapped as Radiance
// swaps them; negative values read as 0; the smallest value of each
// distribution separated as its Lambertian part, and distributions whose
// directional-hemispherical maximum is at most .001 dropped.
//
// Refused with rad::FormatError (the file and, where known, its line): not
// XML, no WindowElement, a FileType other than BSDF, no Optical Layer, an
// unknown or malformed angle basis, ScatteringData with other than
// incident x outgoing numbers, a malformed tensor tree (tensor_tree.h) or
// one over another basis, a file without any visible-light distribution.
#include <string>
#include <string_view>

#include "bsdf/bsdf.h"

namespace bsdf {

// `file` names the input in messages.
Bsdf readBsdf(std::string_view xml, const std::string& file);
// Throws rad::IoError when the file cannot be read.
Bsdf readBsdfFile(const std::string& path);

}  // namespace bsdf

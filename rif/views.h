#pragma once
// rad's views (Radiance's rad.c: specview, getview): a view= value is a
// standard view name (X, xY, Zl, ... seen from outside the ZONE, or inside it
// for an interior zone), or a name followed by view options (-vp ... -vf
// file ...), or options alone. UP= decides the up vector of standard views
// and is prepended to named ones.
#include <optional>
#include <string>
#include <string_view>

#include "rif/variables.h"

namespace rif {

// The view options for `spec` (one view= value, or -v's argument). None for a
// name without options that is no standard view (rad then renders no more
// views). Throws badValue for a bad UP, or a ZONE that a standard view needs.
std::optional<std::string> viewOptions(const Variables& vars, std::string_view spec);

struct SelectedView {
  std::string name;     // for file names: PICTURE_name.hdr
  std::string options;  // the view options given to the renderer
};

// View `n` (from 0) of the .rif's view= list, or with `select` (rad -v) the
// view it selects: a number (the view= line, from 1), view options ("-vf
// v.vf", name "0"), a view= name, or a standard view name; only n == 0 then.
// None past the last view.
std::optional<SelectedView> selectView(const Variables& vars, const std::optional<std::string>& select, int n);

}  // namespace rif

#!/usr/bin/env bash
# The installed toolchain stands on its own: `cmake --install` into a
# temporary prefix (outside the build tree), then, with nothing but the
# installed files (PATH=PREFIX/bin:/usr/bin:/bin, no RAYPATH, HOME a scratch
# folder, run from outside the source tree), rad renders a sky scene through
# oconv, capict and pfilt; gensky's sky needs the shipped skybright.cal, found
# in PREFIX/lib/ray. The installed tpict's pixels equal the build tree's;
# without PREFIX/lib/ray/skybright.cal the render fails (so nothing is found
# in the source tree); a moved installation still works.
# Usage: install_test.sh CMAKE BUILD_DIR BUILD_TREE_TPICT
set -euo pipefail
cmake=$1 build=$2 build_tpict=$3
tmp=$(mktemp -d /tmp/capict-install.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/capict bin/tpict bin/apict bin/rad bin/oconv bin/pfilt bin/gensky lib/ray/rayinit.cal \
         lib/ray/skybright.cal share/man/man1/capict.1; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done

work=$tmp/work
mkdir "$work"
cat > "$work/sky.rad" <<'SCENE'
!gensky 3 21 12 +s -a 40 -o 100 -m 105
skyfunc glow sky_glow 0 0 4 .9 .9 1 0
sky_glow source sky 0 0 4 0 0 1 180
skyfunc glow ground_glow 0 0 4 1.4 .9 .6 0
ground_glow source ground 0 0 4 0 0 -1 180
void plastic grey 0 0 5 .5 .5 .5 0 0
grey polygon floor 0 0 12 -5 -5 0 5 -5 0 5 5 0 -5 5 0
SCENE
cat > "$work/sky.rif" <<'RIF'
scene= sky.rad
ZONE= E -5 5 -5 5 0 2
view= up -vp 0 -4 1 -vd 0 1 .2 -vu 0 0 1 -vh 60 -vv 40
RESOLUTION= 24
QUALITY= low
RIF
# The clean environment: only the installed programs and the system's.
clean() { env -i PATH="$1/bin:/usr/bin:/bin" HOME="$tmp" bash -c "cd '$work' && $2"; }

clean "$prefix" "rad -s sky.rif" 2> "$tmp/rad.err" || { cat "$tmp/rad.err"; fail "rad from the installed prefix"; }
[ -s "$work/sky_up.hdr" ] || fail "rad made no picture sky_up.hdr"
clean "$prefix" "getinfo -d sky_up.hdr" | grep -Eq -- "-Y +[0-9]+ \+X +24$" || fail "rad's picture is not 24 pixels wide"

view="-vp 0 -4 1 -vd 0 1 .2 -vu 0 0 1 -vh 60 -vv 40 -x 16 -y 16"
clean "$prefix" "tpict $view sky.rad > installed.hdr" 2> "$tmp/tpict.err" ||
  { cat "$tmp/tpict.err"; fail "installed tpict"; }
(cd "$work" && "$build_tpict" $view sky.rad > build_tree.hdr)
clean "$prefix" "getinfo - < installed.hdr > installed.px && getinfo - < build_tree.hdr > build_tree.px"
cmp -s "$work/installed.px" "$work/build_tree.px" || fail "the installed tpict's pixels differ from the build tree's"
# The sky is seen, so its brightness function was evaluated: not all black.
[ "$(od -An -tu1 -v "$work/installed.px" | tr -s ' \n' '\n' | sort -u | wc -l)" -gt 4 ] || fail "a flat picture"

# Nothing comes from the source tree: without the installed skybright.cal
# the installed program cannot render the sky.
mv "$prefix/lib/ray/skybright.cal" "$tmp/skybright.cal"
if clean "$prefix" "tpict $view sky.rad > missing.hdr" 2> "$tmp/missing.err"; then
  fail "rendered without PREFIX/lib/ray/skybright.cal"
fi
grep -q "skybright.cal" "$tmp/missing.err" || { cat "$tmp/missing.err"; fail "the error does not name skybright.cal"; }
mv "$tmp/skybright.cal" "$prefix/lib/ray/skybright.cal"

# An installation moved elsewhere finds its library beside its bin/.
mv "$prefix" "$tmp/moved"
clean "$tmp/moved" "tpict $view sky.rad > moved.hdr" 2> "$tmp/moved.err" || { cat "$tmp/moved.err"; fail "moved installation"; }
clean "$tmp/moved" "getinfo - < moved.hdr > moved.px"  # the pixels: the header has the date
cmp -s "$work/installed.px" "$work/moved.px" || fail "the moved installation's picture differs"
echo "install test passed"

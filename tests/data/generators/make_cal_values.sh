#!/bin/sh
# Evaluates real Radiance's surf.cal (surf_dx surf_dy surf_dz) and rev.cal
# (rev_dx rev_dy rev_dz) with real rcalc at the vertices of the smoothed
# polygons and cones in expected/ (gensurf -s, genrev -s), with the
# arguments of their Phong texfuncs. Writes cal/surf.values and
# cal/rev.values, one row per evaluation: Px Py Pz n A1..An dx dy dz.
# Usage: sh make_cal_values.sh /path/to/radiance   (its bin/ and lib/)
set -euf
rad=$1
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$here/cal"
# Rows "Px Py Pz n A1..An": each texfunc's arguments with each vertex of the
# surface that follows it (for a cone or cylinder, four points round each end).
python3 - "$here" <<'PY'
import math, sys, glob
here = sys.argv[1]
for kind in ("surf", "rev"):
    rows = []
    for path in sorted(glob.glob(f"{here}/expected/{kind}_*.out")):
        words = open(path).read().split()
        i = 0
        while i < len(words):
            if words[i] == "texfunc" and words[i + 1] == "Phong":
                j = i + 2 + 1 + int(words[i + 2])        # past the string arguments
                j += 1 + int(words[j])                    # past the (no) integers
                n = int(words[j]); args = words[j + 1:j + 1 + n]
                k = j + 1 + n
                while words[k] not in ("polygon", "cone", "cup", "cylinder", "tube", "ring"): k += 1
                typ = words[k]; k += 2
                k += 1 + int(words[k]); k += 1 + int(words[k])
                m = int(words[k]); vals = [float(w) for w in words[k + 1:k + 1 + m]]
                if typ == "polygon":
                    pts = [vals[a:a + 3] for a in range(0, m, 3)]
                else:
                    z0, z1 = vals[2], vals[5]
                    r0, r1 = (vals[6], vals[6]) if typ in ("cylinder", "tube") else (vals[6], vals[7])
                    if typ == "ring": z0 = z1 = vals[2]; r0, r1 = vals[6], vals[7]
                    pts = [(r * math.cos(a), r * math.sin(a), z) for (z, r) in ((z0, r0), (z1, r1)) if r > 0
                           for a in (0.3, 1.9, 3.5, 5.1)]
                for p in pts:
                    rows.append("%.17g %.17g %.17g %d %s" % (p[0], p[1], p[2], n, " ".join(args)))
                i = k
            i += 1
    open(f"{here}/cal/{kind}.in", "w").write("\n".join(rows) + "\n")
PY
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for kind in surf rev; do
  # A1..An are the row's columns 5 on (rayinit.cal makes them arg(n)); rcalc
  # has no arg(), so the file's arg(n) read the same columns through a
  # function of ours.
  defs='Px=$1;Py=$2;Pz=$3;'
  for a in 1 2 3 4 5 6 7 8 9 10 11 12 13; do defs="${defs}A$a=\$$((a + 4));"; done
  defs="${defs}argn(n)=select(n,A1,A2,A3,A4,A5,A6,A7,A8,A9,A10,A11,A12,A13);"
  sed 's/arg(/argn(/g' "$rad/lib/$kind.cal" > "$tmp/$kind.cal"
  "$rad/bin/rcalc" -e "$defs" -f "$tmp/$kind.cal" -e "\$1=${kind}_dx;\$2=${kind}_dy;\$3=${kind}_dz" \
    < "$here/cal/$kind.in" > "$tmp/$kind.out"
  # The row as given (17 digits), then the three values.
  paste -d' ' "$here/cal/$kind.in" "$tmp/$kind.out" | tr '\t' ' ' > "$here/cal/$kind.values"
  rm "$here/cal/$kind.in"
done

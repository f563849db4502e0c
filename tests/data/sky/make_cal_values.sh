#!/bin/sh
# Evaluates real Radiance's skybright.cal (skybr) and perezlum.cal
# (skybright) with real rcalc on a grid: up to 30 of the distinct argument
# lists that gensky.expected and gendaylit.expected hold, each with 19
# directions (from straight down to the zenith, round the compass) and the
# direction of its sun. Writes skybright.values and perezlum.values, one row
# per evaluation: Dx Dy Dz n A1..An value; and perezlum_c.values for
# perezlum_c.cal (gendaylit -C), its values skybright_r, _g and _b.
# Usage: sh make_cal_values.sh /path/to/radiance   (its bin/ and lib/)
set -euf
rad=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The argument lines after "2 <function> <file>" and "0" in an .expected file.
args_of() {  # args_of FILE FUNCTION
  awk -v fn="$2" '$0 == fn { want = 2; next }
    want == 2 { want = 1; next }
    want == 1 { want = 0; $1 = $1; if (!seen[$0]++) print }' "$1" |
    awk '{ all[NR] = $0 } END { step = NR > 30 ? NR / 30 : 1;
      for (i = 1; i <= NR; i += step) print all[int(i)] }'
}

# Rows "Dx Dy Dz n A1..An" for each argument list on standard input; the
# sun's direction is the list's last three numbers.
rows() {
  awk '{ n = $1; args = $0; sub(/^[^ ]+ /, "", args)
    split("-1 -0.6 -0.2 -0.02 0 0.005 0.01 0.011 0.03 0.1 0.18 0.25 0.4 0.5 0.65 0.75 0.9 0.99 1", z, " ")
    for (k = 1; k <= 19; k++) {
      dz = z[k]; r = sqrt(1 - dz * dz); phi = (37 * k + 11) * 3.14159265358979 / 180
      printf "%.17g %.17g %.17g %d %s\n", r * cos(phi), r * sin(phi), dz, n, args
    }
    if (n >= 7) {
      sx = $(n - 1); sy = $n; sz = $(n + 1); len = sqrt(sx * sx + sy * sy + sz * sz)
      if (len > 0) printf "%.17g %.17g %.17g %d %s\n", sx / len, sy / len, sz / len, n, args
    } }'
}

args_of "$here/gensky.expected" "2 skybr skybright.cal" | rows >"$tmp/sky.in"
# Overcast and uniform skies have three arguments: A4..A7 are then 0 (unused).
env PATH="$rad/bin" rcalc -f "$rad/lib/rayinit.cal" -f "$rad/lib/skybright.cal" \
  -e 'Dx=$1;Dy=$2;Dz=$3;A1=$5;A2=$6;A3=$7;A4=if($4-3.5,$8,0);A5=if($4-3.5,$9,0);' \
  -e 'A6=if($4-3.5,$10,0);A7=if($4-3.5,$11,0);$1=skybr' <"$tmp/sky.in" >"$tmp/sky.out"
paste -d ' ' "$tmp/sky.in" "$tmp/sky.out" >"$here/skybright.values"

args_of "$here/gendaylit.expected" "2 skybright perezlum.cal" | rows >"$tmp/perez.in"
env PATH="$rad/bin" rcalc -f "$rad/lib/rayinit.cal" -f "$rad/lib/perezlum.cal" \
  -e 'Dx=$1;Dy=$2;Dz=$3;A1=$5;A2=$6;A3=$7;A4=$8;A5=$9;A6=$10;A7=$11;A8=$12;A9=$13;A10=$14;' \
  -e '$1=skybright' <"$tmp/perez.in" >"$tmp/perez.out"
paste -d ' ' "$tmp/perez.in" "$tmp/perez.out" >"$here/perezlum.values"

# perezlum_c.cal (gendaylit -C): its three colour functions.
args_of "$here/gendaylit.expected" "4 skybright_r skybright_g skybright_b perezlum_c.cal" | rows >"$tmp/colour.in"
env PATH="$rad/bin" rcalc -f "$rad/lib/rayinit.cal" -f "$rad/lib/perezlum_c.cal" \
  -e 'Dx=$1;Dy=$2;Dz=$3;A1=$5;A2=$6;A3=$7;A4=$8;A5=$9;A6=$10;A7=$11;A8=$12;A9=$13;A10=$14;' \
  -e 'A11=$15;A12=$16;A13=$17;A14=$18;A15=$19;A16=$20;A17=$21;A18=$22;A19=$23;A20=$24;A21=$25;A22=$26;' \
  -e '$1=skybright_r;$2=skybright_g;$3=skybright_b' <"$tmp/colour.in" >"$tmp/colour.out"
paste -d ' ' "$tmp/colour.in" "$tmp/colour.out" >"$here/perezlum_c.values"

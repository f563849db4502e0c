#!/bin/sh
# write_rif.sh "QUAL=q VAR=v DET=d PEN=p IND=i EXP=e ZONE=z...": the .rif of
# one table combination on standard output (EXP=none: no EXPOSURE line).
# Shared by make_table.sh and the test so both render the same file.
set -eu
s=$1
get() { echo "$s" | sed -n "s/.*$1=\([^ ]*\).*/\1/p"; }
zone=$(echo "$s" | sed -n 's/.*ZONE=//p')
echo "# rad option table entry"
echo "scene= scene.rad"
echo "AMBFILE= t.amb"
echo "RESOLUTION= 64"
echo "ZONE= $zone"
echo "QUALITY= $(get QUAL)"
echo "VARIABILITY= $(get VAR)"
echo "DETAIL= $(get DET)"
echo "PENUMBRAS= $(get PEN)"
echo "INDIRECT= $(get IND)"
exp=$(get EXP)
[ "$exp" = none ] || echo "EXPOSURE= $exp"
echo "view= inside -vp 3 2 1.5 -vd 1 0 0 -vh 60 -vv 45"
echo "view= X"

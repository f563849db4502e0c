# rif_entry.sh, sourced by make_table.sh and tests/rad_table_test.sh:
# write_rif "QUAL=q VAR=v DET=d PEN=p IND=i EXP=e ZONE=z..." prints the .rif
# of one table entry (EXP=none: no EXPOSURE line). Plain sh without other
# programs, so that the test's 1728 entries cost no extra processes.
write_rif() {
  zone=${1#*ZONE=}
  qual= var= det= pen= ind= exp=
  for w in ${1%% ZONE=*}; do
    case $w in
      QUAL=*) qual=${w#*=} ;;
      VAR=*) var=${w#*=} ;;
      DET=*) det=${w#*=} ;;
      PEN=*) pen=${w#*=} ;;
      IND=*) ind=${w#*=} ;;
      EXP=*) exp=${w#*=} ;;
    esac
  done
  echo "# rad option table entry"
  echo "scene= scene.rad"
  echo "AMBFILE= t.amb"
  echo "RESOLUTION= 64"
  echo "ZONE= $zone"
  echo "QUALITY= $qual"
  echo "VARIABILITY= $var"
  echo "DETAIL= $det"
  echo "PENUMBRAS= $pen"
  echo "INDIRECT= $ind"
  [ "$exp" = none ] || echo "EXPOSURE= $exp"
  echo "view= inside -vp 3 2 1.5 -vd 1 0 0 -vh 60 -vv 45"
  echo "view= X"
}

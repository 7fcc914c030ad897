#!/usr/bin/env bash
# Times FAST v7.02 (an executable you built) and curvefast linearizing the same Test14 decks,
# alternating runs so that both see the same machine load; prints each run's CPU time, the
# medians and their ratio, and checks that both wrote a .lin file.
#   usage: bench_lin.sh FAST_V702_BINARY CURVEFAST_BINARY [RUNS] [DECKS...]
#   (default 3 runs; decks base mdl2 const trim1 trim2 trim3 dist)
#   Decks that take well under a second (base, mdl2, dist) are timed over 20 runs in a row, divided by 20.
#   CALLGRIND=1 also counts curvefast's instructions per deck (one run under valgrind --tool=callgrind).
# Run from the project root. The decks (README of regression/fast-v7.02-lin):
#   base   CertTest 14 as it is (parked, 1 azimuth), in FAST v7.02's layout
#   mdl2   RotSpeed 20, MdlOrder 2, NAzimStep 3, 6 control inputs, 10 outputs
#   const  damped tower and blades, RotSpeed 20, no aerodynamics, CalcStdy (constant speed), NAzimStep 36
#   trim1, trim2, trim3, dist   the stored decks of regression/fast-v7.02-lin/decks
# FAST v7.02 reads v7.00's primary file with an OutFileFmt line after SumPrint and ADAMSPrep 1;
# that conversion (and `/` for `\`) is done on a scratch copy.
set -euo pipefail
root=$PWD; fast=$(readlink -f "$1"); cf=$(readlink -f "$2"); runs=${3:-3}; shift $(( $# < 3 ? $# : 3 ))
decks=${*:-base mdl2 const trim1 trim2 trim3 dist}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r legacy_inputs/fast-v7.00.01a-certtest "$tmp/ct"; cp regression/fast-v7.02-lin/decks/* "$tmp/ct/"; cd "$tmp/ct"
sed -i 's#\\#/#g' ./*.fst ./*.ipt

# setv FILE VAR VALUE: the value before VAR's name (a blank value line gets one), as tests/lin_fast.rs does.
setv() {
  awk -v var="$2" -v val="$3" '!done && $2 == var { s = $0; sub(/^[ \t]*[^ \t]+/, "", s); $0 = "   " val s; done = 1 }
    !done && $1 == var { s = $0; sub(/^[ \t]+/, "", s); $0 = "   " val "   " s; done = 1 } { print }' "$1" > "$1.t"
  grep -q . "$1.t" && mv "$1.t" "$1"
}
# variant NAME "VAR=VALUE ..." "VAR=VALUE ..." [outputs]: T14_NAME.fst and Lin_NAME.dat from Test14's files.
variant() {
  local f=T14_$1.fst l=Lin_$1.dat kv
  tr -d '\r' < Test14.fst | sed 's#"Baseline_ADAMS_LIN.dat"ADAMSFile#"Baseline_ADAMS_LIN.dat"  ADAMSFile#' |
    awk '{ print } $2 == "SumPrint" { print "   1        OutFileFmt  - Format for tabular output (1 text)" }' > "$f"
  tr -d '\r' < Baseline_Linear.dat > "$l"
  setv "$f" ADAMSPrep 1; setv "$f" LinFile "\"$l\""
  for kv in $2; do setv "$f" "${kv%%=*}" "${kv#*=}"; done
  for kv in $3; do setv "$l" "${kv%%=*}" "${kv#*=}"; done
  if [ -n "${4:-}" ]; then
    awk '{ print } $1 == "OutList" { print "\"TipDxc1, TipDyc1, RootMyc1, RootMxc1\""
      print "\"LSSTipPxa, YawBrTDxp, YawBrTDyp, TwrBsMyt\""; print "\"LSSGagPxa, RotTorq\"" }' "$f" > "$f.t" && mv "$f.t" "$f"
  fi
}
steady='Gravity=9.80665 TwrFile="Baseline_Tower.dat" BldFile(1)="Baseline_Blade.dat" BldFile(2)="Baseline_Blade.dat" BldFile(3)="Baseline_Blade.dat" ADFile="T14_steady_AD.ipt"'
variant base "" ""
variant mdl2 "RotSpeed=20.0 Gravity=9.80665" "NAzimStep=3 NInputs=6 CntrlInpt=1,2,4,5,6,7 MdlOrder=2" outputs
variant const "$steady RotSpeed=20.0 TMax=200.0" "CalcStdy=True DispTol=1.0E-4 VelTol=1.0E-3 NAzimStep=36"

# cpu N CMD...: user CPU seconds of one run of CMD, timed over N runs in a row.
cpu() {
  local n=$1; shift
  /usr/bin/time -f %U sh -c 'n=$1; shift; for _ in $(seq "$n"); do "$@" > /dev/null || exit 1; done' sh "$n" "$@" 2>&1 |
    tail -1 | awk -v n="$n" '{printf "%.3g\n", $1 / n}'
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
echo "$(date -u '+%Y-%m-%d %H:%M UTC'), load average $(cut -d' ' -f1-3 /proc/loadavg), $runs runs"
mkdir -p f c
for d in $decks; do
  : > f.txt; : > c.txt
  case $d in base | mdl2 | dist) n=20 ;; *) n=1 ;; esac
  for _ in $(seq "$runs"); do
    rm -f "T14_$d.lin" f/T14_$d.lin c/T14_$d.lin
    cpu "$n" "$fast" "T14_$d.fst" >> f.txt; [ -s "T14_$d.lin" ] && mv "T14_$d.lin" f/ || { echo "T14_$d: FAST v7.02 wrote no .lin"; exit 1; }
    cpu "$n" "$cf" run "T14_$d.fst" --out-dir c >> c.txt; [ -s "c/T14_$d.lin" ] || { echo "T14_$d: curvefast wrote no .lin"; exit 1; }
  done
  # Is FAST's file the stored reference (all but the date line)? Then both ran what the references came from.
  ref=$root/regression/fast-v7.02-lin/T14_$d.lin; [ "$d" = base ] && ref=$root/regression/fast-v7.02-lin/Test14.lin
  same="no reference"; [ -f "$ref" ] && { cmp -s <(sed 2d "$ref") <(sed 2d "f/T14_$d.lin") && same="FAST's .lin = reference" || same="FAST's .lin differs from the reference"; }
  mf=$(median < f.txt); mc=$(median < c.txt)
  ir=""
  if [ -n "${CALLGRIND:-}" ]; then
    ir=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$cf" run "T14_$d.fst" --out-dir c 2>&1 >/dev/null | awk '/Collected :/ {print $NF}')
    ir="; curvefast $(awk -v n="$ir" 'BEGIN {printf "%.2fe9", n / 1e9}') instructions"
  fi
  echo "T14_$d: FAST v7.02 $(paste -sd' ' f.txt) s; curvefast $(paste -sd' ' c.txt) s; medians $mf s / $mc s = $(awk -v a="$mf" -v b="$mc" 'BEGIN {printf "%.1fx", a/b}')$ir ($same)"
done

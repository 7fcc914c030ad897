#!/usr/bin/env bash
# Times FAST v7 (an executable you built) and curvefast on the same CertTest decks, alternating runs so
# that both see the same machine load; prints each run's CPU time and the medians.
#   usage: bench.sh FAST_V7_BINARY CURVEFAST_BINARY [RUNS] [TESTS...]   (default 5 runs, 13 15)
# Run from the project root. FAST v7 on Linux needs the decks' back-slash paths and the
# controllers' lower-case file names fixed; that is done on a scratch copy.
set -euo pipefail
fast=$(readlink -f "$1"); cf=$(readlink -f "$2"); runs=${3:-5}; shift $(( $# < 3 ? $# : 3 )); tests=${*:-13 15}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r legacy_inputs/fast-v7.00.01a-certtest "$tmp/ct"; cd "$tmp/ct"
sed -i 's#\\#/#g' ./*.fst ./*.ipt
ln -sf Pitch.ipt pitch.ipt; ln -sf Spd_Trq.dat spd_trq.dat
for f in AeroData/AOC/*.DAT; do ln -sf "$(basename "$f")" "${f%.DAT}.dat"; done
for f in Wind/SWRT/*.WND; do ln -sf "$(basename "$f")" "${f%.WND}.wnd"; done
cpu() { /usr/bin/time -f %U "$@" 2>&1 >/dev/null | tail -1; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
for t in $tests; do
  : > f.txt; : > c.txt
  for _ in $(seq "$runs"); do
    cpu "$fast" Test$t.fst >> f.txt
    cpu "$cf" run Test$t.fst >> c.txt
  done
  mf=$(median < f.txt); mc=$(median < c.txt)
  echo "Test$t: FAST v7 $(paste -sd' ' f.txt) s; curvefast $(paste -sd' ' c.txt) s; medians $mf s / $mc s = $(awk -v a="$mf" -v b="$mc" 'BEGIN {printf "%.1fx", a/b}')"
done

#!/usr/bin/env bash
# Times TurbSim (an executable you built yourself from NREL's public source; the project ships no
# recipe for it) and `curvefast turbsim` on the same inputs, alternating runs so that both see the
# same machine load; prints each run's CPU (user + system) and wall times, the medians and ratios.
#   usage: bench.sh TURBSIM_BINARY CURVEFAST_BINARY [RUNS] [INPUTS...]
#          (default 3 runs, benches/turbsim/*.inp; run from the project root)
# Each input is run from a scratch copy with WrADFF switched on, so that both programs generate
# the field and write it as a .bts (TurbSim refuses an input that asks for no output).
# TurbSim is single-threaded; curvefast uses every core, so its wall time is below its CPU time.
set -euo pipefail
ts=$(readlink -f "$1"); cf=$(readlink -f "$2"); runs=${3:-3}; shift $(( $# < 3 ? $# : 3 ))
inputs=("$@"); [ ${#inputs[@]} -gt 0 ] || inputs=(benches/turbsim/*.inp)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
times() { /usr/bin/time -f "%U %S %e" "$@" 2>&1 >/dev/null | tail -1 | awk '{printf "%.2f %.2f\n", $1 + $2, $3}'; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
for inp in "${inputs[@]}"; do
  name=$(basename "$inp" .inp)
  sed -E 's/^( *)(False|F|"?false"?)( +WrADFF)/\1True\3/I' "$inp" > "$tmp/$name.inp"
  grep -qiE '^ *True +WrADFF' "$tmp/$name.inp" || { echo "$inp: no WrADFF line found" >&2; exit 1; }
  : > "$tmp/t.txt"; : > "$tmp/c.txt"
  for _ in $(seq "$runs"); do
    (cd "$tmp" && times "$ts" "$name.inp") >> "$tmp/t.txt"
    [ -s "$tmp/$name.bts" ] || { echo "$inp: TurbSim wrote no $name.bts" >&2; exit 1; }
    rm -f "$tmp/$name.bts"
    (cd "$tmp" && times "$cf" turbsim "$name.inp") >> "$tmp/c.txt"
    [ -s "$tmp/$name.bts" ] || { echo "$inp: curvefast wrote no $name.bts" >&2; exit 1; }
    rm -f "$tmp/$name.bts"
  done
  tc=$(cut -d' ' -f1 "$tmp/t.txt" | median); tw=$(cut -d' ' -f2 "$tmp/t.txt" | median)
  cc=$(cut -d' ' -f1 "$tmp/c.txt" | median); cw=$(cut -d' ' -f2 "$tmp/c.txt" | median)
  echo "$name: TurbSim CPU/wall $(cut -d' ' -f1 "$tmp/t.txt" | paste -sd' ') s / $(cut -d' ' -f2 "$tmp/t.txt" | paste -sd' ') s;" \
    "curvefast $(cut -d' ' -f1 "$tmp/c.txt" | paste -sd' ') s / $(cut -d' ' -f2 "$tmp/c.txt" | paste -sd' ') s;" \
    "medians CPU $tc / $cc s = $(awk -v a="$tc" -v b="$cc" 'BEGIN {printf "%.1fx", a/b}')," \
    "wall $tw / $cw s = $(awk -v a="$tw" -v b="$cw" 'BEGIN {printf "%.1fx", a/b}')"
done

#!/bin/bash
# The hard evaluation set (issue 25, item 5): regenerates every sequence with
# every 2nd and every 3rd frame only, motion blur, exposure jumps, black
# frames and a low-texture stretch (degrade.hpp) into a scratch folder, runs
# `uno run` on each and prints one row per sequence: frames, frames with a
# pose, frames tracked (the others are predicted or placeholders),
# re-initialisations, ATE after Sim(3), and the clean sequence's ATE for
# reference. Nothing is committed; the set is the same bytes every time.
#
#   bench/hard_set/run.sh [BUILD_DIR] [SCRATCH] [-- extra `uno run` options]
set -euo pipefail
BUILD=${1:-build}
SCRATCH=${2:-/tmp/uno-hard-set}
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
EXTRA=("$@")
DATA=${UNO_DATA_DIR:-$(cd "$(dirname "$0")/../../.." && pwd)/shared/data}
# $HARD_SET_SOURCES (space-separated) replaces the list: every profile and every shared sequence.
SOURCES=(synthetic:car synthetic:drone synthetic:handheld synthetic:rotation)
for d in "$DATA"/*/; do [ -f "$d/calib.txt" ] && SOURCES+=("${d%/}"); done
[ -n "${HARD_SET_SOURCES:-}" ] && read -r -a SOURCES <<< "$HARD_SET_SOURCES"
mkdir -p "$SCRATCH"

# From `uno run --stats`: "frames N  with pose A  without pose B  keyframes K  re-initialisations R",
# "tracking: ... F frame(s) with rotation-only poses ..., T frame(s) tracked ..." and "ATE x m ..."
# (n/a: never initialised).
summary() {
  local log=$1
  local frames posed tracked reinit rot ate
  frames=$(sed -n 's/^frames \([0-9]*\) .*/\1/p' "$log")
  posed=$(sed -n 's/.*with pose \([0-9]*\) .*/\1/p' "$log")
  tracked=$(sed -n 's/.* \([0-9]*\) frame(s) tracked, .*/\1/p' "$log")
  reinit=$(sed -n 's/.*re-initialisations \([0-9]*\) .*/\1/p' "$log")
  rot=$(sed -n 's/.* \([0-9]*\) frame(s) with rotation-only poses.*/\1/p' "$log")
  ate=$(sed -n 's/^ATE \([0-9.]*\) m.*/\1/p' "$log")
  echo "${frames:--} ${posed:--} ${tracked:-$frames} ${reinit:--} ${rot:-0} ${ate:-n/a}"
}

printf "%-22s %4s %6s %6s %7s %6s %7s %10s %10s\n" sequence step frames posed tracked reinit rotonly ate_m clean_ate_m
for src in "${SOURCES[@]}"; do
  name=$(basename "${src#synthetic:}")
  [[ $src == synthetic:* ]] && name="synthetic_$name"
  clean_src=$src
  if [[ $src == synthetic:* ]]; then
    "$BUILD/bin/uno-hard-set" "$src" "$SCRATCH/${name}_s1_unused" --step 1 > /dev/null
    clean_src="$SCRATCH/${name}_s1_unused.raw"
  fi
  "$BUILD/bin/uno" run "$clean_src" --out "$SCRATCH/${name}_clean.txt" --stats "${EXTRA[@]}" > "$SCRATCH/${name}_clean.log" 2>&1 || true
  read -r _ _ _ _ _ clean_ate <<< "$(summary "$SCRATCH/${name}_clean.log")"
  for step in 2 3; do
    dir="$SCRATCH/${name}_s$step"
    "$BUILD/bin/uno-hard-set" "$clean_src" "$dir" --step $step > /dev/null
    "$BUILD/bin/uno" run "$dir" --out "$dir.txt" --stats "${EXTRA[@]}" > "$dir.log" 2>&1 || true
    read -r frames posed tracked reinit rot ate <<< "$(summary "$dir.log")"
    printf "%-22s %4s %6s %6s %7s %6s %7s %10s %10s\n" "$name" "$step" "$frames" "$posed" "$tracked" "$reinit" "$rot" "$ate" \
      "$clean_ate"
  done
done

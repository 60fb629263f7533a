#!/bin/bash
# The learned depth prior against none (issue 25, item 2): per sequence the
# ATE after Sim(3) (from `uno run`) and the scale drift (estimated over true
# path length, first half against second half: scale_drift.py), for
# --depth-prior none and --depth-prior learned --model MODEL. The synthetic
# profiles are rendered once into SCRATCH (uno-hard-set's clean copy) so that
# they have a groundtruth.txt.
#
#   bench/depth_prior/run.sh MODEL [BUILD_DIR] [SCRATCH] [-- extra `uno run` options]
set -euo pipefail
MODEL=$1
BUILD=${2:-build}
SCRATCH=${3:-/tmp/uno-depth-prior}
shift $(( $# >= 3 ? 3 : $# )) || true
[ "${1:-}" = "--" ] && shift
EXTRA=("$@")
HERE=$(cd "$(dirname "$0")" && pwd)
DATA=${UNO_DATA_DIR:-$(cd "$HERE/../../.." && pwd)/shared/data}
mkdir -p "$SCRATCH"
SOURCES=()
for p in car drone handheld rotation; do
  raw="$SCRATCH/synthetic_$p.raw"
  [ -f "$raw/groundtruth.txt" ] || "$BUILD/bin/uno-hard-set" "synthetic:$p" "$SCRATCH/synthetic_$p" > /dev/null
  SOURCES+=("$raw")
done
for d in "$DATA"/*/; do [ -f "$d/groundtruth.txt" ] && SOURCES+=("${d%/}"); done
[ -n "${DEPTH_PRIOR_SOURCES:-}" ] && read -r -a SOURCES <<< "$DEPTH_PRIOR_SOURCES"

printf "%-22s %-8s %6s %10s %8s %8s %8s\n" sequence prior posed ate_m len1 len2 drift
for src in "${SOURCES[@]}"; do
  name=$(basename "$src" .raw)
  for prior in none learned; do
    out="$SCRATCH/${name}_$prior"
    args=(--depth-prior "$prior")
    [ "$prior" = learned ] && args+=(--model "$MODEL")
    "$BUILD/bin/uno" run "$src" "${args[@]}" --out "$out.txt" "${EXTRA[@]}" > "$out.log" 2>&1 || true
    ate=$(sed -n 's/^ATE \([0-9.]*\) m.*/\1/p' "$out.log" | head -1)
    posed=$(sed -n 's/.*with pose \([0-9]*\) .*/\1/p' "$out.log")
    drift=$(python3 "$HERE/scale_drift.py" "$out.txt" "$src/groundtruth.txt" 2>/dev/null || echo "n/a n/a n/a")
    printf "%-22s %-8s %6s %10s %8s %8s %8s\n" "$name" "$prior" "${posed:--}" "${ate:-n/a}" $drift
  done
done

#!/bin/bash
# The robustness table (issue 30): each sequence perturbed by `uno perturb`
# one way at a time (dropped frames, intermittent blur, noise, an exposure
# drop, black frames, near-uniform frames; the events start at 40 % of the
# sequence), `uno run` on each, one row per sequence and perturbation:
# frames, frames tracked, predicted only, re-localisations,
# re-initialisations, ATE after Sim(3) against the ground truth.
# The perturbed folders are made once (by BUILD's uno) and reused, so two
# builds can be compared on the same bytes with UNO=OTHER/bin/uno.
#
#   bench/hard_set/robustness.sh [BUILD_DIR] [SCRATCH] [-- extra `uno run` options]
set -euo pipefail
BUILD=${1:-build}
SCRATCH=${2:-/tmp/uno-robustness}
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
EXTRA=("$@")
UNO=${UNO:-$BUILD/bin/uno}
DATA=${UNO_DATA_DIR:-$(cd "$(dirname "$0")/../../.." && pwd)/shared/data}
SOURCES=${ROBUSTNESS_SOURCES:-"kitti06_0000_0050 tartanair_P000_189 dev_drone dev_handheld"}
mkdir -p "$SCRATCH"

# name: `uno perturb` options; FROM is 40 % of the sequence's frames.
perturbations() {
  local from=$1
  echo "none|"
  echo "every2|--every 2"
  echo "every3|--every 3"
  echo "blur2_period3|--blur 2:3"
  echo "noise8|--noise 8"
  echo "gain0.5x10|--gain 0.5:$from:10"
  echo "black3|--black $from:3"
  echo "uniform10|--uniform $from:10"
}

field() { sed -n "$1" "$2" | head -1; }

printf "%-20s %-14s %6s %7s %9s %7s %6s %10s\n" sequence perturbation frames tracked predicted reloc reinit ate_m
for name in $SOURCES; do
  src=$DATA/$name
  [[ $name == synthetic:* ]] && src=$name
  label=${name#synthetic:}
  frames=$(ls "$DATA/$label/images" 2>/dev/null | wc -l || true)
  [ "$frames" -gt 0 ] 2>/dev/null || frames=100
  while IFS='|' read -r pname opts; do
    dir=$SCRATCH/${label}_$pname
    # shellcheck disable=SC2086
    [ -d "$dir" ] || "$BUILD/bin/uno" perturb "$src" "$dir" $opts > /dev/null
    log=$dir.log
    "$UNO" run "$dir" --out "$dir.txt" --stats "${EXTRA[@]}" > "$log" 2>&1 || true
    total=$(field 's/^frames \([0-9]*\) .*/\1/p' "$log")
    reinit=$(field 's/.*re-initialisations \([0-9]*\) .*/\1/p' "$log")
    predicted=$(field 's/.* \([0-9]*\) frame(s) predicted only.*/\1/p' "$log")
    reloc=$(field 's/.* \([0-9]*\) re-localisation(s).*/\1/p' "$log")
    tracked=$(field 's/.* \([0-9]*\) frame(s) tracked.*/\1/p' "$log")
    ate=$(field 's/^ATE \([0-9.]*\) m.*/\1/p' "$log")
    printf "%-20s %-14s %6s %7s %9s %7s %6s %10s\n" "$label" "$pname" "${total:--}" "${tracked:--}" \
      "${predicted:--}" "${reloc:--}" "${reinit:--}" "${ate:-n/a}"
  done < <(perturbations $(( frames * 2 / 5 )))
done

#!/usr/bin/env bash
# ATE (m, Sim(3)) of `uno run SEQ --threads 1` on every shared sequence and
# synthetic:car|drone|handheld, with the default RANSAC seed and N-1 others
# (ransac_seed: 1..N-1 in a config file): the seed-to-seed spread is the
# noise floor against which a change's ATE is judged
# (2026-12-24-speed-early-reject.md).
#
#   ate_seeds.sh [--uno PATH] [--seeds N] [SEQ...]
#
# Prints one Markdown row per sequence: the default seed's ATE, then the
# others', then their min and max. Progress goes to stderr.
set -euo pipefail
uno="${UNO:-build/bin/uno}"
seeds=3
seqs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --uno) uno="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) seqs+=("$1"); shift ;;
  esac
done
if [ ${#seqs[@]} -eq 0 ]; then
  data=${UNO_DATA_DIR:-$(dirname "$0")/../../../../shared/data}
  for d in "$data"/*/; do seqs+=("${d%/}"); done
  seqs+=(synthetic:car synthetic:drone synthetic:handheld)
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
ate_of() {  # SEQ [CONFIG]: the ATE, or "-" when the run gives none
  local cfg=()
  [ $# -gt 1 ] && cfg=(--config "$2")
  "$uno" run "$1" --threads 1 --quiet --out "$work/t.txt" "${cfg[@]}" 2>/dev/null |
    awk '$1 == "ATE" { v = ($2 ~ /^[0-9.e-]+$/ ? $2 : "-") } END { print (v == "" ? "-" : v) }'
}
header="| sequence | default seed"; sep="| --- | ---"
for ((s = 1; s < seeds; ++s)); do header+=" | seed $s"; sep+=" | ---"; done
echo "$header | min | max |"; echo "$sep | --- | --- |"
for q in "${seqs[@]}"; do
  echo "ate_seeds: $q" >&2
  row="| $(basename "$q") | $(ate_of "$q")"
  for ((s = 1; s < seeds; ++s)); do
    echo "ransac_seed: $s" > "$work/seed.yaml"
    row+=" | $(ate_of "$q" "$work/seed.yaml")"
  done
  echo "$row" | awk -F' [|] ' '{ lo = 1e9; hi = 0; for (i = 2; i <= NF; ++i) if ($i != "-") { if ($i + 0 < lo) lo = $i; if ($i + 0 > hi) hi = $i }
    printf "%s | %s | %s |\n", $0, (hi == 0 ? "-" : lo), (hi == 0 ? "-" : hi) }'
done

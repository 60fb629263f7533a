#!/usr/bin/env bash
# The defaults sweep of bench/experiments/2026-12-19-defaults-sweep.md:
# runs `uno run SEQ --config X` for every configuration in a folder (default:
# the 15 neighbours of the defaults in sweeps/defaults/) and prints a Markdown
# table of the ATE (m, after Sim(3)) per configuration and sequence, then the
# median, min, max and the defaults' rank (mf400_gc32 = OdometryConfig{}).
#
#   defaults_sweep.sh [--uno PATH] [--configs DIR] [--frontend-only] [--max-frames N] [--graph P] SEQ...
#
# SEQ is anything `uno run` takes that has ground truth (a dataset folder,
# synthetic:car|drone|handheld). --frontend-only appends
# `bundle_adjustment: false` to every configuration; --graph P runs every one
# with `--graph P` (2026-12-24-dense-graph.md). Progress goes to stderr.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
uno="${UNO:-build/bin/uno}"
configs="$here/defaults"
defaults_name="mf400_gc32"
frontend_only=0
run_args=()
seqs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --uno) uno="$2"; shift 2 ;;
    --configs) configs="$2"; shift 2 ;;
    --frontend-only) frontend_only=1; shift ;;
    --max-frames) run_args+=(--max-frames "$2"); shift 2 ;;
    --graph) run_args+=(--graph "$2"); shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "defaults_sweep: unknown option $1" >&2; exit 2 ;;
    *) seqs+=("$1"); shift ;;
  esac
done
[ ${#seqs[@]} -gt 0 ] || { echo "defaults_sweep: no sequence given (see --help)" >&2; exit 2; }
[ -x "$uno" ] || { echo "defaults_sweep: $uno is not an executable (--uno PATH)" >&2; exit 2; }
shopt -s nullglob
files=("$configs"/*.yaml)
[ ${#files[@]} -gt 0 ] || { echo "defaults_sweep: no *.yaml in $configs" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# One run: prints the ATE in metres, or "-" when the run gives none.
ate_of() {
  local seq="$1" cfg="$2" out rc
  set +e
  out="$("$uno" run "$seq" --config "$cfg" --quiet --out "$work/traj.txt" "${run_args[@]}" 2>"$work/err")"
  rc=$?
  set -e
  if [ $rc -ne 0 ]; then
    echo "defaults_sweep: uno run $seq --config $cfg: exit $rc: $(tail -1 "$work/err")" >&2
    echo "exit$rc"
    return
  fi
  printf '%s\n' "$out" | awk '$1 == "ATE" { v = $2 } END { print (v == "" ? "-" : v) }'
}

names=()
declare -A ate
failed=0
for f in "${files[@]}"; do
  name="$(basename "$f" .yaml)"
  names+=("$name")
  cfg="$f"
  if [ $frontend_only -eq 1 ]; then
    cfg="$work/$name.yaml"
    { cat "$f"; printf '\nbundle_adjustment: false\n'; } >"$cfg"
  fi
  for s in "${seqs[@]}"; do
    echo "defaults_sweep: $s $name" >&2
    v="$(ate_of "$s" "$cfg")"
    case "$v" in exit*) failed=1 ;; esac
    ate["$name|$s"]="$v"
  done
done

mode="window BA"
[ $frontend_only -eq 1 ] && mode="front-end only"
echo "ATE m after Sim(3), $mode ($uno)"
echo
header="| config |"
rule="|---|"
for s in "${seqs[@]}"; do header+=" $s |"; rule+="---|"; done
echo "$header"
echo "$rule"
for n in "${names[@]}"; do
  row="| $n |"
  for s in "${seqs[@]}"; do row+=" ${ate["$n|$s"]} |"; done
  echo "$row"
done

# Median, min, max over the numeric cells of a column, and the defaults' rank.
stats_row() {
  local what="$1" s n
  local row="| $what |"
  for s in "${seqs[@]}"; do
    local values=() d="${ate["$defaults_name|$s"]:--}"
    for n in "${names[@]}"; do
      case "${ate["$n|$s"]}" in ''|-|exit*) ;; *) values+=("${ate["$n|$s"]}") ;; esac
    done
    row+=" $(printf '%s\n' "${values[@]}" | sort -g | awk -v what="$what" -v d="$d" '
      { v[NR] = $1 }
      END {
        if (NR == 0) { print "-"; exit }
        if (what == "median") print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2)
        else if (what == "min") print v[1]
        else if (what == "max") print v[NR]
        else { if (d == "-") { print "-"; exit } r = 1; for (i = 1; i <= NR; ++i) if (v[i] < d) ++r; print r " of " NR }
      }') |"
  done
  echo "$row"
}
stats_row median
stats_row min
stats_row max
stats_row "rank of $defaults_name"
exit $failed

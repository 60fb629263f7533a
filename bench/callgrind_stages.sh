#!/usr/bin/env bash
# Instructions per frame, per VO stage and in total, from valgrind's
# callgrind: the same count for the same binary and input whatever else the
# machine runs, so before/after comparisons need no quiet machine.
#
# Usage: bench/callgrind_stages.sh BUILD_DIR [SOURCE...] [-- UNO_RUN_OPTIONS...]
#   SOURCE: what `uno run` takes (a dataset folder, FILE.unolog, synthetic:NAME);
#   default: every folder of ${UNO_DATA_DIR:-../shared/data} and synthetic:car|drone|handheld.
#   e.g. bench/callgrind_stages.sh build synthetic:drone -- --max-frames 60
# Prints one Markdown row per source: M instructions per frame (Ir / frames
# processed) for each stage, the whole Odometry::process + finish, and the
# sum of the stages' share of it. `uno run --threads 1` (every stage on one
# thread, so callgrind sees the window solve in the same process).
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR [SOURCE...] [-- UNO_RUN_OPTIONS...]}; shift
uno="$build/bin/uno"; [ -x "$uno" ] || { echo "no $uno (build the uno_cli target)" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 2; }
sources=(); extra=()
while [ $# -gt 0 ]; do
  if [ "$1" = -- ]; then shift; extra=("$@"); break; fi
  sources+=("$1"); shift
done
if [ ${#sources[@]} -eq 0 ]; then
  data=${UNO_DATA_DIR:-$(dirname "$0")/../../shared/data}
  for d in "$data"/*/; do sources+=("${d%/}"); done
  sources+=(synthetic:car synthetic:drone synthetic:handheld)
fi
# stage name = the function whose inclusive count is the stage (one call per
# frame or per keyframe; see uno/stage_profile.hpp for what each covers).
stages=(pyramid "uno::ImagePyramid::build("
        klt "uno::KltTracker::track("
        affine_refinement "uno::Tracker::refine_tracked("
        corners "uno::CornerDetector::detect("
        templates "uno::Tracker::make_templates("
        initialisation "uno::Initialiser::propose("
        pnp "uno::Tracker::locate("
        triangulation "uno::triangulate_new_points("
        bundle_solve "uno::WindowBundle::run("
        depth_prior "uno::DepthPriorFitter::sample(")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
header="| source | frames | total"; sep="| --- | --- | ---"
for ((i = 0; i < ${#stages[@]}; i += 2)); do header+=" | ${stages[i]}"; sep+=" | ---"; done
echo "M instructions per frame (callgrind Ir, uno run --threads 1 ${extra[*]:-})"
echo; echo "$header |"; echo "$sep |"
for s in "${sources[@]}"; do
  out="$work/cg.out"
  valgrind --tool=callgrind --callgrind-out-file="$out" "$uno" run "$s" --threads 1 --quiet --out "$work/t.txt" \
    "${extra[@]}" > "$work/log" 2>&1 || { echo "| $s | failed: $(tail -1 "$work/log") |"; continue; }
  frames=$(sed -n 's/^frames \([0-9]*\) .*/\1/p' "$work/log" | head -1)
  callgrind_annotate --inclusive=yes --threshold=100 "$out" > "$work/annotated" 2>/dev/null
  ir_of() {  # inclusive Ir of the first line naming the function, 0 if absent
    local ir
    ir=$(grep -F ":$1" "$work/annotated" | head -1 | awk '{gsub(",", "", $1); print $1}')
    echo "${ir:-0}"
  }
  total=$(( $(ir_of "uno::Odometry::process(") + $(ir_of "uno::Odometry::finish(") ))
  row="| $(basename "$s") | $frames | $(awk -v t="$total" -v f="$frames" 'BEGIN { printf "%.2f", t / f / 1e6 }')"
  for ((i = 1; i < ${#stages[@]}; i += 2)); do
    ir=$(ir_of "${stages[i]}")
    row+=" | $(awk -v t="$ir" -v f="$frames" 'BEGIN { printf "%.2f", t / f / 1e6 }')"
  done
  echo "$row |"
done

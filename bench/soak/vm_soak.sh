#!/usr/bin/env bash
# A live-like soak by hand (not run by CI): boots the VM of the camera tests
# (tests/vm/run_vm_tests.sh: qemu under TCG, one CPU, the Debian kernel,
# vivid) and runs `uno run /dev/videoN` against vivid for DURATION seconds
# (default 600), sampling the uno process's resident memory, open file
# descriptors and threads from /proc every EVERY seconds (default 30). Then
# Ctrl-C (SIGINT) ends the run, which prints its summary, and the curves'
# first, last and maximum are printed. Needs what the VM tests need
# (.ci/setup-vm BUILD/vm) and `cmake --build BUILD --target uno_cli`.
#   bench/soak/vm_soak.sh BUILD [DURATION_S [EVERY_S]]
# Exit: 0 when uno ran the whole duration and its curves stayed flat (no
# change in fds or threads, RSS within 2 MiB of the first sample), 1 if not.
set -euo pipefail

# ---- inside the VM (run_vm_tests.sh runs this in the host root) ---------------
if [ "${1:-}" = --inside ]; then
  uno=$2 duration_s=$3 every_s=$4
  device=""
  for node in /sys/class/video4linux/video*; do
    case "$(cat "$node/name")" in vivid*) device=/dev/${node##*/} && break ;; esac
  done
  [ -n "$device" ] || { echo "vm_soak: no vivid capture node"; exit 1; }
  echo "vm_soak: uno run $device for $duration_s s, sampling every $every_s s"
  "$uno" run "$device" --size 320x180 --threads 2 --out /tmp/vm_soak.tum > /tmp/vm_soak.log 2>&1 &
  pid=$!
  elapsed_s=0
  while [ "$elapsed_s" -lt "$duration_s" ]; do
    sleep "$every_s"
    elapsed_s=$((elapsed_s + every_s))
    [ -d "/proc/$pid" ] || { echo "vm_soak: uno ended after less than $elapsed_s s"; break; }
    rss_kib=$(awk '$1 == "VmRSS:" { print $2 }' "/proc/$pid/status")
    threads=$(awk '$1 == "Threads:" { print $2 }' "/proc/$pid/status")
    fds=$(ls "/proc/$pid/fd" | wc -l)
    echo "vm_soak sample: t_s $elapsed_s rss_kib $rss_kib fds $fds threads $threads"
  done
  ran_whole=0
  [ -d "/proc/$pid" ] && ran_whole=1
  kill -INT "$pid" 2>/dev/null || true
  status=0
  wait "$pid" || status=$?
  echo "vm_soak: uno exit $status; its last lines:"
  tail -n 12 /tmp/vm_soak.log | tr '\r' '\n' | grep -v '^$' | tail -n 8
  echo "vm_soak: poses written $(wc -l < /tmp/vm_soak.tum)"
  [ "$ran_whole" = 1 ] || exit 1
  exit 0
fi

# ---- on the host ----------------------------------------------------------------
build=$(cd "${1:?usage: vm_soak.sh BUILD [DURATION_S [EVERY_S]]}" && pwd)
duration_s=${2:-600}
every_s=${3:-30}
here=$(cd "$(dirname "$0")" && pwd)
[ -x "$build/bin/uno" ] || { echo "vm_soak: no $build/bin/uno (cmake --build $build --target uno_cli)" >&2; exit 1; }
status=0
UNO_VM_REQUIRED=1 UNO_VM_TIMEOUT_S=$((duration_s + 600)) \
  UNO_VM_COMMAND="bash $(printf '%q' "$here/vm_soak.sh") --inside $(printf '%q' "$build/bin/uno") $duration_s $every_s" \
  "$here/../../tests/vm/run_vm_tests.sh" "$build" || status=$?
# The curves, from the samples on the console (first: the first sample).
sed -n 's/^.*vm_soak sample: //p' "$build/vm/console.log" | tr -d '\r' | awk -v status="$status" '
  NF != 8 { bad++; next }
  { n++; for (i = 3; i <= 7; i += 2) { v = $(i + 1) + 0; if (n == 1) first[i] = v; last[i] = v;
      if (v > max[i]) max[i] = v } }
  END {
    if (n == 0) { print "vm_soak: no samples"; exit 1 }
    printf "%-12s %10s %10s %10s   (%d samples)\n", "curve", "first", "last", "max", n
    split("RSS KiB,open fds,threads", label, ",")
    for (i = 3; i <= 7; i += 2) printf "%-12s %10d %10d %10d\n", label[(i - 1) / 2], first[i], last[i], max[i]
    ok = status == 0 && bad == 0 && last[3] <= first[3] + 2048 && max[5] == first[5] && last[5] == first[5] &&
         max[7] == first[7] && last[7] == first[7]
    print "vm_soak: " (ok ? "PASS" : "FAIL") " (VM status " status ")"
    exit ok ? 0 : 1
  }'

#!/usr/bin/env bash
# Runs the camera adapters' tests against real kernel drivers: boots the
# Debian kernel that fetch_kernel.sh unpacked (BUILD/vm/kernel) under
# qemu-system-x86_64 (TCG: no KVM needed) with a busybox initramfs, loads
# vivid (and v4l2loopback, vimc where built), mounts the host's root
# read-only over virtio-9p, chroots into it and runs BUILD/bin/test_v4l2_vm
# and, where built, BUILD/bin/test_libcamera_vm there, in the same boot
# (host-built binaries, unchanged).
#   tests/vm/run_vm_tests.sh BUILD [gtest args...]
# UNO_VM_COMMAND, when set, is run there instead of the tests (a by-hand
# run such as bench/soak/vm_soak.sh; its status is the VM's), and
# UNO_VM_TIMEOUT_S bounds the whole boot (default 900).
# Exit: the tests' status; 77 (ctest: skipped) when qemu, busybox, the
# kernel or the test binary is missing, with the reason on stderr (1 with
# UNO_VM_REQUIRED=1, as in CI, where a skip would hide a broken stage).
set -euo pipefail
build=$(cd "${1:?usage: run_vm_tests.sh BUILD [gtest args]}" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
vm="$build/vm"
skip() {
  echo "SKIPPED: vm tests: $*" >&2
  [ "${UNO_VM_REQUIRED:-0}" = 1 ] && exit 1
  exit 77
}

# ---- what the VM needs -------------------------------------------------------
qemu=$(command -v qemu-system-x86_64 || true)
[ -n "$qemu" ] || skip "no qemu-system-x86_64 (apt-get install --no-install-recommends qemu-system-x86)"
# Static: the initramfs has no libc. (busybox also makes the cpio archive.)
busybox=$(command -v busybox || echo /bin/busybox)
[ -x "$busybox" ] && ! ldd "$busybox" >/dev/null 2>&1 || skip "no static busybox (apt-get install busybox-static)"
[ -f "$vm/kernel/version" ] || skip "no kernel in $vm/kernel (run: tests/vm/fetch_kernel.sh $vm)"
version=$(cat "$vm/kernel/version")
root="$vm/kernel/root"
modules="$root/lib/modules/$version"
test_binary="$build/bin/test_v4l2_vm"
command=${UNO_VM_COMMAND:-}
[ -n "$command" ] || [ -x "$test_binary" ] || skip "no $test_binary (cmake --build $build --target test_v4l2_vm uno_cli)"
# The libcamera adapter's tests, when the build has them, against vimc.
libcamera_binary="$build/bin/test_libcamera_vm"
[ -z "$command" ] && [ -x "$libcamera_binary" ] || libcamera_binary=""

# ---- modules, in dependency order (read from each .ko's .modinfo) -----------
# The initramfs loads them with busybox insmod: no depmod, no modules.dep.
declare -A module_path=()
while IFS= read -r ko; do
  name=${ko##*/}  # no basename: a fork per module (4000 of them) takes a minute
  name=${name%.ko}
  module_path[${name//-/_}]=$ko
done < <(find "$modules/kernel" -name '*.ko')

declare -A loaded=()
order=()
# A module file (the kernel's or one built out of tree), after its dependencies.
add_module_file() {
  local ko=$1 deps dep
  deps=$(objcopy -O binary --only-section=.modinfo "$ko" /dev/stdout | tr '\0' '\n' | sed -n 's/^depends=//p')
  for dep in ${deps//,/ }; do add_module "$dep"; done
  order+=("$ko")
}
add_module() {
  local name=${1//-/_}
  [ -n "${loaded[$name]:-}" ] && return 0
  local ko=${module_path[$name]:-}
  [ -n "$ko" ] || return 0  # built into the kernel
  loaded[$name]=1
  add_module_file "$ko"
}
# virtio-9p for the host root; vivid for the camera; v4l2loopback (MJPEG
# frames from the test), when build_v4l2loopback.sh built it.
for m in virtio_pci 9pnet_virtio 9p vivid; do add_module "$m"; done
loopback="$vm/v4l2loopback/v4l2loopback.ko"
if [ -f "$loopback" ] && [ "$(cat "$vm/v4l2loopback/version")" = "$version" ]; then
  add_module videodev
  order+=("$loopback")
else
  echo "vm tests: no v4l2loopback for $version (tests/vm/build_v4l2loopback.sh $vm): the MJPEG test will skip" >&2
fi
# vimc (libcamera's virtual camera), last: vivid stays the first video
# node. Without it, or without the libcamera tests, none of this.
vimc="$vm/vimc/vimc.ko"
if [ -n "$libcamera_binary" ]; then
  if [ -f "$vimc" ] && [ "$(cat "$vm/vimc/version")" = "$version" ]; then
    add_module_file "$vimc"
  elif [ "${UNO_VM_REQUIRED:-0}" = 1 ]; then
    echo "vm tests: no vimc for $version (tests/vm/build_vimc.sh $vm)" >&2
    exit 1
  else
    echo "vm tests: no vimc for $version (tests/vm/build_vimc.sh $vm): the libcamera tests will not run" >&2
    libcamera_binary=""
  fi
fi

# ---- the initramfs -------------------------------------------------------------
initramfs="$vm/initramfs"
rm -rf "$initramfs"
mkdir -p "$initramfs"/{bin,dev,proc,sys,host,modules}
cp "$busybox" "$initramfs/bin/busybox"
: > "$initramfs/modules/order"
for ko in "${order[@]}"; do
  cp "$ko" "$initramfs/modules/"
  echo "${ko##*/}" >> "$initramfs/modules/order"
done
# The command run in the host root: the test binaries from the host's build
# tree (same path inside, the root is the host's), in a writable /tmp; its
# status is the first failure's (both run, so one log shows both).
if [ -n "$command" ]; then
  printf '%s' "$command"
else
  printf 'status=0; '
  printf '%q ' "$test_binary" "$@"
  printf '|| status=$?; '
  if [ -n "$libcamera_binary" ]; then
    printf '%q ' "$libcamera_binary" "$@"
    printf '|| { [ $status -ne 0 ] || status=$?; }; '
  fi
  printf 'exit $status'
fi > "$initramfs/test_command"
printf '%s' "$build" > "$initramfs/build_dir"
cp "$here/vm_init.sh" "$initramfs/init"
chmod +x "$initramfs/init"
(cd "$initramfs" && find . | "$busybox" cpio -o -H newc 2>/dev/null | gzip -1) > "$vm/initramfs.cpio.gz"

# ---- boot ------------------------------------------------------------------------
# TCG, one CPU, no network, no disk; the console is the serial line, which
# this script reads for the result. readonly=on: the VM cannot touch the host.
log="$vm/console.log"
echo "vm tests: booting $version under qemu (TCG), ${#order[@]} modules, log in $log" >&2
timeout "${UNO_VM_TIMEOUT_S:-900}" "$qemu" -machine q35 -cpu max -m 1024 -smp 1 -nographic -no-reboot -nic none \
  -kernel "$root/boot/vmlinuz-$version" -initrd "$vm/initramfs.cpio.gz" \
  -append "console=ttyS0 panic=-1 quiet loglevel=4" \
  -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
  -virtfs "local,path=$build,mount_tag=build,security_model=none,readonly=on,multidevs=remap" \
  < /dev/null 2>&1 | tee "$log" | sed -u 's/\r$//'
status=$(sed -n 's/^.*UNO_VM_STATUS=\([0-9]*\).*$/\1/p' "$log" | tail -n1)
[ -n "$status" ] || { echo "vm tests: the VM ended without a test status (see $log)" >&2; exit 1; }
exit "$status"

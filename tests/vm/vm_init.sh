#!/bin/busybox sh
# /init of the VM tests' initramfs (run_vm_tests.sh builds it): load the
# modules, mount the host root read-only, run the test command in it, print
# its status on the console, power off.
/bin/busybox --install -s /bin
export PATH=/bin
mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev

status=1
run() {
  for ko in $(cat /modules/order); do
    case "$ko" in
      # One small capture-only vivid instance: no output, VBI, radio, SDR
      # or touch nodes (bit 0: video capture); and its test controls.
      vivid.ko) insmod /modules/vivid.ko n_devs=1 node_types=0x1 || return ;;
      # A node both sides open (exclusive_caps=0), told apart by its label.
      v4l2loopback.ko) insmod /modules/v4l2loopback.ko devices=1 exclusive_caps=0 card_label=uno-loopback || return ;;
      # vimc's default topology: two sensors, debayers, a scaler, four capture nodes.
      vimc.ko) insmod /modules/vimc.ko || return ;;
      *) insmod "/modules/$ko" || return ;;
    esac
  done
  # msize: 9p's default 8 KiB messages make loading host binaries slow.
  mount -t 9p -o trans=virtio,version=9p2000.L,ro,msize=262144,cache=loose hostroot /host || return
  for d in proc sys dev; do mount --bind /$d /host/$d || return; done
  # The host root is read-only: what the tests write goes to tmpfs.
  mount -t tmpfs tmpfs /host/tmp || return
  mount -t tmpfs tmpfs /host/run || return
  # The build tree has its own share: under /tmp (a CI clone, say) the
  # tmpfs above would hide it. Its path is the same inside.
  build=$(cat /build_dir)
  mkdir -p "/host$build" 2>/dev/null
  mount -t 9p -o trans=virtio,version=9p2000.L,ro,msize=262144,cache=loose build "/host$build" || return
  # No udevd here: libcamera (through libudev) takes a device only once udev
  # has "initialised" it, i.e. once /run/udev/data/c<major>:<minor> exists.
  mkdir -p /host/run/udev/data || return
  for dev in /sys/class/video4linux/*/dev /sys/bus/media/devices/*/dev; do
    [ -f "$dev" ] && echo "I:1" > "/host/run/udev/data/c$(cat "$dev")"
  done
  echo "vm: kernel $(uname -r), modules loaded, running: $(cat /test_command)"
  chroot /host /bin/sh -c "cd /tmp && export HOME=/tmp && $(cat /test_command)"
  status=$?
}
run
echo "UNO_VM_STATUS=$status"
poweroff -f

#!/usr/bin/env bash
# Builds v4l2loopback (Debian's v4l2loopback-dkms source) out of tree for
# the kernel fetch_kernel.sh unpacked in DIR/kernel, against that kernel's
# linux-headers (unpacked, not installed): DIR/v4l2loopback/v4l2loopback.ko.
# The VM tests feed MJPEG frames through it (vivid has no MJPEG). ~15 s.
#   tests/vm/build_v4l2loopback.sh DIR
set -euo pipefail
dir=$(cd "${1:?usage: build_v4l2loopback.sh DIR}" && pwd)
version=$(cat "$dir/kernel/version")
out="$dir/v4l2loopback"
if [ -f "$out/v4l2loopback.ko" ] && [ "$(cat "$out/version" 2>/dev/null)" = "$version" ]; then
  echo "build_v4l2loopback: already built for $version"
  exit 0
fi
rm -rf "$out" "$dir/headers"
mkdir -p "$out" "$dir/headers/download"
# linux-headers-<ver>-amd64 needs the -common headers and the kbuild tools.
kbuild=$(apt-cache depends "linux-headers-$version" | sed -n 's/^ *Depends: \(linux-kbuild-[^ :]*\)$/\1/p' | head -n1)
(cd "$dir/headers/download" && apt-get download -qq "linux-headers-$version" "linux-headers-${version%-amd64}-common" "$kbuild" v4l2loopback-dkms)
for deb in "$dir"/headers/download/*.deb; do dpkg-deb -x "$deb" "$dir/headers/root"; done
headers="$dir/headers/root/usr/src/linux-headers-$version"
# Its Makefile includes the -common one by its installed, absolute path.
sed -i "s|include /usr/src/|include $dir/headers/root/usr/src/|" "$headers/Makefile"
cp "$dir"/headers/root/usr/src/v4l2loopback-*/*.[ch] "$dir"/headers/root/usr/src/v4l2loopback-*/Makefile "$out/"
make -s -C "$headers" M="$out" modules >/dev/null
echo "$version" > "$out/version"
rm -rf "$dir/headers"
echo "build_v4l2loopback: $out/v4l2loopback.ko for $version"

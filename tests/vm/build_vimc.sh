#!/usr/bin/env bash
# Builds vimc (the virtual media controller camera: sensor -> debayer ->
# scaler -> capture, the pipeline libcamera's "vimc" handler drives) out of
# tree for the kernel fetch_kernel.sh unpacked in DIR/kernel: Debian's
# kernel config leaves CONFIG_VIDEO_VIMC off. The source is the vimc folder
# of linux-source-6.1 at the kernel image's own version (only that folder
# is unpacked from the tarball), built against that kernel's linux-headers
# (unpacked, not installed): DIR/vimc/vimc.ko. Idempotent. ~25 s.
#   tests/vm/build_vimc.sh DIR
set -euo pipefail
dir=$(cd "${1:?usage: build_vimc.sh DIR}" && pwd)
version=$(cat "$dir/kernel/version")
out="$dir/vimc"
if [ -f "$out/vimc.ko" ] && [ "$(cat "$out/version" 2>/dev/null)" = "$version" ]; then
  echo "build_vimc: already built for $version"
  exit 0
fi
work="$dir/vimc-build"
rm -rf "$out" "$work"
mkdir -p "$out" "$work/download"
# The source at the image's version (6.1.194-1, say), not just the newest.
image_version=$(apt-cache show "linux-image-$version" | sed -n 's/^Version: //p' | head -n1)
source_package=linux-source-${version%%.*}.$(echo "$version" | cut -d. -f2 | cut -d- -f1)
kbuild=$(apt-cache depends "linux-headers-$version" | sed -n 's/^ *Depends: \(linux-kbuild-[^ :]*\)$/\1/p' | head -n1)
(cd "$work/download" && apt-get download -qq "linux-headers-$version" "linux-headers-${version%-amd64}-common" "$kbuild" \
   "$source_package=$image_version")
for deb in "$work"/download/*.deb; do dpkg-deb -x "$deb" "$work/root"; done
headers="$work/root/usr/src/linux-headers-$version"
sed -i "s|include /usr/src/|include $work/root/usr/src/|" "$headers/Makefile"
tarball=$(ls "$work"/root/usr/src/"$source_package".tar.*)
tar -xaf "$tarball" -C "$work" "$source_package/drivers/media/test-drivers/vimc"
cp "$work/$source_package"/drivers/media/test-drivers/vimc/* "$out/"
make -s -C "$headers" M="$out" CONFIG_VIDEO_VIMC=m modules >/dev/null
echo "$version" > "$out/version"
rm -rf "$work"
echo "build_vimc: $out/vimc.ko for $version"

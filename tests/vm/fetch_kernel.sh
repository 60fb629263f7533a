#!/usr/bin/env bash
# Fetches the Debian kernel the VM tests boot: the linux-image-<ver>-amd64
# that linux-image-amd64 currently depends on (not a hard-coded version),
# unpacked (not installed) into DIR/kernel. Needs only the Debian archive.
# The -cloud- flavour has no media drivers, hence the plain -amd64 one.
#   tests/vm/fetch_kernel.sh DIR      (e.g. build/vm)
set -euo pipefail
dir=${1:?usage: fetch_kernel.sh DIR}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

package=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/^ *Depends: \(linux-image-[^ ]*-amd64\)$/\1/p' | head -n1)
[ -n "$package" ] || { echo "fetch_kernel: apt-cache knows no linux-image-amd64 (apt-get update?)" >&2; exit 1; }
version=${package#linux-image-}
if [ -f "$dir/kernel/version" ] && [ "$(cat "$dir/kernel/version")" = "$version" ]; then
  echo "fetch_kernel: $version already in $dir/kernel"
  exit 0
fi
rm -rf "$dir/kernel" "$dir/download"
mkdir -p "$dir/download" "$dir/kernel"
(cd "$dir/download" && apt-get download -qq "$package")
dpkg-deb -x "$dir"/download/"$package"_*.deb "$dir/kernel/root"
rm -rf "$dir/download"
echo "$version" > "$dir/kernel/version"
echo "fetch_kernel: $version unpacked into $dir/kernel"

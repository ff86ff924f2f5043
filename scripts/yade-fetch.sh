#!/usr/bin/env bash
# Fetch YADE's source tarball from Debian's trixie source package into $1 (a folder) and check
# its sha256. The system's apt sources are left untouched: a private apt state is used.
set -euo pipefail
dest=${1:?usage: yade-fetch.sh DEST_DIR}
YADE_VERSION=${YADE_VERSION:-2025.2.0}
YADE_SHA256=${YADE_SHA256:-42702372251bf5e8f07a364bdf30533a1318947e4db90435b1f89293dc029156}
tarball="yade_${YADE_VERSION}.orig.tar.bz2"
mkdir -p "$dest"
if [ -f "$dest/$tarball" ] && echo "$YADE_SHA256  $dest/$tarball" | sha256sum -c --status; then
  echo "yade-fetch: $dest/$tarball already present and verified"; exit 0
fi
apt_dir=$(mktemp -d)
trap 'rm -rf "$apt_dir"' EXIT
mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
cat > "$apt_dir/sources.list" <<SRC
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main
SRC
opts=(-o "Dir::Etc::sourcelist=$apt_dir/sources.list" -o "Dir::Etc::sourceparts=-"
      -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
      -o "APT::Get::List-Cleanup=0" -o "APT::Sandbox::User=root")
apt-get "${opts[@]}" update -q >/dev/null
# apt fails on the .dsc and .debian.tar.xz here (they are not served); the orig tarball arrives
# all the same, so the checksum below is the test of success, not apt's exit code.
( cd "$dest" && apt-get "${opts[@]}" source --download-only -q "yade=${YADE_VERSION}-${YADE_DEBIAN_REVISION:-1}" ) || true
if ! [ -f "$dest/$tarball" ]; then
  echo "yade-fetch: $tarball was not downloaded" >&2; exit 1
fi
if ! echo "$YADE_SHA256  $dest/$tarball" | sha256sum -c --status; then
  echo "yade-fetch: sha256 mismatch for $dest/$tarball (expected $YADE_SHA256)" >&2
  rm -f "$dest/$tarball"; exit 1
fi
echo "yade-fetch: $dest/$tarball verified"

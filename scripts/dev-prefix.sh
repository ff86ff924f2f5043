#!/usr/bin/env bash
# A private YADE prefix for a second work tree (a branch under test while another tree's plugin is
# in use): a tree of symbolic links to the cached YADE install, in which this project's plugin
# and Python package are left out, so that `cmake --install` writes real files there and never
# touches the shared install that other processes have loaded.
#
#   bash scripts/dev-prefix.sh DIR     prints DIR once it is ready
#
# Used by `SPHEROPOLY_PREFIX=DIR bash scripts/setup.sh`; the launchers build/bin/yade and
# build/bin/yade-batch export YADE_PREFIX, so YADE loads its plugins from DIR.
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: dev-prefix.sh DIR" >&2; exit 2; }
dir=$1
repo=$(cd "$(dirname "$0")/.." && pwd)
root=$(bash "$repo/scripts/yade-build.sh" | tail -n1)
if [ ! -e "$dir/.spheropoly-overlay" ]; then
  [ -e "$dir" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ] && { echo "dev-prefix.sh: $dir exists and is not an overlay" >&2; exit 1; }
  mkdir -p "$dir"
  cp -as "$root/install/." "$dir/"
  find "$dir" -name 'libspheropoly.so' -exec rm -f {} +
  find "$dir" -path '*/py/yade/spheropoly' -prune -exec rm -rf {} +
  # YADE's launchers put their own install's py/ first on sys.path: real copies pointing here.
  for f in "$dir"/bin/*; do
    rm -f "$f"
    sed "s|$root/install|$dir|g" "$root/install/bin/$(basename "$f")" > "$f"
    chmod 755 "$f"
  done
  echo "$root/install" > "$dir/.spheropoly-overlay"
fi
echo "$dir"

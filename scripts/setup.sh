#!/usr/bin/env bash
# From a fresh Debian 12 machine (as root) to YADE 2025.2.0 with spheropolytopes, in one command:
#
#   bash scripts/setup.sh            install packages, build YADE (cached), build and install the
#                                    plugin, then run the small demonstration (scripts/demo.py)
#   bash scripts/setup.sh --no-demo  the same without the demonstration
#
# YADE is built once per machine into $SPHEROPOLY_CACHE (default /var/cache/spheropoly), keyed by
# version and options (about 40 min on 2 cores); later runs reuse it and take a minute or two.
# Afterwards: build/bin/yade, build/bin/yade-batch.
# SPHEROPOLY_PREFIX=DIR installs the plugin into a private overlay of that YADE (scripts/dev-prefix.sh)
# instead of the shared install: for a second work tree whose plugin must not replace the first's.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
demo=1
for a in "$@"; do
  case "$a" in
    --no-demo) demo=0 ;;
    *) echo "setup.sh: unknown option '$a' (known: --no-demo)" >&2; exit 2 ;;
  esac
done
YADE_VERSION=${YADE_VERSION:-2025.2.0}
bash "$repo/scripts/install-deps.sh"
root=$(bash "$repo/scripts/yade-build.sh" | tail -n1)

# Debian's python3 and cmake: a pyenv shim earlier on PATH breaks YADE's Python detection.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
build="$repo/build"
prefix="$root/install"
if [ -n "${SPHEROPOLY_PREFIX:-}" ]; then
  prefix=$(bash "$repo/scripts/dev-prefix.sh" "$SPHEROPOLY_PREFIX" | tail -n1)
fi
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DYADE_SOURCE_DIR="$root/src/trunk-$YADE_VERSION" -DYADE_BUILD_DIR="$root/build" -DYADE_PREFIX="$prefix"
cmake --build "$build" -j"$(nproc)"
cmake --install "$build"
echo "setup: YADE $YADE_VERSION with spheropoly is ready: $build/bin/yade"
if [ $demo = 1 ]; then
  "$build/bin/yade" -n -x "$repo/scripts/demo.py"
fi

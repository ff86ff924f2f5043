#!/usr/bin/env bash
# Build YADE from Debian's source tarball into a cache folder outside the work tree, keyed by the
# YADE version and the build options. Prints the prefix of the cached build on its last line.
#
#   scripts/yade-build.sh              build (or reuse) the default: OpenMP, logger, CGAL, the Qt GUI
#                                      (3-D view) and MPI (yade.mpy)
#   YADE_GUI=OFF scripts/yade-build.sh   without the GUI; YADE_MPI=OFF without MPI
#
# CMake's unity build (YADE supports it: its own CI has a unity job) compiles YADE_UNITY_BATCH
# source files per translation unit, so the boost and Eigen headers are parsed once per batch,
# not once per file.
#
# A build counts as complete only when the marker file `.complete` exists; it is written last,
# after `make install` succeeded, so an interrupted build is resumed, never mistaken for done.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
YADE_VERSION=${YADE_VERSION:-2025.2.0}
YADE_GUI=${YADE_GUI:-ON}
YADE_MPI=${YADE_MPI:-ON}
YADE_UNITY_BATCH=${YADE_UNITY_BATCH:-16}
JOBS=${JOBS:-$(nproc)}
CACHE_ROOT=${SPHEROPOLY_CACHE:-/var/cache/spheropoly}

options=(
  -DDISABLE_ALL=ON -DENABLE_OPENMP=ON -DENABLE_LOGGER=ON -DENABLE_CGAL=ON
  -DENABLE_USEFUL_ERRORS=ON -DENABLE_GUI="$YADE_GUI" -DENABLE_MPI="$YADE_MPI"
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE="$YADE_UNITY_BATCH"
  -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DSUFFIX=-"$YADE_VERSION"
)
key=$(printf '%s\n' "$YADE_VERSION" "${options[@]}" | sha256sum | cut -c1-12)
root="$CACHE_ROOT/yade-$YADE_VERSION-$key"
src="$root/src/trunk-$YADE_VERSION"
build="$root/build"
prefix="$root/install"

if [ -f "$root/.complete" ]; then
  echo "yade-build: reusing the complete cached build in $root" >&2
  echo "$root"; exit 0
fi

mkdir -p "$root/src" "$build" "$prefix"
bash "$here/yade-fetch.sh" "$CACHE_ROOT/src" >&2
if ! [ -f "$src/CMakeLists.txt" ]; then
  rm -rf "$root/src"; mkdir -p "$root/src"
  tar xjf "$CACHE_ROOT/src/yade_$YADE_VERSION.orig.tar.bz2" -C "$root/src"
fi
printf '%s\n' "${options[@]}" > "$root/options.txt"

# YADE's Python detection must see Debian's python3, not a pyenv shim earlier on PATH.
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
cd "$build"
if ! [ -f "$build/Makefile" ]; then
  cmake "$src" -DCMAKE_INSTALL_PREFIX="$prefix" "${options[@]}" >&2
fi
echo "yade-build: compiling YADE $YADE_VERSION with $JOBS jobs (about 40 min on 2 cores)" >&2
make -j"$JOBS" >&2
make install >&2
touch "$root/.complete"
echo "$root"

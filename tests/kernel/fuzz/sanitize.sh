#!/bin/sh
# Build the kernel fuzz test (tests/kernel/test_fuzz_contacts.cpp) under AddressSanitizer and
# UndefinedBehaviorSanitizer in its own build directory and run it once. Not part of the normal
# test run (see doc/stress.md for the recorded result).
#   sh tests/kernel/fuzz/sanitize.sh [build-dir] [FUZZ_SCALE]     (defaults: /tmp/spheropoly-asan, 1)
# ALL=1 also builds and runs every other kernel test under the sanitizers (the whole ctest suite;
# recorded in doc/stress.md).
set -e
here=$(cd "$(dirname "$0")/../../.." && pwd)
dir=${1:-/tmp/spheropoly-asan}
scale=${2:-1}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$here" -B "$dir" -DSPHEROPOLY_PLUGIN=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if [ "${ALL:-0}" = 1 ]; then
  cmake --build "$dir" -j1
  (cd "$dir" && FUZZ_SCALE=$scale ctest --output-on-failure)
else
  cmake --build "$dir" -j1 --target test_fuzz_contacts
  FUZZ_SCALE=$scale "$dir/tests/kernel/test_fuzz_contacts"
fi
echo "sanitizers: no error reported"

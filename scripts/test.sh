#!/usr/bin/env bash
# The project's test command:  bash scripts/test.sh
# Checks the documentation's links (scripts/check-links.py: one test) and the formatting
# (scripts/check-format.sh: one test; it runs after setup, which installs the formatters), builds what is missing
# (scripts/setup.sh --no-demo: reuses the cached YADE), then runs
#   1. the kernel unit tests (GoogleTest, through ctest),
#   2. the Python tests inside YADE (yade -n -x tests/python/run.py),
# and ends with one summary line "tests: N passed, N failed". Exit status non-zero on any failure.
# Arguments are passed to the Python runner as name patterns (e.g. `bash scripts/test.sh contact`).
set -uo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)

echo "== documentation links (scripts/check-links.py)"
if python3 "$repo/scripts/check-links.py"; then l_passed=1; l_failed=0; else l_passed=0; l_failed=1; fi

bash "$repo/scripts/setup.sh" --no-demo || { echo "tests: $l_passed passed, $(( l_failed + 1 )) failed (setup failed)"; exit 1; }

echo "== formatting (scripts/check-format.sh)"
if bash "$repo/scripts/check-format.sh"; then l_passed=$((l_passed + 1)); else l_failed=$((l_failed + 1)); fi
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
log=$(mktemp -d)

echo "== kernel tests (ctest)"
( cd "$repo/build" && ctest --output-on-failure -j"$(nproc)" ) 2>&1 | tee "$log/ctest.txt"
ctest_rc=${PIPESTATUS[0]}
k_total=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\2/p' "$log/ctest.txt" | tail -1)
k_failed=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1/p' "$log/ctest.txt" | tail -1)
k_total=${k_total:-0}; k_failed=${k_failed:-1}
[ "$ctest_rc" -ne 0 ] && [ "$k_failed" -eq 0 ] && k_failed=1

echo "== python tests (yade -n -x tests/python/run.py)"
# -j2: the tests compare one and two OpenMP threads where they need to.
"$repo/build/bin/yade" -j2 -n -x "$repo/tests/python/run.py" "$@" 2>&1 | tee "$log/python.txt"
py_rc=${PIPESTATUS[0]}
p_passed=$(sed -n 's/^python: \([0-9]*\) passed, \([0-9]*\) failed.*/\1/p' "$log/python.txt" | tail -1)
p_failed=$(sed -n 's/^python: \([0-9]*\) passed, \([0-9]*\) failed.*/\2/p' "$log/python.txt" | tail -1)
p_passed=${p_passed:-0}; p_failed=${p_failed:-1}
[ "$py_rc" -ne 0 ] && [ "$p_failed" -eq 0 ] && p_failed=1

passed=$(( l_passed + k_total - k_failed + p_passed ))
failed=$(( l_failed + k_failed + p_failed ))
echo "links and format: $l_passed passed, $l_failed failed; kernel: $(( k_total - k_failed )) passed, $k_failed failed; python: $p_passed passed, $p_failed failed"
echo "tests: $passed passed, $failed failed"
[ "$failed" -eq 0 ]

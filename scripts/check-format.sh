#!/usr/bin/env bash
# Fails (exit 1) when a tracked C++ or Python file differs from its formatter's output:
# clang-format with .clang-format for *.cpp and *.hpp, yapf with .style.yapf for *.py.
#   bash scripts/check-format.sh          check, naming each file that differs
#   bash scripts/check-format.sh --fix    format those files in place
# The formatters are Debian 12's clang-format (14) and yapf3 (0.32), installed by
# scripts/install-deps.sh; another version may format differently.
set -uo pipefail
cd "$(dirname "$0")/.."
fix=0
[ "${1:-}" = "--fix" ] && fix=1
[ -n "${1:-}" ] && [ $fix = 0 ] && { echo "check-format: unknown option $1 (known: --fix)" >&2; exit 2; }
for tool in clang-format yapf3; do
  command -v $tool > /dev/null || { echo "check-format: $tool is missing (bash scripts/install-deps.sh)" >&2; exit 1; }
done
bad=0
while IFS= read -r f; do
  if [ $fix = 1 ]; then clang-format -i "$f"
  elif ! clang-format --dry-run -Werror "$f" > /dev/null 2>&1; then echo "check-format: $f differs from clang-format"; bad=$((bad + 1)); fi
done < <(git ls-files '*.cpp' '*.hpp')
while IFS= read -r f; do
  if [ $fix = 1 ]; then yapf3 -i "$f"
  elif ! yapf3 --diff "$f" > /dev/null 2>&1; then echo "check-format: $f differs from yapf"; bad=$((bad + 1)); fi
done < <(git ls-files '*.py')
if [ $fix = 1 ]; then echo "check-format: formatted"; exit 0; fi
if [ $bad -gt 0 ]; then echo "check-format: $bad file(s) to format (bash scripts/check-format.sh --fix)"; exit 1; fi
echo "check-format: every C++ and Python file is formatted"

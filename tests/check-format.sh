#!/usr/bin/env bash
# Every tracked C file must already be in the layout of .clang-format
# (STYLE.md: CI checks formatting). Fix with:
#   git ls-files '*.c' '*.h' | xargs clang-format -i
set -euo pipefail
cd "${MMM_SOURCE_ROOT:?}"
if ! command -v clang-format >/dev/null || ! git rev-parse --git-dir >/dev/null 2>&1; then
  echo "SKIP: needs clang-format and a git checkout"
  exit 77
fi
# One clang-format process for the whole tree: a process per file is slow.
log=$(mktemp)
if ! git ls-files -z '*.c' '*.h' | xargs -0 clang-format --dry-run -Werror >"$log" 2>&1; then
  echo "not formatted with .clang-format (clang-format $(clang-format --version | grep -o '[0-9][0-9.]*' | head -1)):"
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$log" | cut -d: -f1 | sort -u | sed 's/^/  /'
  rm -f "$log"
  echo "fix: git ls-files '*.c' '*.h' | xargs clang-format -i"
  exit 1
fi
rm -f "$log"
echo "all $(git ls-files '*.c' '*.h' | wc -l) C files formatted"

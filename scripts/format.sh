#!/usr/bin/env bash
# Formats the project's C++ with its .clang-format (clang-format 14, as Debian 12 ships it).
#   scripts/format.sh          rewrites every tracked .cpp and .h in place
#   scripts/format.sh --check  changes nothing; lists each file that is not formatted and fails
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$tool" ]; then
  echo "format: clang-format is not installed (scripts/setup.sh installs clang-format-14)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = "--check" ]; then
  # One run over all files; each difference is reported as "file:line:col: error: ...".
  mapfile -t bad < <("$tool" --dry-run --Werror "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: .*/\1/p' | sort -u)
  if [ ${#bad[@]} -gt 0 ]; then
    echo "format: ${#bad[@]} file(s) differ from .clang-format; run scripts/format.sh:" >&2
    printf '  %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files follow .clang-format"
else
  "$tool" -i "${files[@]}"
fi

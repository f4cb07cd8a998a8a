#!/usr/bin/env bash
# Checks that every C++ file of src/, apps/, tests/, bench/ and python/ is formatted by the project's
# .clang-format (Debian's clang-format). Lists the files that differ and exits 1; format them
# with: scripts/check_format.sh --fix
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(find src apps tests bench python \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One clang-format call for all files; its messages start with the file name.
mapfile -t bad < <(clang-format --dry-run -Werror "${files[@]}" 2>&1 | grep -oE '^[^:]+\.(cpp|hpp|h):' |
  sed 's/:$//' | sort -u || true)
if [ ${#bad[@]} -ne 0 ]; then
  printf 'not formatted by .clang-format: %s\n' "${bad[@]}"
  echo "check_format: ${#bad[@]} file(s); run scripts/check_format.sh --fix"
  exit 1
fi

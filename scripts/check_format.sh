#!/usr/bin/env bash
# Checks that every C++ file of the project is formatted as .clang-format says (clang-format 14,
# Debian's clang-format-14). Prints the places that differ and exits 1; `--fix` formats them.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
tool="$(command -v clang-format-14 || true)"
if [ -z "$tool" ]; then
  echo "check_format.sh: clang-format-14 is not installed (apt-get install clang-format-14)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h')
else
  mapfile -t files < <(find core workbench tests benchmarks fuzz -name '*.cpp' -o -name '*.h')
fi
existing=()
for f in "${files[@]}"; do [ -f "$f" ] && existing+=("$f"); done
if [ "${1:-}" = "--fix" ]; then
  "$tool" -i "${existing[@]}"
  exit 0
fi
report="$(mktemp)"
trap 'rm -f "$report"' EXIT
if ! "$tool" --dry-run -Werror "${existing[@]}" 2> "$report"; then
  grep -E '^[^ ]+:[0-9]+:[0-9]+: (error|warning)' "$report" | sed 's/: error: code should be clang-formatted.*/: not formatted/' | sort -u | head -50
  echo "check_format.sh: $(grep -cE '^[^ ]+:[0-9]+:[0-9]+:' "$report") place(s) differ from .clang-format; scripts/check_format.sh --fix formats them" >&2
  exit 1
fi
echo "check_format.sh: ${#existing[@]} files formatted as .clang-format says"
